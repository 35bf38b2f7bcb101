/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    The check that no two initial particles overlap (|r_j - r_i| < R_i +
    R_j), by minimum image across the periodic (cyclic, reinsert)
    directions when the mesh fills its bounding box. Each processor
    checks the pairs of its own particles, against its own and against
    the others' within 2 Rmax of them (the halo of pairHalo.H, periodic
    images included): memory and work O(N/P + halo), no processor
    gathers the cloud. A pair across processors is counted on the
    processor of its particle with the smaller id. The bin-list search of
    kernels/neighbourSearch.H for more than 1000 particles (own and
    halo), else the direct sum.

    With 'initialOverlaps allow;' in the cloud properties (a packing
    generator's small overlaps) the overlapping pairs are reported as a
    warning (their count, the deepest relative overlap, up to ten pairs)
    and the run starts from them: the contact law pushes each pair apart,
    and the particles' iteration and the step control resolve the push
    (doc/numerics.md Sec. 17), so the kinetic energy the pairs gain is
    their overlaps' potential energy.

Usage
    \verbatim
    // constant/emCloudProperties
    initialOverlaps allow;      // error (default): overlaps stop the run
    \endverbatim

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

//- How overlapping initial particles are met
enum class initialOverlapsMode { error, allow };

//- The 'initialOverlaps' entry of the cloud properties: error (default)
//  or allow; any other name stops naming the file, the key and the names
initialOverlapsMode readInitialOverlapsMode(const dictionary& properties);

//- Stop with an error naming (up to ten of) the overlapping pairs, and the
//  file the particles came from (the cloud properties, or the folder of an
//  initial cloud); with mode allow, warn with the same list and go on
void checkInitialOverlaps
(
    const Cloud<emParticle>& cloud,
    const fvMesh& mesh,
    const Vector<bool>& periodic,
    const fileName& source,
    const initialOverlapsMode mode
);

} // End namespace Foam

#endif

// ************************************************************************* //
