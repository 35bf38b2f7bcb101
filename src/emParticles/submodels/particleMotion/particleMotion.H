/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::particleMotion

Description
    How the particles move over a time step t -> t + dt, selected by the
    cloud's 'motion' key:
      - tracer:    each particle moves with the fluid velocity of its cell
                   (tracerMotion.H);
      - ballistic: each particle keeps its velocity; only patches change it
                   (ballisticMotion.H);
      - dynamic:   Newton's law under the named forces and pair
                   interactions, integrated with the phi-scheme
                   (phiSchemeMotion.H).

    The staggered iteration calls beginStep() once per step, solve() once
    per fluid iterate (with the fluid frozen at that iterate), and, when
    the step is accepted, acceptStep() and setTrackingVelocity() of each
    particle before the cloud tracks it along Ustep (as the cloud's move
    reaches it, in one pass: moveParticles.H).

SourceFiles
    particleMotion.C

\*---------------------------------------------------------------------------*/

#ifndef particleMotion_H
#define particleMotion_H

#include "emParticle.H"
#include "Cloud.H"
#include "incompressibleFluid.H"
#include "externalFieldTable.H"
#include "particlePatchInteraction.H"
#include "particleFluidExchange.H"
#include "runTimeSelectionTables.H"

namespace Foam
{

class particleForce;
class wallInteraction;

/*---------------------------------------------------------------------------*\
                        Class particleMotion Declaration
\*---------------------------------------------------------------------------*/

class particleMotion
{
public:

    //- What of the cloud a motion model may use
    struct context
    {
        Cloud<emParticle>& particles;
        incompressibleFluid& fluid;
        externalFieldTable& fields;
        particlePatchInteraction& patches;
        particleFluidExchange& exchange;

        //- The lazy tracking's cells (nullptr: tracking always)
        const convexCells* fastCells;
    };

    //- Sums over the particles for the staggered iteration's error
    //  (doc/numerics.md Sec. 4): sum |v^K - v^(K-1)| and sum |v^K|
    //- What one particle solve reports to the step control and the run
    //  summary (reduced over processors)
    struct iterationChange
    {
        //- Sum over the particles of |v - v_previous iterate|, and of |v|
        scalar change = 0;
        scalar magnitude = 0;

        //- The dt ratio the particles' own iteration asks for, Eq. (7.14)
        //  applied to the slowest-converging particle (doc/numerics.md
        //  Sec. 5.3); GREAT when no particle restricts dt
        scalar stepRatio = GREAT;

        //- Particles whose iteration did not converge: the step must be
        //  rejected
        label notConverged = 0;

        //- The largest number of iterations a particle needed
        label iterations = 0;

        //- The largest omega h = |Q B| h/m and h/tau_p = beta h/m over the
        //  particles and sub-steps of the solve
        scalar omegaH = 0;
        scalar hOverTau = 0;

        //- The step turns v x B exactly (no phase error at any omega h)
        bool exactGyration = false;
    };


    //- The a-posteriori error estimate of the last accepted step
    //  (step doubling on sampled particles, doc/numerics.md Sec. 5.4):
    //  largest over the sampled particles, reduced; samples = 0 when the
    //  step was not sampled
    struct errorEstimate
    {
        scalar position = 0;
        scalar velocity = 0;
        label samples = 0;
    };


protected:

    context cloud_;


public:

    TypeName("particleMotion");

    declareRunTimeSelectionTable
    (
        autoPtr,
        particleMotion,
        dictionary,
        (
            const dictionary& cloudProperties,
            const context& cloud
        ),
        (cloudProperties, cloud)
    );


    // Constructors

        explicit particleMotion(const context& cloud)
        :
            cloud_(cloud)
        {}

        //- Select by the 'motion' key of the cloud properties
        static autoPtr<particleMotion> New
        (
            const dictionary& cloudProperties,
            const context& cloud
        );


    virtual ~particleMotion() = default;


    // Member Functions

        //- Start the step t -> t + dt (the particles are at t)
        virtual void beginStep()
        {}

        //- The particles' sub-solve with the fluid frozen at its current
        //  iterate; the change from the previous sub-solve
        virtual iterationChange solve()
        {
            return iterationChange();
        }

        //- The step is accepted: the motion's own bookkeeping, before
        //  the particles are tracked (none by default)
        virtual void acceptStep()
        {}

        //- Set U and Ustep for tracking of particle p, the i-th of the
        //  cloud (in the order of beginStep), after acceptStep()
        virtual void setTrackingVelocity(const label i, emParticle& p)
        const = 0;

        //- The force of the given name, nullptr if none
        virtual const particleForce* force(const word& name) const
        {
            return nullptr;
        }

        //- The contact walls' interaction, nullptr if none
        virtual const wallInteraction* walls() const
        {
            return nullptr;
        }

        //- What bounds the particles' response to a change dU of the
        //  fluid (doc/numerics.md Sec. 13): the largest number of particles
        //  whose fluid velocity reads one same cell (0: the fluid moves no
        //  particle), and 2 min(1, dt max beta/m) of the last solve, the
        //  factor of |dv| <= response |du|
        struct fluidResponse
        {
            label sampling;
            scalar response;
        };

        //- Collective: the fluidResponse of the last solve (by default the
        //  fluid moves no particle)
        virtual fluidResponse responseToFluid() const
        {
            return {0, 0};
        }

        //- Wall time of pair forces since the last call [s]
        //- The error estimate of the last accepted step
        virtual errorEstimate stepError() const
        {
            return errorEstimate();
        }

        virtual scalar takePairTime()
        {
            return 0;
        }

        //- Write the motion's own cloud fields (output only, never read
        //  back), after the particles' at a write time
        virtual void writeFields(const Cloud<emParticle>& c) const
        {}

        //- The motion, for the cloud's first log line
        virtual void describe(Ostream& os) const = 0;

        //- Log lines of the effects simulated, and of those not simulated
        virtual void describeEffects(Ostream& os) const;

        //- Appended to the cloud's one-line step summary
        virtual void info(Ostream& os) const
        {}
};

} // End namespace Foam

#endif

// ************************************************************************* //
