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
    stable (a first iterate whose forces cannot change at the next one,
    nothing depending on the iterate's position or velocity, is taken as
    the fixed point and counted as two iterates: doc/numerics.md Sec. 2);
    or, with scheme exponential, the exponential step of
    kernels/exponentialUpdate.H (doc/numerics.md Sec. 7), which integrates
    that linear part exactly in time and the rest as a force linear in
    time over the step: exact for v x B and linear drag in fixed fields,
    so gyration and stiff drag decay by exp(-beta h/m) per step however
    large omega h and beta h/m, and second order otherwise. The
    phi-scheme with phi 0.5 (the default, the paper's) does not damp at
    large steps: the slip of a particle with h/tau_p = 18 flips sign each
    step (factor -0.8). Without pair forces each particle iterates on its own; with
    them the whole cloud iterates, a pair evaluation per iterate, at least
    two per sub-step so that the pair forces at the new positions are
    always evaluated before a sub-step is accepted (else a contact that
    begins within a sub-step would act only from the next one).

    A particle iteration that does not converge in maxIterations rejects
    the step, and the slowest particle's contraction limits the next one
    (Eq. 7.14 on the particles' iteration, doc/numerics.md Sec. 5.3): what
    each solve reports (iterationChange) goes to the solver's step control
    and run summary.

    Particle sub-steps: with subSteps n the particles take n steps of
    h = dt/n per fluid step, the fluid velocity they see interpolated
    linearly in time between the fluid's old and new fields; the fluid
    receives the coupled forces averaged over the sub-steps (with the
    scheme's own weights, or for the exponential step their exact integral
    along the step), so the momentum it gains is exactly what the particles
    lose.

    Fields at the iterates (doc/numerics.md Sec. 8): each iterate of a
    (sub)step is tracked, a copy of the particle (a probe, on the stack)
    moved by OpenFOAM's barycentric tracking from the step's start along
    the straight line to the iterate, exactly as the cloud will move the
    particle to its accepted end state (setTrackingVelocity). The
    fields are evaluated where the probe ends, in its cell: the fluid
    velocity (fluidVelocityAtParticle.H), volField E and B (their
    interpolation) and the analytic fields. A probe whose line reaches a
    patch takes the patch's rule without its bookkeeping
    (particlePatchInteraction::probe): a rebound reflects its position and
    velocity, and the forces are evaluated at the reflected state; a
    cyclic moves it across; at escape and stick walls it stops at the
    face, where it is evaluated. Fields are thus never evaluated beyond a
    wall. In parallel a probe that reaches a processor boundary stops
    there (the cloud's move hands the particle over afterwards, as
    before): if that was its first boundary face the iterate is evaluated
    at its own position, analytic fields as in a serial run and mesh
    fields extrapolated from the last cell on this processor; after a
    wall, at the processor face. A reinsert patch in parallel stops the
    probe at the face. The scheme's own
    iterate (position and velocity) stays on the straight, unreflected
    line, so that its fixed-point iteration converges as before; the
    cloud's move applies the reflection to the accepted state. Iterates
    are tracked only when something depends on where they are: drag with
    an interpolated fluid velocity, or a field that is not uniform. A
    probe costs a copy of the particle and one barycentric track per
    iterate (none for the first iterate, the step's start): no
    allocation.

    Walls of type contact (wallInteraction.H) add their force at every
    iterate's position and velocity, as the pair forces do; with them
    every particle takes at least two iterates per sub-step (the first is
    the start state), and an iterate whose centre reaches a contact wall
    rejects the step.

Usage
    In constant/<cloud>Properties:
    \verbatim
    motion          dynamic;

    integration
    {
        scheme          phi;        // phi (default) or exponential
        phi             0.5;        // [0, 1]: 0 explicit, 0.5 trapezoidal;
                                    // scheme phi only (exponential: none)
        tolerance       1e-12;      // relative velocity change, (0, 0.1]
        maxIterations   50;         // per (sub)step, >= 2; not converged:
                                    // the step is rejected
        desiredIterations 10;       // the step control's target for the
                                    // slowest particle, [2, maxIterations]
                                    // (default min(10, maxIterations))
        subSteps        1;          // particle steps per fluid step, >= 1
        errorInterval   10;         // steps between error estimates, 0 off
        errorSamples    8;          // particles per processor it samples
    }

    fluidVelocity { interpolation cellPoint; }  // fluidVelocityAtParticle.H
    forces { drag { law Chow; } lorentz {} }    // particleForceList.H
    pairInteractions { ... }                    // optional, pairInteraction.H
    writeForces     no;     // yes: each force's field at write times,
                            // forceBreakdown.H
    \endverbatim

SourceFiles
    phiSchemeMotion.C

\*---------------------------------------------------------------------------*/

#ifndef phiSchemeMotion_H
#define phiSchemeMotion_H

#include "particleMotion.H"
#include "particleForceList.H"
#include "pairInteraction.H"
#include "wallInteraction.H"
#include "stepScheme.H"
#include "Enum.H"
#include "forceBreakdown.H"
#include "fluidVelocityAtParticle.H"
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
        //- The per-particle step: phi-scheme (with its phi) or exponential
        emp::StepScheme scheme;
        scalar tolerance;
        label maxIterations;
        label desiredIterations;
        label subSteps;

        //- Step doubling every errorInterval steps (0: off) on the first
        //  errorSamples particles of each processor
        label errorInterval;
        label errorSamples;
    };


private:

    // Private Data

        static const Enum<emp::StepScheme::type> schemeNames;

        const integrationControls controls_;

        particleForceList forces_;

        //- nullptr when the cloud names no pairInteractions
        autoPtr<pairInteraction> pairs_;

        //- nullptr when no patch has type contact
        autoPtr<wallInteraction> walls_;

        //- Each model's force over the steps that end at write times
        //  (writeForces; output only, filled as the forces are evaluated)
        mutable forceBreakdown breakdown_;

        //- The fluid velocity drag sees at an iterate
        fluidVelocityAtParticle fluidVelocity_;

        //- Is drag named (does any force use the fluid velocity)?
        const bool usesFluid_;

        //- Are iterates tracked (does anything depend on where they are)?
        const bool trackIterates_;

        //- Is a particle's first iterate already its fixed point? So when
        //  its forces depend neither on the iterate's position (nothing
        //  tracked, no pair forces, no contact walls) nor on its velocity
        //  (particleForceList::velocityIndependentLinearization): the
        //  second iterate would take the same forces and repeat the first
        //  bit for bit
        const bool firstIterateExact_;

        //- Does the fluid receive the coupled forces (twoWay)? Else their
        //  per-particle lists stay empty and nothing is averaged
        const bool twoWay_;

        //- Is the force at a step's end the next step's F(t)? So when the
        //  first iterate is exact (the linearization depends on neither
        //  the iterate's position nor its velocity), no field changes in
        //  time and writeForces is off (its breakdown records each
        //  evaluation): a particle at the same place in the list that sees
        //  at t the mean fluid velocity it saw at the previous t + dt takes
        //  that step's end force instead of a new linearization
        //  (doc/numerics.md Sec. 11; the debug switch emParticleCloud
        //  checks each such force against the linearization)
        const bool holdEndForce_;


        // State of the step, in cloud order (lists that keep their
        // memory when a processor's particle count falls: no reallocation
        // and first touch of fresh pages per step, as std::vector)

            //- The particles (their properties) of the step
            DynamicList<const emParticle*> particles_;

            //- State at t, and the last solve's end at t + dt (before
            //  the step's first solve: not set)
            std::vector<emp::ParticleState> start_, end_;

            //- Total and coupled force at t, linearized
            std::vector<emp::LinearizedForce> F0_;
            std::vector<emp::CoupledForce> coupled0_;

            //- Mean fluid velocity over each particle at t
            DynamicList<vector> Uf0_;

            //- Does particle i see the fluid velocity interpolated at its
            //  iterates (else the mean over its cells)?
            std::vector<bool> pointwise_;

            //- The particles whose F(t) waits for the other processors'
            //  part of their mean fluid velocity (without pair forces)
            DynamicList<label> deferred_;

            //- With holdEndForce_: the particles' ids in the list's order
            //  of the step (unique over the run), and do F1_, coupled1_
            //  and Uf1_ hold the last solve's end for them?
            DynamicList<label> ids_;
            bool endForceHeld_;

            //- No solve yet in this step: the previous iterate is start_
            //  (end_ is not a copy of it)
            bool firstSolve_;

            //- Particles per cell (responseToFluid; zero between calls)
            mutable labelList perCell_;

            //- Forces F(t) taken from the step before, and evaluated,
            //  over the run on this processor
            label nHeld_;
            label nStartForces_;


        // Work arrays of one sub-solve

            //- State at the start of sub-steps after the first (the first
            //  starts from start_: with one sub-step these stay empty) and
            //  the current iterate (after the last sub-step: the step's
            //  end)
            std::vector<emp::ParticleState> s_, next_;

            //- Total and coupled force at the start of sub-steps after the
            //  first, linearized (the first's are F0_ and coupled0_)
            std::vector<emp::LinearizedForce> F0sub_;
            std::vector<emp::CoupledForce> coupled0sub_;

            //- Linearized total and coupled force of the current iterate
            std::vector<emp::LinearizedForce> F1_;
            std::vector<emp::CoupledForce> coupled1_;

            //- Coupled force averaged over the step
            std::vector<Eigen::Vector3d> stepCoupled_;

            //- Mean fluid velocity over each particle at t + dt
            DynamicList<vector> Uf1_;

        //- With pair forces (the cloud iterates as a whole, every
        //  particle the same number of iterates), per particle in the
        //  current sub-step: the relative change of its first and of its
        //  last iterate (without pair forces: empty, each particle's own
        //  loop)
        std::vector<scalar> firstChange_, lastChange_;

        //- What the last solve did, for the step control and the summary
        iterationChange report_;

        //- Accepted steps so far, and the last step's error estimate
        label nAccepted_;
        errorEstimate stepError_;

        //- The accepted step's dt, for the tracking velocities
        scalar trackingDt_;


    // Private Member Functions

        static integrationControls readControls(const dictionary& dict);

        //- Evaluate the time dependences of the fields and forces
        void setTime(const scalar t);

        //- Collective: the forces named at zero strength over the cloud's
        //  particles (particleForceList::setStrengths); returns whether a
        //  force's state changed
        bool setStrengths();

        //- The names of the forces named at zero strength, one line
        void describeZeroStrength(Ostream& os) const;

        //- Where linearize() puts the coupled part: P when two-way, else
        //  nullptr (not wanted)
        emp::LinearizedForce* coupledPart(emp::LinearizedForce& P) const
        {
            return twoWay_ ? &P : nullptr;
        }

        //- Two-way: the coupled part P of particle i's force into its
        //  entry of a list of coupled forces (one-way: the lists are
        //  empty, nothing is stored). A coupled part with Q v x B stops:
        //  the lists keep none (drag is the one coupled force)
        void storeCoupled
        (
            std::vector<emp::CoupledForce>& list,
            const label i,
            const emp::LinearizedForce& P
        ) const;

        //- What a probe's track met: boundary faces reached, and did it
        //  stop at a processor boundary?
        struct probeTrack
        {
            label patchHits;
            bool leftProcessor;
        };

        //- Track the probe, a copy of particle i at the step's start, to
        //  the iterate s
        probeTrack track
        (
            const label i,
            const emp::ParticleState& s,
            emParticle& probe
        ) const;

        //- The linearized total and coupled force on particle i at its
        //  iterate s (tracked there when trackIterates_) at the fraction
        //  theta of the step, plus its pair force
        void linearize
        (
            const label i,
            const emp::ParticleState& s,
            const scalar theta,
            emp::LinearizedForce& F,
            emp::LinearizedForce* Fcoupled
        ) const;

        //- The mean fluid velocity over particle i (cell or mean) at the
        //  fraction theta of the step
        vector meanFluidVelocity(const label i, const scalar theta) const;

        //- The forces of 'in' on particle i, plus its pair force
        void linearizeAt
        (
            const label i,
            const particleForceInput& in,
            emp::LinearizedForce& F,
            emp::LinearizedForce* Fcoupled
        ) const;

        //- What one iterate of a particle did: has it converged, and its
        //  velocity change relative to |v|
        struct particleIteration
        {
            bool converged;
            scalar relativeChange;
        };

        //- Iterate 'iter' (from 1) of particle i from s0 and its force F0
        //  at the fraction theta of a sub-step of size h: into next_[i],
        //  F1_[i] and its coupled force
        particleIteration iterate
        (
            const label i,
            const label iter,
            const emp::ParticleState& s0,
            const emp::LinearizedForce& F0,
            const scalar theta,
            const scalar h
        );

        //- iterateParticle where the first iterate is exact
        //  (firstIterateExact_): one iterate, converged
        inline bool exactIterate
        (
            const label i,
            const emp::ParticleState& s0,
            const emp::LinearizedForce& F0,
            const scalar theta,
            const scalar h
        );

        //- Particle i's iterates to convergence (or maxIterations), its
        //  figures into report_; without pair forces. Has it converged?
        bool iterateParticle
        (
            const label i,
            const emp::ParticleState& s0,
            const emp::LinearizedForce& F0,
            const scalar theta,
            const scalar h
        );

        //- Iterate sub-step 'sub' to convergence (or maxIterations)
        void iterateSubStep(const label sub, const scalar h);

        //- omega h = |Q| |B| h/m of particle i's current iterate (of its
        //  force F)
        scalar omegaH(const label i, const scalar h) const;
        scalar omegaH
        (
            const emp::LinearizedForce& F,
            const label i,
            const scalar h
        ) const;

        //- The relative round-off floor of an update of the given omega h
        static scalar roundOff(const scalar omegaH);

        //- Particle i's iterations k, the relative changes of its first
        //  and last iterate, e1 and ek, and its stiffness into report_
        //  (iteration count, step ratio, omega h, h/tau_p)
        void addToReport
        (
            const label i,
            const label k,
            const scalar e1,
            const scalar ek,
            const scalar h
        );

        //- Particle i's velocity change from the previous solve's end,
        //  and its velocity, into report_
        void addChange(const label i);

        //- Particle i alone over the step in n sub-steps, its pair force
        //  frozen at the last evaluation (the error estimate's runs)
        emp::ParticleState integrateAlone(const label i, const label n);

        //- Step doubling on the sampled particles into stepError_
        void estimateError();

        //- Particle i's mean fluid velocity at t (from U0) and its force
        //  F(t) at the step's start; from >= i: F0_[from] holds the
        //  previous step's end force of this particle (its place in the
        //  list then), valid if the fluid velocity it sees is the same
        void startForce
        (
            const label i,
            const volVectorField& U0,
            const label from = -1
        );

        //- Stop if the held F(t) of particle i is not what a
        //  linearization gives (debug)
        void checkHeldForce(const label i) const;

        //- Close the sub-step of size h: its coupled force into the step
        //  mean, the force at its end as F(t) of the next
        void closeSubStep(const label sub, const scalar h);

        //- State and linearized total force at the start of sub-step sub
        const std::vector<emp::ParticleState>& subStart(const label sub)
        const
        {
            return sub == 0 ? start_ : s_;
        }

        const std::vector<emp::LinearizedForce>& subStartForce
        (
            const label sub
        ) const
        {
            return sub == 0 ? F0_ : F0sub_;
        }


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

        virtual void acceptStep();

        virtual void setTrackingVelocity(const label i, emParticle& p)
        const;

        virtual const particleForce* force(const word& name) const
        {
            return forces_.find(name);
        }

        virtual const wallInteraction* walls() const
        {
            return walls_.get();
        }

        virtual errorEstimate stepError() const
        {
            return stepError_;
        }

        //- Cell sampling: the most particles in one cell, when every
        //  particle reads the cell it is in; else (interpolated, or a
        //  particle over several cells) the particle count
        virtual fluidResponse responseToFluid() const;

        virtual scalar takePairTime()
        {
            return pairs_.valid() ? pairs_->takeTime() : 0;
        }

        virtual void writeFields(const Cloud<emParticle>& c) const
        {
            breakdown_.write(c);
        }

        virtual void describe(Ostream& os) const;

        virtual void describeEffects(Ostream& os) const;

        virtual void info(Ostream& os) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
