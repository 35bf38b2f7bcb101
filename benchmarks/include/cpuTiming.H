/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Processor-time measurement of the single-thread benchmarks
    (neighbourSearch, dipole): std::clock, the time this one thread ran,
    and the least of 5 means over batches of calls of at least 0.1 s.

\*---------------------------------------------------------------------------*/

#ifndef benchmarks_cpuTiming_H
#define benchmarks_cpuTiming_H

#include <algorithm>
#include <cmath>
#include <ctime>

namespace
{

//- Processor time [s] of the program so far
inline double cpuSeconds()
{
    return double(std::clock())/CLOCKS_PER_SEC;
}


//- Seconds per call of f: the least of 5 means over batches of calls of
//  at least 0.1 s each (after shorter batches that size the batch)
template<class Function>
double secondsPerCall(const Function& f)
{
    f();
    long batch = 1;
    double least = HUGE_VAL;
    for (int sample = 0; sample < 5;)
    {
        const double start = cpuSeconds();
        for (long k = 0; k < batch; ++k)
        {
            f();
        }
        const double elapsed = cpuSeconds() - start;
        if (elapsed < 0.1)
        {
            batch *= 2;
            continue;
        }
        least = std::min(least, elapsed/batch);
        ++sample;
    }
    return least;
}

} // End anonymous namespace

#endif

// ************************************************************************* //
