/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::incompressibleFluid

Description
    Incompressible Newtonian fluid (doc/physics.md Sec. 6) solved with PISO
    pressure-velocity coupling as in icoFoam, with a momentum source from the
    particles (Eq. 6.6):

        ddt(U) + div(phi, U) - div(nu grad U) = -grad(p) + particleForce

    p is the kinematic pressure [m^2/s^2]; particleForce is the body force
    per unit fluid mass [m/s^2], i.e. the force density f of Eq. (6.6)
    divided by rho. It is written with each time and read back on a
    restart: the first iterate of the next step starts from it, as in a
    continuous run.

    OpenFOAM's finite-volume options (fvOptions, read from constant/ or
    system/fvOptions as OpenFOAM's solvers read them; none without the
    file) add their sources to the momentum equation and constrain it and
    U, as in pimpleFoam: e.g. meanVelocityForce drives a periodic channel
    or pipe at a given mean velocity (libfvOptions is linked).

    With 'flow prescribed' the fluid is not solved: U keeps the field read
    from the start time (uniform or not; boundary conditions may vary in
    time and are re-evaluated each step), p is optional, and the particles
    feel this flow without acting on it (the paper's Sec. 3.1).

Usage
    constant/transportProperties:
    \verbatim
    nu      1.3e-4;     // kinematic viscosity [m^2/s], > 0
    rho     1000;       // fluid density [kg/m^3], > 0 (drag, Eq. 6.5)
    flow    solved;     // solved (default) | prescribed
    \endverbatim
    Fields 0/U and 0/p (p optional when prescribed); system/fvSolution
    needs a PISO dictionary when solved. Optional system/fvOptions:
    \verbatim
    drive
    {
        type            meanVelocityForce;
        selectionMode   all;
        fields          (U);
        Ubar            (0.1 0 0);  // the mean velocity to hold [m/s]
    }
    \endverbatim
    Open ducts with OpenFOAM's own boundary conditions (v1912, no
    compiler at run time; tests/emParticleFoam/openDuctTest.C):
      - a channel's developed inflow: fixedProfile with the parabola as a
        polynomial Function1 of the wall distance,
        \verbatim
        inlet { type fixedProfile; direction (0 1 0); origin 0;
                profile polynomial (((6 0 0) (1 0 0)) ((-6 0 0) (2 0 0))); }
        \endverbatim
        (u = 6 Ubar y (H - y)/H^2 for Ubar = 1, H = 1);
      - a pipe's: the mapped inlet, which recycles the velocity a given
        offset downstream at the mean it is told (the inlet patch of
        type mappedPatch, sampleMode nearestCell, offset (0.5 0 0); U
        { type mapped; setAverage true; average (Ubar 0 0);
        interpolationScheme cell; value ...; }); fixedProfile gives only
        profiles of one coordinate;
      - outlet: p fixedValue, U zeroGradient; walls: noSlip.

SourceFiles
    incompressibleFluid.C

\*---------------------------------------------------------------------------*/

#ifndef incompressibleFluid_H
#define incompressibleFluid_H

#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "pisoControl.H"
#include "fvMatricesFwd.H"
#include "Enum.H"
#include <utility>

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class incompressibleFluid Declaration
\*---------------------------------------------------------------------------*/

class incompressibleFluid
{
public:

    enum class flowType { solved, prescribed };

    static const Enum<flowType> flowTypeNames;


private:

    // Private Data

        fvMesh& mesh_;

        flowType flow_;

        pisoControl piso_;

        //- Kinematic viscosity [m^2/s]
        dimensionedScalar nu_;

        //- Density [kg/m^3]
        scalar rho_;

        volScalarField p_;

        volVectorField U_;

        surfaceScalarField phi_;

        //- Body force from the particles per unit fluid mass [m/s^2]
        volVectorField particleForce_;

        label pRefCell_;

        scalar pRefValue_;

        //- p at the start of the step (restored on a restart)
        volScalarField pStart_;

