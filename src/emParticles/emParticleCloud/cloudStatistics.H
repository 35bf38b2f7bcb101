/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Particle statistics of a cloud's current state over all processors:
    count, mean, least and largest velocity (by component), momentum, and
    the mean over the particles of their mean velocity over the last step
    (displacement/dt: free of the aliasing of fast gyration sampled once per
    step). The solver's time series writes them every step.

SourceFiles
    cloudStatistics.C

\*---------------------------------------------------------------------------*/

#ifndef cloudStatistics_H
#define cloudStatistics_H

#include "emParticle.H"
#include "Cloud.H"

namespace Foam
{

struct cloudStatistics
{
    label n;
    vector meanU;
    //- Mean over the particles of their mean velocity over the step
    vector meanUstep;
    vector minU;
    vector maxU;
    vector momentum;
};


//- The statistics of the particles of all processors
cloudStatistics particleStatistics(const Cloud<emParticle>& cloud);

} // End namespace Foam

#endif

// ************************************************************************* //
