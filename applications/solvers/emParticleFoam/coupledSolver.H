/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::coupledSolver

Description
    The time step of emParticleFoam as named phases, each a member function:
    advance() runs attempts of the staggered iteration of one step
    t -> t + dt (doc/numerics.md Sec. 4, 5) and acts on each attempt's
    verdict in plain sight: accept, or restart from t with the smaller dt
    Eq. (7.14) asks for, or stop at the dt floor. attempt() runs the
    iterates K = 1, 2, ... at one dt and returns the verdict; iterate() is
    one fluid solve and one particle solve and returns w_K. An iterate
    whose next iterate's w is bounded by TOL is accepted without that
    iterate's fluid solve (withoutConfirmingSolve, doc/numerics.md
    Sec. 13; skipConfirmingSolve in the 'staggered' dictionary). With
    inexactInnerSolves the iterates before the one the last step ended at
    solve the pressure only to a relTol tied to the last w (innerTolerance,
    doc/numerics.md Sec. 15) and are never accepted. record() writes
    the time series row and the log; setNextDeltaT() applies the step
    control. Without a 'staggered' dictionary a step is one fluid and one
    particle solve at the fixed deltaT.

    Timing: every share of the log is wall time, summed by scopedTimer;
    the run summary adds the processor time (user + system, OpenFOAM's
    cpuTime: 10 ms ticks) from the solver's construction to the end, the
    time loop's cost that does not depend on the machine's load.

SourceFiles
    coupledSolver.C

\*---------------------------------------------------------------------------*/

#ifndef coupledSolver_H
#define coupledSolver_H

#include "incompressibleFluid.H"
#include "emParticleCloud.H"
#include "staggeredIteration.H"
#include "OFstream.H"
#include "scopedTimer.H"
#include <utility>

namespace Foam
{

class coupledSolver
{
public:

    //- Why a step iterated: not at all (accepted on w_1), the bound of
    //  the next iterate's w was above TOL, skipConfirmingSolve is off, or
    //  the iterate before the accepted one was solved inexactly
    enum class iterated { no = 0, bound = 1, full = 2, inexact = 3 };

    //- What one accepted step did
    struct stepReport
    {
        label K;
        scalar w;
        label restarts;
        scalar dt;
        emp::StepVerdict verdict;

        //- The bound of the w of the iterate after the last one taken
        //  (skipped) or of the accepted iterate's (computed before it
        //  was solved; 0 when none was computed), doc/numerics.md Sec. 13
        scalar wBound;

        //- Fluid solves of the step (its restarts included)
        label fluidSolves;

        //- Was the confirming fluid solve skipped?
        bool skipped;

        //- Why the accepted attempt iterated
        iterated why;

        //- Fluid solves of the step to a loosened pressure tolerance
        //  (inexactInnerSolves, doc/numerics.md Sec. 15)
        label inexactSolves;
    };


private:

    Time& runTime_;
    incompressibleFluid& fluid_;
    emParticleCloud& cloud_;
    const staggeredIteration staggered_;
    const label logInterval_;

    //- Steps between rows of the time series
    const label seriesInterval_;

    //- postProcessing/emParticleFoam/<startTime>/timeSeries.dat (master)
    autoPtr<OFstream> series_;

    const scalar tStart_;

    //- The step Eq. (7.14) asks for next, before landing on a write or
    //  the end time; written with each time (uniform/emParticleFoam)
    scalar nextDeltaT_;

    //- The ladder rung of nextDeltaT_ (stepControl.H onLadder; with
    //  dtLadder > 0), whose hysteresis the next verdict starts from;
    //  written with each time (uniform/emParticleFoam, dtRung)
    int dtRung_;

    //- The time the write times count from: the start of the run that
    //  began the schedule, carried across restarts (uniform/emParticleFoam)
    //  while writeInterval stays, so that a restart lands where the
    //  continuous run does
    scalar writeOrigin_;
    const wallClock::time_point started_;

    //- The processor time at construction (Time's cpuTime)
    const double cpuStarted_;
    double fluidTime_, particleTime_, pairTime_, outputTime_;

    //- The particle phase (pairs included) of the run's first step, which
    //  allocates and first touches the step's per-particle arrays
    double firstStepParticleTime_;
    label nSteps_, nFluidSolves_;
    scalar sumK_;

    //- Confirming fluid solves skipped, steps iterated because the
    //  bound was above TOL and because skipConfirmingSolve is off
    label nSkipped_, nIteratedByBound_, nIteratedFull_;

    //- Fluid solves to a loosened pressure tolerance (doc/numerics.md
    //  Sec. 15)
    label nInexactSolves_;

    //- The last accepted step's K and w_1, which decide which iterates
    //  of the next step are solved inexactly; written with each time
    //  (uniform/emParticleFoam)
    label lastK_;
    scalar lastW1_;

    //- w_1 of the current attempt
    scalar stepW1_;

    //- The fluid cells of all processors and sum |U^K| of the last
    //  iterate (the bound's relative fluid part)
    const label nCellsTotal_;
    scalar fluidMagnitude_;

    //- The last particle solve: its iteration, stiffness and step ratio
    emParticleCloud::iterationChange particles_;

    //- What the run did, for the summary (runSummary beside timeSeries.dat)
    struct runStatistics
    {
        label maxK = 0;
        label restarts = 0;
        label particleRejects = 0;
        label acceptedAtKd = 0;
        scalar dtMin = GREAT;
        scalar dtMax = 0;
        scalar omegaH = 0;
        scalar hOverTau = 0;
        label particleIterations = 0;
        label errorEstimates = 0;
        scalar positionError = 0;
        scalar velocityError = 0;
        //- The estimates summed over the steps: each sample stands for
        //  the steps since the one before (doc/numerics.md Sec. 5.4)
        scalar positionErrorSum = 0;
        scalar velocityErrorSum = 0;
        //- The last sample and the step it was taken at
        scalar lastPositionError = 0;
        scalar lastVelocityError = 0;
        label lastEstimateStep = 0;
    };
    runStatistics stats_;

    //- Each likely-inaccurate condition is warned about once
    mutable bool warnedOmegaH_, warnedKd_, warnedReject_;


    // Private Member Functions

        //- The pressure relTol of iterate K's fluid solve: 0 (the case's
        //  tolerances) or, for an inner iterate with inexactInnerSolves,
        //  inexactFactor min(wLast, 1), wLast the w of the iterate
        //  before (doc/numerics.md Sec. 15)
        scalar innerTolerance(const label K, const scalar wLast) const;

        //- Iterate K: the fluid with the particle forces of iterate K-1
        //  (its pressure to relTol when > 0), the particles with the
        //  fluid of iterate K; returns w_K
        scalar iterate(const scalar relTol);

        //- Collective: the bound of w_(K+1) after iterate K, from the
        //  fluid's bound of its next change (doc/numerics.md Sec. 13)
        scalar confirmingBound() const;

        //- The verdict 'iterate' after iterate K reconsidered: accepted
        //  when the bound of w_(K+1) is at most TOL (the verdict Eq. (7.14)
        //  gives with that bound as w_(K+1)), else kept; into report
        emp::StepVerdict withoutConfirmingSolve
        (
            const emp::StepVerdict& verdict,
            const scalar w0,
            stepReport& report
        ) const;

        //- Iterates K = 1, 2, ... at the current dt until Eq. (7.14)
        //  accepts, asks for a restart or fails; K and w_K into report
        emp::StepVerdict attempt(stepReport& report);

        //- Back to t with the step the verdict asks for
        void restart(const emp::StepVerdict& verdict);

        //- Stop: the step would fall below the dt floor
        void fail(const stepReport& report) const;

        //- dt shortened (never lengthened) to land on the next write time
        //  (writeControl adjustableRunTime) and on endTime, in at most two
        //  equal steps
        scalar landed(const scalar dt) const;

        //- On a restart: the state the run wrote with its start time
        void readState();

        //- On a restart: the time's value from uniform/time, not from the
        //  folder's name (they differ in the last bits with adaptive
        //  steps), so that a restart equals the continuous run to the bit
        void readTimeValue();

        //- The state a restart needs, written last: the marker of a
        //  complete time
        void writeState() const;

        void writeSeries(const stepReport& report);

        //- The accepted step into the run statistics, and the warnings it
        //  calls for
        void addToStatistics(const stepReport& report);

        //- The step-doubling estimates (position, velocity) summed over
        //  the steps since the start: a bound on the error at the end
        //  when the motion does not expand errors (doc/numerics.md
        //  Sec. 5.4)
        std::pair<scalar, scalar> summedErrors() const;

        //- runSummary beside timeSeries.dat (master): the summary as an
        //  OpenFOAM dictionary, rewritten at every write time and the end
        void writeSummary() const;

        void log(const stepReport& report) const;


public:

    //- Read and check the solver's settings; writes nothing (start())
    coupledSolver
    (
        Time& runTime,
        incompressibleFluid& fluid,
        emParticleCloud& cloud
    );


    // Member Functions

        //- The first output, once every input is checked (the cloud, the
        //  fluid, and the constructor's staggered, logInterval, deltaT):
        //  opens the time series, the cloud's first output (trajectories)
        void start();

        //- Advance fluid and particles over the step just begun (after
        //  runTime++) until it is accepted
        stepReport advance();

        //- The next dt: Eq. (7.14) within dt_lim, landing on write times
        //  and endTime by shortening only
        void setNextDeltaT(const stepReport& report);

        //- Write the time's fields and cloud (when a write time), then the
        //  solver's state
        void write();

        //- Time series row every timeSeriesInterval steps, the log line
        //  every logInterval steps (and both at write times and the end)
        void record(const stepReport& report);

        //- The closing summary: steps, K, restarts, dt range, particle
        //  iteration and stiffness, wall time by phase (log and runSummary)
        void summary() const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
