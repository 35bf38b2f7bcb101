/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::processorParticleCells

Description
    The cells inside a particle that lie on other processors (doc/physics.md
    Sec. 4.4, 6.2). A particle whose sphere reaches a cell behind one of its
    processor's processor faces (particleCellSearch::find reports it) is
    sent to that neighbour processor: its radius and its centre as the
    neighbour sees it. The neighbour walks its own cells inside the sphere
    (from the cells behind its processor faces, across its cyclics), keeps
    them for the step and sends back their volume. Then, collectively:

    - shareSums(U): every neighbour sends back sum V_c U_c over its cells
      inside each particle, for the mean of Eq. (6.5) over all processors;
    - spread(f, ...): the owner sends each such particle's reverse force per
      unit fluid mass f_i = -F_i/(rho_f |Omega_f,i|), |Omega_f,i| the
      volume of its cells on all processors; every processor adds f_i to
      its cells inside the particle, so that the force on the fluid summed
      over all processors is -F_i, Eq. (6.6).

    Only the neighbours of the particle's own processor are asked (those
    sharing a processor face with it): a processor touching it only at an
    edge or a corner does not see the particle (a 2 x 2 decomposition's
    diagonal one). Messages go through PstreamBuffers to the neighbours
    only; when no particle of any processor reaches another processor
    (one reduction per step), nothing else is exchanged.

SourceFiles
    processorParticleCells.C

\*---------------------------------------------------------------------------*/

#ifndef processorParticleCells_H
#define processorParticleCells_H

#include "particleCells.H"

namespace Foam
{

class processorParticleCells
{
    // Private Data

        const fvMesh& mesh_;

        //- The neighbour processors (of the processor patches), ascending
        labelList procs_;

        //- Per neighbour: this processor's particles sent to it (cloud
        //  index), their radii, and their centres as the neighbour sees
        //  them (flat; particle j's end at sentImageEnd_[k][j])
        List<DynamicList<label>> sent_;
        List<DynamicList<scalar>> sentR_;
        List<DynamicList<label>> sentImageEnd_;
        List<DynamicList<point>> sentImages_;

        //- Per particle of this processor: its index into remoteV_ and
        //  remoteU_, -1 when all its cells are here (empty in serial; keeps
        //  its memory when the count falls)
        DynamicList<label> remote_;

        //- The other processors' volume inside each particle sent, and
        //  their sum of V U of the last shared field
        DynamicList<scalar> remoteV_;
        DynamicList<vector> remoteU_;

        //- The field of remoteU_
        const volVectorField* sharedU_;

        //- The other processors' particles: the cells here inside each
        //  (flat; group g's end at groupEnd_[g]); neighbour k's groups end
        //  at procGroupEnd_[k]
        DynamicList<label> groupCells_;
        DynamicList<label> groupEnd_;
        labelList procGroupEnd_;

        //- Some particle of some processor reaches another processor
        bool active_;


    // Private Member Functions

        //- Index of processor proc in procs_
        label neighbour(const label proc) const;

        //- The groups of neighbour k: [first, second)
        labelPair groups(const label k) const;

        //- Find the cells here inside the particles received
        void receiveSpheres(PstreamBuffers& pBufs);


public:

    //- Construct for a mesh (its processor patches' neighbours)
    explicit processorParticleCells(const fvMesh& mesh);


    // Member Functions

        //- Forget the last step's particles; n particles on this processor
        void clear(const label n);

        //- Particle i of radius R reaches these neighbour processors
        void add
        (
            const label i,
            const scalar R,
            const UList<particleCellSearch::processorReach>& reach
        );

        //- Collective: send the particles added, find the cells inside the
        //  others' particles here and return their volumes
        void exchange();

        //- Index of particle i's remote parts, -1 if it has none
        label remote(const label i) const
        {
            return remote_.empty() ? -1 : remote_[i];
        }

        //- Number of this processor's particles with remote parts
        label nRemote() const
        {
            return remoteV_.size();
        }

        //- The other processors' volume inside remote particle r
        scalar remoteVolume(const label r) const
        {
            return remoteV_[r];
        }

        //- Their sum of V U of the last shared field; FatalError if U is
        //  not that field
        const vector& remoteSum(const volVectorField& U, const label r) const;

        //- Collective: the other processors' sums of V U over their cells
        //  inside this processor's particles
        void shareSums(const volVectorField& U);

        //- Collective: add to f (per cell) the force per unit mass fRemote[r]
        //  of every remote particle r of this processor, on the other
        //  processors' cells inside it, and theirs on the cells here
        void spread(const UList<vector>& fRemote, vectorField& f) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
