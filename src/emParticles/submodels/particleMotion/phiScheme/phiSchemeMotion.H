/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::phiSchemeMotion

Description
    Dynamic motion: Newton's law m dv/dt = F under the named forces
    (particleForceList) and pair interactions (pairInteraction), integrated
    with the phi-scheme of Eqs. (5.11)-(5.13) (kernels/particleUpdate.H,
    doc/numerics.md Sec. 1-3):

        v1 = v0 + h/m (phi F(t + h) + (1 - phi) F(t)),
        r1 = r0 + h (phi v1 + (1 - phi) v0),

    per particle a fixed-point iteration over the nonlinear forces with the
    linear part (Q v x B, drag's beta v) solved exactly, so any omega h is
    stable. Without pair forces each particle iterates on its own; with
    them the whole cloud iterates, a pair evaluation per iterate, at least
    two per sub-step so that the pair forces at the new positions are
    always evaluated before a sub-step is accepted (else a contact that
    begins within a sub-step would act only from the next one).

    Particle sub-steps: with subSteps n the particles take n steps of
    h = dt/n per fluid step, the fluid velocity they see interpolated
    linearly in time between the fluid's old and new fields; the fluid
    receives the coupled forces averaged over the sub-steps, so the
    momentum it gains is exactly what the particles lose.

    Mesh fields (fluid velocity, volField external fields) are taken at the
    cell the particle starts the step in; analytic fields at the iterate's
    own position.

Usage
    In constant/<cloud>Properties:
    \verbatim
    motion          dynamic;

    integration
    {
        phi             0.5;        // [0, 1]: 0 explicit, 0.5 trapezoidal
        tolerance       1e-12;      // relative velocity change, (0, 0.1]
        maxIterations   50;         // per (sub)step, >= 1
        subSteps        1;          // particle steps per fluid step, >= 1
    }

    forces { drag { law Chow; } lorentz {} }    // particleForceList.H
    pairInteractions { ... }                    // optional, pairInteraction.H
    \endverbatim

SourceFiles
    phiSchemeMotion.C

\*---------------------------------------------------------------------------*/

#ifndef phiSchemeMotion_H
#define phiSchemeMotion_H

#include "particleMotion.H"
#include "particleForceList.H"
#include "pairInteraction.H"
#include "particleUpdate.H"
#include <vector>

namespace Foam
{

class phiSchemeMotion
:
    public particleMotion
{
public:

    //- Settings of the per-particle iteration
    struct integrationControls
    {
        scalar phi;
        scalar tolerance;
        label maxIterations;
        label subSteps;
    };


private:

    // Private Data

        const integrationControls controls_;

        particleForceList forces_;

        //- nullptr when the cloud names no pairInteractions
        autoPtr<pairInteraction> pairs_;


        // State of the step, in cloud order

            //- The particles (their properties) of the step
            List<const emParticle*> particles_;

            //- State at t, and the accepted iterate at t + dt
            std::vector<emp::ParticleState> start_, end_;

            //- Total and coupled force at t
            std::vector<Eigen::Vector3d> F0_, coupled0_;

            //- Mean fluid velocity over each particle at t
            List<vector> Uf0_;

            //- Position of each particle at t (converted once per step)
            List<point> x0_;


        // Work arrays of one sub-solve

            //- State at the sub-step's start and its current iterate
            std::vector<emp::ParticleState> s_, next_;

            //- Total and coupled force at the sub-step's start
            std::vector<Eigen::Vector3d> F0sub_, coupled0sub_;

            //- Linearized total and coupled force of the current iterate
            std::vector<emp::LinearizedForce> F1_, coupled1_;

            //- Coupled force averaged over the step
            std::vector<Eigen::Vector3d> stepCoupled_;

            //- Mean fluid velocity over each particle at t + dt
            List<vector> Uf1_;

        //- Largest number of iterations a particle needed in the last solve
        label maxIterationsUsed_;

        //- Particles whose iteration did not converge in the last solve
        label nNotConverged_;


    // Private Member Functions

        static integrationControls readControls(const dictionary& dict);

        //- Evaluate the time dependences of the fields and forces
        void setTime(const scalar t);

        //- The linearized total and coupled force on particle i at the
        //  state s, seeing the fluid velocity Uf, plus its pair force
        void linearize
        (
            const label i,
            const emp::ParticleState& s,
            const vector& Uf,
            emp::LinearizedForce& F,
            emp::LinearizedForce& Fcoupled
        ) const;

        //- Iterate sub-step 'sub' to convergence (or maxIterations)
        void iterateSubStep(const label sub, const scalar h);

        //- Close the sub-step: its coupled force into the step mean, the
        //  force at its end as F(t) of the next
        void closeSubStep();


public:

    TypeName("dynamic");

    phiSchemeMotion(const dictionary& cloudProperties, const context& cloud);


    // Member Functions

        const integrationControls& controls() const
        {
            return controls_;
        }

        virtual void beginStep();

        virtual iterationChange solve();

        virtual void setTrackingVelocities();

        virtual const particleForce* force(const word& name) const
        {
            return forces_.find(name);
        }

        virtual scalar takePairTime()
        {
            return pairs_.valid() ? pairs_->takeTime() : 0;
        }

        virtual void describe(Ostream& os) const;

        virtual void describeEffects(Ostream& os) const;

        virtual void info(Ostream& os) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
