/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Where a cloud's particles come from at the start of a run: the current
    time's lagrangian/<cloudName>/ folder when it holds the cloud (a
    restart, or the initial cloud emPlaceParticles writes with 'output
    cloud': cloudTimeState.H, initialCloud.H), else the 'initialParticles'
    list of the cloud properties, checked for particles outside the mesh
    and for overlaps (initialOverlaps.H) before anything is written.
    Reading the list takes time linear in its length: each particle's
    entries are merged into a copy of the defaults, never of the whole
    dictionary, and the processor that adds each particle is decided in
    one reduction for all of them.

Usage
    In constant/<cloud>Properties:
    \verbatim
    initialParticles
    {
        // defaults for every particle; each entry may override any of them
        // (keys: emParticle/particleProperties.H, position, U); any other
        // key is an error. radius: at most half the smallest side of the
        // mesh's bounding box
        radius          1e-3;
        density         5000;
        chargeDensity   1;
        gamma           0;
        species         1;
        beta            0.5;    // optional: default the dipole law's

        particles
        (
            { position (0.5 0.5 0.5); U (0.1 0 0); }
            { position (1.5 0.5 0.5); U (0 0 0); radius 2e-3; }
        );
    }
    \endverbatim

SourceFiles
    particleInjection.C

\*---------------------------------------------------------------------------*/

#ifndef particleInjection_H
#define particleInjection_H

#include "emParticle.H"
#include "Cloud.H"
#include "fvMesh.H"

namespace Foam
{

//- Add the particles listed in the initialParticles dictionary; stops with
//  an error naming the particle when one lies outside the mesh. A
//  particle's contrast beta when neither it nor the defaults give one:
//  betaDefault (particleProperties::cloudContrast)
void injectInitialParticles
(
    Cloud<emParticle>& cloud,
    const fvMesh& mesh,
    const dictionary& dict,
    const scalar betaDefault
);

} // End namespace Foam

#endif

// ************************************************************************* //
