/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    The checks of an initial cloud read from the start time (written by
    emPlaceParticles, or by another tool: cloudTimeState.H), which are the
    checks the injected particles of initialParticles get: each particle's
    radius in (0, Rmax] (Rmax: half the smallest side of the mesh's bounding
    box), density > 0, charge and magnetization constant finite, species
    1 or -1, ids unique; then no two particles overlapping
    (initialOverlaps.H). An error names the field file, the particle (its
    index in the file and its id) and the valid range. A 'particles' list
    in initialParticles beside an initial cloud is an error too: which of
    the two is meant cannot be known.

    Positions: OpenFOAM's barycentric 'coordinates', or the older
    'positions' format other tools and older OpenFOAM versions write, one
    '(x y z) celli' per particle (read by readPositionsFormat: Cloud reads
    it only where the time's uniform cloudProperties says so, which such a
    tool does not write). A position outside the mesh is refused naming
    the file and the particle; a field file of another length than the
    positions is refused (emParticle::readFields). Without OpenFOAM's
    origProcId and origId the particles keep the ones they are read with.

SourceFiles
    initialCloud.C

\*---------------------------------------------------------------------------*/

#ifndef initialCloud_H
#define initialCloud_H

#include "emParticle.H"
#include "Cloud.H"
#include "fvMesh.H"
#include "IOdictionary.H"

namespace Foam
{

//- Stop with an error naming the field file and the particle on the first
//  property out of range, or the overlapping pairs; properties: the cloud
//  properties (their initialParticles must not list particles)
void checkInitialCloud
(
    const Cloud<emParticle>& cloud,
    const fvMesh& mesh,
    const Vector<bool>& periodic,
    const IOdictionary& properties
);

//- Read the cloud of the current time from OpenFOAM's 'positions' format
//  where this processor's folder holds 'positions' and no 'coordinates'
//  (a cloud written by another tool); stop naming the file and the
//  particle if a position lies outside the mesh
void readPositionsFormat(Cloud<emParticle>& cloud);

} // End namespace Foam

#endif

// ************************************************************************* //
