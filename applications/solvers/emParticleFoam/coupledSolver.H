/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::coupledSolver

Description
    The time step of emParticleFoam as named phases: advance() runs the
    staggered iteration of one step t -> t + dt (SPEC.md Sec. 6) until the
    step is accepted, restarting it with a smaller dt when Eq. (7.14) says
    so; record() writes the time series row and the log; setNextDeltaT()
    applies the step control. Without a 'staggered' dictionary a step is one
    fluid and one particle solve at the fixed deltaT.

SourceFiles
    coupledSolver.C

\*---------------------------------------------------------------------------*/

#ifndef coupledSolver_H
#define coupledSolver_H

#include "incompressibleFluid.H"
#include "emParticleCloud.H"
#include "staggeredIteration.H"
#include "OFstream.H"
#include <chrono>

namespace Foam
{

class coupledSolver
{
public:

    //- What one accepted step did
    struct stepReport
    {
        label K;
        scalar w;
        label restarts;
        scalar dt;
        emp::StepVerdict verdict;
    };


private:

    typedef std::chrono::steady_clock wallClock;

    Time& runTime_;
    incompressibleFluid& fluid_;
    emParticleCloud& cloud_;
    const staggeredIteration staggered_;
    const label logInterval_;

    //- postProcessing/emParticleFoam/<startTime>/timeSeries.dat (master)
    autoPtr<OFstream> series_;

    const scalar tStart_;
    const wallClock::time_point started_;
    double fluidTime_, particleTime_, pairTime_;
    label nSteps_, nFluidSolves_;
    scalar sumK_;


    // Private Member Functions

        static double seconds(const wallClock::time_point& since);

        //- Iterates K = 1, 2, ... of one attempt at the current dt; returns
        //  false when the step must restart (dt already reduced)
        bool iterate(stepReport& report);

        //- Back to t with the step the verdict asks for
        void restart(const emp::StepVerdict& verdict);

        void writeSeries(const stepReport& report);

        void log(const stepReport& report) const;


public:

    coupledSolver
    (
        Time& runTime,
        incompressibleFluid& fluid,
        emParticleCloud& cloud
    );


    // Member Functions

        //- Advance fluid and particles over the step just begun (after
        //  runTime++) until it is accepted
        stepReport advance();

        //- Time series row, and the log line every logInterval steps
        void record(const stepReport& report);

        //- The next dt: Eq. (7.14) within dt_lim, landing on endTime
        void setNextDeltaT(const stepReport& report);

        //- The closing summary: steps, mean K, wall time by phase
        void summary() const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