        //- particleForce at the start of the step
        vectorField forceStart_;

        //- U of the previous iterate of the step
        vectorField Uprev_;

        //- particleForce of the last solve, to skip a repeated one
        vectorField forceSolved_;

        //- Has solve() run in this step?
        bool solvedThisStep_;

        //- Was the last solve's pressure loosened (solveIterate's relTol)?
        bool solvedInexactly_;

        // What the last solve's operator says of the next solve's change
        // (changeBound, doc/numerics.md Sec. 13)

            //- 1/A of the momentum matrix [s]
            scalarField rAU_;

            //- rho_T: bound of the 2-norm of D^-1 N (the off-diagonal part
            //  over the diagonal), sqrt(max row sum max column sum)
            scalar offDiagonal_;

            //- kappa: sqrt(max rAU/min rAU), the projection's 2-norm bound
            scalar projection_;

            //- 2-norm of U^K - U^(K-1) (iterateChange)
            scalar iterateChange2_;


    // Private Member Functions

        //- Per boundary face (from nInternalFaces on): |N_(c' c)|/d_c' of
        //  the coupled face's other side, -1 where no swap reaches
        scalarField neighbourColumnTerms
        (
            const fvVectorMatrix& UEqn,
            const scalarField& d
        ) const;

        //- The pressure solver's controls of the case (p, or pFinal for
        //  the final corrector), relTol raised to at least relTol > 0
        dictionary pressureSolver(const bool final, const scalar relTol)
            const;

        //- rAU_, offDiagonal_ and projection_ of the momentum matrix
        void boundOperator(const fvVectorMatrix& UEqn);


public:

    //- Read transportProperties and the fields of the current time
    explicit incompressibleFluid(fvMesh& mesh);


    // Member Functions

        const fvMesh& mesh() const
        {
            return mesh_;
        }

        scalar nu() const
        {
            return nu_.value();
        }

        scalar rho() const
        {
            return rho_;
        }

        const volVectorField& U() const
        {
            return U_;
        }

        const volScalarField& p() const
        {
            return p_;
        }

        flowType flow() const
        {
            return flow_;
        }

        bool prescribed() const
        {
            return flow_ == flowType::prescribed;
        }

        volVectorField& particleForce()
        {
            return particleForce_;
        }

        //- Maximum Courant number of the current flux
        scalar CourantNumber() const;

        //- Advance U, p and phi over the current time step (prescribed
        //  flow: only the boundary conditions are re-evaluated); relTol >
        //  0: every pressure solve stops at that relative tolerance at the
        //  latest (an inexact iterate, doc/numerics.md Sec. 15)
        void solve(const scalar relTol = 0);

        // The staggered iteration of a step

            //- Remember the state at t (call after the time increment)
            void beginStep();

            //- Back to the state at t, for a restart with another dt
            void restoreStepStart();

            //- Solve again only if the particle force changed since the
            //  last solve of this step or that solve was inexact (else the
            //  result is identical); relTol as solve()'s; returns whether
            //  it solved
            bool solveIterate(const scalar relTol = 0);

            //- sum |U^K - U^(K-1)| and sum |U^K| over the cells, U^0 the
            //  state at t; updates U^(K-1) (and the 2-norm changeBound
            //  reads)
            std::pair<scalar, scalar> iterateChange();

            //- Collective: a bound of the 2-norm over the cells of the
            //  change the next solveIterate() would make to U, from the
            //  change of particleForce since the last solve and of U
            //  between the last two iterates, through the last solve's
            //  operator (doc/numerics.md Sec. 13); GREAT when no solve
            //  has run in this step or the operator gives no bound
            scalar changeBound() const;

        //- sum(U V) over the cells of all processors [m^4/s]
        vector volumeIntegralU() const;

        //- Fluid momentum, rho sum(U V) [kg m/s]
        vector momentum() const;

        //- Volume-weighted mean velocity
        vector meanU() const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
