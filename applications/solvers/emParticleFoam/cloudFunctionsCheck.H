/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    OpenFOAM's function objects that look a cloud up as a kinematicCloud
    (the clouds of liblagrangianIntermediate) cannot run on the cloud of
    emParticleFoam, which is a Cloud<emParticle>: 'cloudInfo'
    (liblagrangianFunctionObjects) would stop the run at its first step
    with a stack trace. They are refused before the run starts, with a
    message naming the function object, its file and what to use instead:
    the solver's time series (postProcessing/emParticleFoam/<t>/
    timeSeries.dat: particle count, mean, min and max velocity, momentum,
    every step), the cloud's trajectories function object
    (trajectoriesFunctionObject.H), or the field function objects
    ('probes', 'fieldMinMax', which work).

SourceFiles
    cloudFunctionsCheck.C

\*---------------------------------------------------------------------------*/

#ifndef cloudFunctionsCheck_H
#define cloudFunctionsCheck_H

#include "Time.H"

namespace Foam
{

//- Stop naming the function object if controlDict's functions hold one
//  that needs a kinematicCloud
void checkCloudFunctions(const Time& runTime);

} // End namespace Foam

#endif

// ************************************************************************* //
