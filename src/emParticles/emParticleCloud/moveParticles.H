/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    The cloud's move over a step, serial and parallel, in one pass over the
    list (doc/numerics.md Sec. 11).

    The protocol is OpenFOAM's Cloud::move: each particle is tracked until
    its step fraction reaches 1, it leaves the domain, or it reaches a
    processor boundary; those at a processor boundary are streamed to the
    neighbour, which tracks them on, in rounds until no processor sends.
    Cloud::move spends two or more passes over the whole list per step on
    top of the move (the step fractions zeroed first; after each exchange
    every particle again, the moved ones to return at once), and the
    caller a third to set the tracking velocities. At 1e5 particles a pass
    that reads one word per particle costs 50-75 ns per particle (the
    list's links are followed from particle to particle), so here:
      - one pass sets each particle's tracking velocities (the motion's,
        by its list index at the step's start), zeroes its step fraction
        and moves it if its move stays inside its cell (lazy tracking,
        emParticle::moveInCell), the test's cell data asked for ahead
        (convexCells::prefetchTest: a box cell's planes eight particles
        ahead; another planar convex cell's faces in three stages where
        a test is likely);
      - a second pass tracks the others (about 2 % of a drag step's), in
        the list's order. Each track is a chain of dependent reads of the
        mesh: the cell's planes, faces and centre, the face's point list,
        its labels, its points and the cell behind it. Here the
        particles a few ahead have them asked for in stages
        (convexCells::prefetchTet), two particles per stage: at 1e5
        particles the drag scene's particle phase took 0.86 of the time
        of one pass without stages (doc/numerics.md Sec. 11);
      - after an exchange only the newcomers are tracked, then the next
        round's;
      - the cell order of the particles kept is counted (cellOrder.H) in
        the list's order: where two particles moved inside their cells
        meet in the first pass, then over each run of tracked particles
        between the cells on either side of it; newcomers join the list's
        end in the order they are counted, so the count is the list's.
    A particle's move does not depend on another's, and the tracked ones
    meet the patches and processor boundaries in the list's order, as
    Cloud::move's single pass: the results are the same bit for bit.

SourceFiles
    moveParticles.C

\*---------------------------------------------------------------------------*/

#ifndef moveParticles_H
#define moveParticles_H

#include "emParticle.H"
#include "Cloud.H"
#include "cellOrder.H"

namespace Foam
{

class particleMotion;

//- The lists a move fills, kept from step to step (O(the particles
//  tracked), not of the cloud)
struct moveWorkspace
{
    //- The particles whose move leaves their cell, in the list's order,
    //  and their cells after the move (-1: deleted or sent away)
    DynamicList<emParticle*> tracked;
    DynamicList<label> cells;

    //- Runs of consecutive such particles in the list: where each starts
    //  in 'tracked', and the cells of the kept particles before and after
    //  it (-1: none, the list's start or end)
    DynamicList<label> runStart;
    DynamicList<label> runEnds;
};

//- Move every particle of the cloud over trackTime and transfer across
//  processors as Cloud::move does. With a motion, each particle's tracking
//  velocities are its (particleMotion::setTrackingVelocity, by list index)
//  as the pass reaches it; without, they are the particles' own. The kept
//  particles' cells are added to order in the order of the list after the
//  move
void moveParticles
(
    Cloud<emParticle>& cloud,
    emParticle::trackingData& td,
    const scalar trackTime,
    const particleMotion* motion,
    cellOrderCount& order,
    moveWorkspace& space
);

} // End namespace Foam

#endif

// ************************************************************************* //
