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

} // End namespace Foam

#endif

// ************************************************************************* //
