/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::wallInteraction

Description
    Contact of the particles' surfaces with the walls of the patches of
    type contact (particlePatchInteraction.H), as OpenFOAM's PairCollision
    pairs a PairModel with a WallModel: the wall is a partner of infinite
    mass and radius at rest, the overlap delta = R - d with d the distance
    from the centre to the nearest point of a face, the normal from the
    centre to that point (kernels/wallContact.H, doc/physics.md Sec. 5.8).
    The laws are the pair laws' (contactLaw.H: overlap, Hertz,
    springDashpot, each in its wall form) and the stick/slip friction of
    Eqs. (5.5)-(5.8) with v_ij = -v (frictionPairLaw.H, K_f v_t h with the
    particle sub-step h); each patch has its own.

    The force is evaluated at each iterate's position and velocity (the
    motion adds it as it adds the pair force), without the iterate's cell:
    the contact faces are listed in a bin grid over the mesh's bounding box
    grown by the reach R_max (1 + skin), skin 0.2 (kernels/wallContact.H),
    and one contact is taken per contact plane, so a contact split over
    coplanar faces, or at a convex edge or corner, counts once, and a
    concave edge or corner gives one contact per wall.

    An iterate whose centre lies on or behind a contact face (no face
    within reach sees it from the inside) is a failed iterate: it is
    counted (takeCrossings()) and the motion rejects the step, so fields
    are never taken beyond a wall in an accepted step.

    Parallel: every processor keeps every contact face of every processor
    whose bounding box lies within the reach of its own mesh's bounding
    box, gathered once at set-up (walls are surfaces: a few faces per
    processor), so a particle near a processor boundary sees the wall
    faces beyond it.

    Not yet: the tangential spring friction (a contact history per
    particle and wall site) at walls; a friction dictionary naming it is
    refused.

Usage
    In the patchInteraction dictionary of constant/<cloud>Properties:
    \verbatim
    walls
    {
        type        contact;
        law         { model springDashpot; kn 1e4; e 0.9; }
                 // { model Hertz; Estar 1e7; }
                 // { model overlap; Kp 0.01; pp 2; }
        friction    { Kf 0.01; muS 0.3; muD 0.2; }  // optional, Eq. (5.6)
    }
    \endverbatim

SourceFiles
    wallInteraction.C

\*---------------------------------------------------------------------------*/

#ifndef wallInteraction_H
#define wallInteraction_H

#include "contactLaw.H"
#include "particlePatchInteraction.H"
#include "emParticle.H"
#include "Cloud.H"
#include "PtrList.H"
#include "wallFaces.H"
#include <vector>

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class wallInteraction Declaration
\*---------------------------------------------------------------------------*/

class wallInteraction
{
    // Private Data

        //- Per contact patch (in the order of wallPatches_): its laws
        PtrList<contactLaw> laws_;
        PtrList<pairLaw> friction_;
        labelList wallPatches_;
        wordList names_;

        //- The contact faces within reach of this processor (their patch
        //  an index into laws_)
        autoPtr<wallFaces> faces_;

        //- Iterates found with the centre on or behind a contact face
        mutable label crossings_;

        //- Has the log been told of a failed iterate?
        bool warned_;


    // Private Member Functions

        //- Read the laws of the contact patches
        void readLaws(const fvMesh& mesh, const particlePatchInteraction&);

        //- The walls' force on p at x, v from the faces near x (the
        //  centre in front of them), also added per contact patch into
        //  perPatch unless nullptr
        Eigen::Vector3d siteForces
        (
            const emParticle& p,
            const Eigen::Vector3d& x,
            const Eigen::Vector3d& v,
            const std::vector<emp::WallCandidate>& near,
            std::vector<Eigen::Vector3d>* perPatch
        ) const;


public:

    //- Construct for the contact patches and particles of radius <= Rmax
    wallInteraction
    (
        const fvMesh& mesh,
        const particlePatchInteraction& patches,
        const scalar Rmax
    );

    //- The wall interaction of the contact patches, or nullptr if none
    static autoPtr<wallInteraction> New
    (
        const fvMesh& mesh,
        const particlePatchInteraction& patches,
        const Cloud<emParticle>& particles
    );


    // Member Functions

        //- The particle sub-step h (the friction of Eq. (5.6))
        void setSubStep(const scalar h);

        //- The walls' force on particle p at the iterate x, v
        Eigen::Vector3d force
        (
            const emParticle& p,
            const Eigen::Vector3d& x,
            const Eigen::Vector3d& v
        ) const;

        //- Add each contact patch's force on particle p at x, v into
        //  perPatch (indexed as patchNames()); for output: a centre on
        //  or behind a wall adds nothing and is not counted
        void addPatchForces
        (
            const emParticle& p,
            const Eigen::Vector3d& x,
            const Eigen::Vector3d& v,
            std::vector<Eigen::Vector3d>& perPatch
        ) const;

        //- The contact patches' names, in the order of addPatchForces
        const wordList& patchNames() const
        {
            return names_;
        }

        //- Forget the failed iterates counted so far (a solve begins)
        void clearCrossings()
        {
            crossings_ = 0;
        }

        //- Failed iterates since the last call (all processors: called
        //  by all); the first time there are some, a warning in the log
        label takeCrossings();

        void describe(Ostream& os) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
