/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    The one clock of the project's timing: wall time (std::chrono's
    steady clock), so that the shares the log reports (fluid, particles,
    pairs) add up to the elapsed time. A scopedTimer adds the wall time of
    its scope to a running total.

Usage
    \verbatim
    double fluidTime = 0;
    {
        const scopedTimer timer(fluidTime);
        fluid.solve();
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef scopedTimer_H
#define scopedTimer_H

#include <chrono>

namespace Foam
{

typedef std::chrono::steady_clock wallClock;

//- Wall time since 'since' [s]
inline double wallSeconds(const wallClock::time_point& since)
{
    return std::chrono::duration<double>(wallClock::now() - since).count();
}


//- Adds the wall time from its construction to its destruction to a total
class scopedTimer
{
    double& total_;

    const wallClock::time_point started_;

public:

    explicit scopedTimer(double& total)
    :
        total_(total),
        started_(wallClock::now())
    {}

    scopedTimer(const scopedTimer&) = delete;
    void operator=(const scopedTimer&) = delete;

    ~scopedTimer()
    {
        total_ += wallSeconds(started_);
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //
