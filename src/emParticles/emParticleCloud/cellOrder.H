/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    The cloud's particles kept in cell order, in the list and in memory.

    Every per-particle loop of a step (the motion's iterates, the fluid
    exchange, the tracking) walks the cloud's list; the mesh data a
    particle needs (its cell's points, faces, fluid values) and the
    particle itself are then read from memory in the order of the list.
    In the order particles are placed or read (random in space) each is a
    cache miss: at 1e5 particles on the rve mesh the particle phase took
    1.5-1.9 times as long as with the same particles in cell order
    (README, Performance). Re-linking the list alone is not enough (the
    particles stay scattered in memory, the run was slower still): the
    particles are re-allocated in cell order.

    sortByCell() is a stable counting sort by cell index (O(N + nCells)):
    particles of one cell keep their order, so the order after a sort is a
    function of the order and the cells before it. keepInCellOrder() sorts
    when more than a quarter of the neighbouring particles of the list are
    out of cell order (each particle that moved to another cell makes at
    most two such descents), which is again a function of the list: a
    restarted run (whose list is read in the written order) sorts at the
    same steps as the continuous run, and gives the same results.

    A sort changes particle indices: whatever holds per-particle data by
    list index across steps must find it again (the pair interaction
    matches the particles to its slots by id, pairUniverse.H).
    The sort holds two copies of the particles for a moment (about 0.2 kB
    per particle).

SourceFiles
    cellOrder.C

\*---------------------------------------------------------------------------*/

#ifndef cellOrder_H
#define cellOrder_H

#include "emParticle.H"
#include "Cloud.H"

namespace Foam
{

//- Number of neighbours (i - 1, i) of the list whose cells descend
label cellOrderDescents(const Cloud<emParticle>& cloud);

//- Re-allocate the particles in the order of their cells (stable)
void sortByCell(Cloud<emParticle>& cloud);

//- The descents of the cells of a sequence of particles, counted as a
//  pass over the list meets them (the cloud's move counts the particles
//  it keeps: the list after the move, without a pass of its own)
class cellOrderCount
{
    label previous_ = -1;
    label descents_ = 0;

public:

    void add(const label celli)
    {
        descents_ += celli < previous_;
        previous_ = celli;
    }

    //- Add a part of the sequence counted elsewhere: its descents
    //  (including the one from the last cell added so far to its first)
    //  and its last cell
    void add(const label descents, const label last)
    {
        descents_ += descents;
        previous_ = last;
    }

    //- The last cell added (-1: none)
    label last() const
    {
        return previous_;
    }

    label descents() const
    {
        return descents_;
    }
};

//- Sort when more than a quarter of the list's neighbours descend; true
//  when it sorted
bool keepInCellOrder(Cloud<emParticle>& cloud);

//- The same for the list's descents already counted
bool keepInCellOrder(Cloud<emParticle>& cloud, const label descents);

} // End namespace Foam

#endif

// ************************************************************************* //
