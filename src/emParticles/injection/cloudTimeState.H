/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Whether a time folder holds a complete cloud, and who wrote it. With
    every write time the cloud writes, after its per-particle fields, the
    marker <time>/uniform/lagrangian/<cloudName>/cloudState (its particle
    count on this processor, nParticles, and over all processors,
    nParticlesTotal; the processor and the number of processors that wrote
    it; and 'writtenBy emParticleFoam;', or 'writtenBy emPlaceParticles;'
    for the initial cloud that utility places). decomposePar copies the
    uniform folder to every processor and reconstructPar copies processor
    0's: a marker that this processor of this decomposition did not write
    checks the whole cloud's count, so that serial and parallel runs mix
    across restarts (serial, decomposePar -latestTime, parallel;
    parallel, reconstructPar, serial; or decomposed again on another
    number of processors). At the start of a run the cloud comes from one
    of:
      - restart: a time a run wrote the cloud to (OpenFOAM's cloudProperties
        in the same folder, written before the fields) must hold the marker
        and as many particles as it states, else the run stops naming the
        time: the run that wrote it was interrupted. A cloud of zero
        particles (all left) is read as such, never re-injected;
      - initial: the same files written by emPlaceParticles (the marker says
        so), or a lagrangian folder with positions and no cloudProperties
        (written by another tool): read as a restart is, then checked as
        injected particles are (initialCloud.H);
      - inject: no cloud in the time; the particles of initialParticles are
        injected (particleInjection.H).

    The marker also records the mesh the cloud was written on (its cell
    count, bounding box, and the mean and spread of the cell centres, all
    over every processor, so a decomposition or reconstruction keeps
    them). A particle's position is stored as barycentric coordinates in a
    tet of that mesh: read on another mesh it would silently sit somewhere
    else, or stop the run inside OpenFOAM's tracking. checkCloudMesh()
    compares them with the case's mesh before the cloud is read, and stops
    naming the marker, the entry that differs and both values.

SourceFiles
    cloudTimeState.C

\*---------------------------------------------------------------------------*/

#ifndef cloudTimeState_H
#define cloudTimeState_H

#include "emParticle.H"
#include "Cloud.H"

namespace Foam
{

//- Where the particles of a run's start come from
enum class cloudSource
{
    inject,     //!< no cloud in the time: initialParticles
    initial,    //!< an initial cloud in the time (emPlaceParticles)
    restart     //!< the cloud a run wrote
};

//- Where the cloud of the current time comes from. Stops with an error
//  when the time holds an incomplete cloud
cloudSource currentCloudSource(const Cloud<emParticle>& cloud);

//- How the cloud of the current time was written, for the log: e.g.
//  "binary, written by emPlaceParticles" (the format of its positions)
std::string describeCloudFiles(const Cloud<emParticle>& cloud);

//- Before reading: stop unless the cloud of the current time (if any, and
//  if its marker records its mesh) was written on this mesh. Returns the
//  mesh, so that it can check in a constructor's initializer list
const polyMesh& checkCloudMesh(const polyMesh& mesh, const word& cloudName);

//- After reading: stop unless the count matches the marker's
void checkCloudCount(const Cloud<emParticle>& cloud);

//- The application written as writtenBy in the marker
extern const word cloudWriterSolver;
extern const word cloudWriterPlacement;

//- Write the marker of a complete cloud at the current time, naming the
//  application that wrote it
void writeCloudState
(
    const Cloud<emParticle>& cloud,
    const word& writtenBy = cloudWriterSolver
);

} // End namespace Foam

#endif

// ************************************************************************* //
