/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Whether a time folder holds a complete cloud, for restarts. With every
    write time the cloud writes, after its per-particle fields, the marker
    <time>/uniform/lagrangian/<cloudName>/cloudState (its particle count on
    this processor). At the start of a run:
      - a time a run wrote the cloud to (OpenFOAM's cloudProperties in the
        same folder, written before the fields) must hold the marker and as
        many particles as it states, else the run stops naming the time:
        the run that wrote it was interrupted. A cloud of zero particles
        (all left) is read as such, never re-injected;
      - a time no run wrote (the initial time) is read from its lagrangian
        folder when that holds positions (emPlaceParticles), else the
        particles are injected (particleInjection.H).

SourceFiles
    cloudTimeState.C

\*---------------------------------------------------------------------------*/

#ifndef cloudTimeState_H
#define cloudTimeState_H

#include "emParticle.H"
#include "Cloud.H"

namespace Foam
{

//- Is the cloud to be read from the current time (true) or injected?
//  Stops with an error when the time holds an incomplete cloud
bool cloudInCurrentTime(const Cloud<emParticle>& cloud);

//- After reading: stop unless the count matches the marker's
void checkCloudCount(const Cloud<emParticle>& cloud);

//- Write the marker of a complete cloud at the current time
void writeCloudState(const Cloud<emParticle>& cloud);

} // End namespace Foam

#endif

// ************************************************************************* //
