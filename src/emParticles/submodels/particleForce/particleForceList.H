/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::particleForceList

Description
    The forces the cloud's 'forces' dictionary names, each constructed only
    when named, and evaluated only when it has a strength somewhere
    (setStrengths: a magnetization with gamma 0 for every particle, or in a
    uniform B, a Lorentz force without charge or with E and B zero
    everywhere at every time is named at zero strength and skipped).
    linearize() sums them into the particle's linearized force and,
    separately, the coupled ones (those that react on the fluid,
    particleForce::coupled()) into the force whose negative the fluid
    receives (Eq. 6.6). The coupled forces are added first, so the coupled
    sum is the total's first part, taken without a second evaluation.

Usage
    \verbatim
    forces
    {
        lorentz         {}              // lorentzParticleForce.H
        magnetization   {}              // magnetizationParticleForce.H
        drag            { law Chow; }   // dragParticleForce.H
    }
    \endverbatim

SourceFiles
    particleForceList.C

\*---------------------------------------------------------------------------*/

#ifndef particleForceList_H
#define particleForceList_H

#include "particleForce.H"
#include "PtrList.H"
#include <vector>

namespace Foam
{

class particleForceList
{
    //- In the order of the dictionary
    PtrList<particleForce> forces_;

    //- Indices into forces_: the coupled forces first
    labelList order_;

    //- Number of coupled forces
    label nCoupled_;

    //- Is force k (in the order of the dictionary) evaluated? Not when
    //  named at zero strength (setStrengths)
    boolList evaluated_;

public:

    //- Construct the forces named in the 'forces' dictionary
    particleForceList
    (
        const dictionary& dict,
        externalFieldTable& fields,
        const incompressibleFluid& fluid
    );


    // Member Functions

        label size() const
        {
            return forces_.size();
        }

        //- The force of the given type name, or nullptr if not named
        const particleForce* find(const word& name) const;

        //- Is every force's linearization independent of the velocity
        //  (particleForce::velocityIndependentLinearization)?
        bool velocityIndependentLinearization() const;

        void setTime(const scalar t);

        //- The linearized total force F and its coupled part *Fcoupled
        //  at the iterate 'in' (Fcoupled nullptr: not wanted, one-way)
        void linearize
        (
            const particleForceInput& in,
            emp::LinearizedForce& F,
            emp::LinearizedForce* Fcoupled
        ) const;

        //- Each force's own linearization at the iterate 'in', in the
        //  order of the dictionary (names()): F[k] of force k alone
        void linearizeEach
        (
            const particleForceInput& in,
            std::vector<emp::LinearizedForce>& F
        ) const;

        //- The forces' type names, in the order of the dictionary
        wordList names() const;

        //- One log line per force
        void describe(Ostream& os) const;

        //- The names of the forces not named (not simulated)
        wordList inactive() const;

        //- Collective: the largest |Q| and |gamma| over the particles on
        //  every processor decide which forces vanish (vanishes()): those
        //  are not evaluated until a particle gives them a strength (an
        //  injection). Returns whether that changed a force's state
        bool setStrengths(const scalar maxQ, const scalar maxGamma);

        //- The names of the forces named at zero strength (not evaluated)
        wordList zeroStrength() const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
