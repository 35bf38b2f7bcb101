/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Re-insertion across processors (the 'reinsert' patch type in a parallel
    run, particlePatchInteraction.H). A particle that leaves through a
    reinsert patch may re-enter on another processor: the patch interaction
    records it as pending and removes it. After the cloud's move every
    processor sees every pending particle; the lowest processor holding its
    new position adds it and tracks it for the rest of its step, while the
    particles already moved wait outside the cloud. Repeated until none is
    pending (a particle may leave again through a reinsert patch).

SourceFiles
    parallelReinsertion.C

\*---------------------------------------------------------------------------*/

#ifndef parallelReinsertion_H
#define parallelReinsertion_H

#include "emParticle.H"
#include "Cloud.H"
#include "particlePatchInteraction.H"
#include "cellOrder.H"

namespace Foam
{

//- Hand the pending re-insertions of the last move to the processors that
//  hold their new positions and track them for the rest of the step dt;
//  the cells of those kept are added to order (they join the list's end)
void reinsertPending
(
    Cloud<emParticle>& cloud,
    particlePatchInteraction& patches,
    const scalar dt,
    cellOrderCount& order
);

} // End namespace Foam

#endif

// ************************************************************************* //
