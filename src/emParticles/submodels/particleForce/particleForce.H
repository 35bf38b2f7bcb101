/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::particleForce

Description
    A force on one particle, contributed to the new-time force of the
    phi-scheme in its linearized form (emp::LinearizedForce, kernels/
    particleUpdate.H): F(v) = Q v x B + beta (u - v) + Fexplicit. The parts
    linear in the velocity (Q B from the Lorentz force, beta from drag) are
    solved exactly per particle; everything else goes into Fexplicit.
    Forces only add to F (emp::addMagnetic, emp::addDrag, Fexplicit +=).

    A coupled force reacts on the fluid: minus its value is the particles'
    momentum source of Eq. (6.6) (drag). The others (Lorentz,
    magnetization) act on the particles alone.

    Runtime selectable by the keyword of its sub-dictionary in the cloud's
    'forces' dictionary; a force that is not named is not constructed. A
    force gets the cloud's external fields (constructed on first request)
    and the fluid's properties, nothing else of the cloud.

SourceFiles
    particleForce.C

\*---------------------------------------------------------------------------*/

#ifndef particleForce_H
#define particleForce_H

#include "emParticle.H"
#include "externalFieldTable.H"
#include "incompressibleFluid.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "particleUpdate.H"

namespace Foam
{

//- What a force may use of one particle at one iterate
struct particleForceInput
{
    //- The particle (radius, density, charge, gamma, ...)
    const emParticle& p;

    //- Position of the iterate (where it was tracked to)
    const vector& x;

    //- Velocity of the iterate
    const vector& v;

    //- The cell that holds x
    const label celli;

    //- The fluid velocity the particle sees at the iterate: interpolated
    //  at x, or the mean over the particle, Eq. (6.5) <v_f>_i
    //  (phiSchemeMotion.H)
    const vector& Uf;

    //- The particle or its probe tracked to x (tet and barycentric
    //  coordinates for mesh fields); nullptr when x was not tracked
    const particle* at;
};


/*---------------------------------------------------------------------------*\
                        Class particleForce Declaration
\*---------------------------------------------------------------------------*/

class particleForce
{
public:

    TypeName("particleForce");

    declareRunTimeSelectionTable
    (
        autoPtr,
        particleForce,
        dictionary,
        (
            externalFieldTable& fields,
            const incompressibleFluid& fluid,
            const dictionary& dict
        ),
        (fields, fluid, dict)
    );


    // Constructors

        particleForce() = default;

        //- Select by name (the sub-dictionary keyword)
        static autoPtr<particleForce> New
        (
            const word& name,
            externalFieldTable& fields,
            const incompressibleFluid& fluid,
            const dictionary& dict
        );


    virtual ~particleForce() = default;


    // Member Functions

        //- Evaluate time dependences (fields) at time t
        virtual void setTime(const scalar t)
        {}

        //- Does the force react on the fluid (Eq. 6.6)?
        virtual bool coupled() const
        {
            return false;
        }

        //- Is the linearization the same at every velocity (the force
        //  affine in v with coefficients independent of v, as Q v x B or
        //  beta (u - v) at a constant beta)? Then the phi-scheme's linear
        //  solve is exact in v, and with nothing depending on the
        //  iterate's position a second iterate repeats the first bit for
        //  bit (phiSchemeMotion.C). The default is the safe answer
        virtual bool velocityIndependentLinearization() const
        {
            return false;
        }

        //- Is the force zero for every particle whose |Q| and |gamma| are
        //  at most maxQ and maxGamma, at every position and time? Then it
        //  is named at zero strength and not evaluated (the log says so)
        virtual bool vanishes
        (
            const scalar maxQ,
            const scalar maxGamma
        ) const
        {
            return false;
        }

        //- Add this force to the linearized force F
        virtual void add
        (
            const particleForceInput& in,
            emp::LinearizedForce& F
        ) const = 0;

        //- One line for the log: what this force is and uses
        virtual void describe(Ostream& os) const = 0;
};

} // End namespace Foam

#endif

// ************************************************************************* //
