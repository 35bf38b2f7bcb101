/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    The check that no two initial particles overlap (|r_j - r_i| < R_i +
    R_j), by minimum image across the periodic (cyclic, reinsert)
    directions when the mesh fills its bounding box; over the particles
    gathered on the master, with the bin-list search of
    kernels/neighbourSearch.H for more than 1000 particles.

SourceFiles
    initialOverlaps.C

\*---------------------------------------------------------------------------*/

#ifndef initialOverlaps_H
#define initialOverlaps_H

#include "emParticle.H"
#include "Cloud.H"
#include "fvMesh.H"

namespace Foam
{

//- Stop with an error naming (up to ten of) the overlapping pairs, and the
//  file the particles came from (the cloud properties, or the folder of an
//  initial cloud)
void checkInitialOverlaps
(
    const Cloud<emParticle>& cloud,
    const fvMesh& mesh,
    const Vector<bool>& periodic,
    const fileName& source
);

} // End namespace Foam

#endif

// ************************************************************************* //
