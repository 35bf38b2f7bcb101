/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "emParticle.H"
#include "particlePatchInteraction.H"
#include "convexCells.H"
#include "Cloud.H"
#include "transform.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTemplateTypeNameAndDebug(Cloud<emParticle>, 0);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::emParticle::catchUp(const convexCells* cells)
{
    if (state_ != trackState::lagging)
    {
        return;
    }
    // In a planar convex cell (the only ones a particle lags in) the tet
    // that holds r_ is found without tracking: the lagging barycentric
    // coordinates, a point of any tet, are read in that tet and tracked
    // to r_ inside it. Else the track would run from the lagging point
    // across the tets between, each change of tet a walk over the cell's
    // faces (the move from where the particle entered the cell to where
    // it leaves it: a third of the drag step's tracking)
    label facei = -1;
    label tetPti = -1;
    if (cells && cells->tetHolding(cell(), r_, facei, tetPti))
    {
        tetFace() = facei;
        tetPt() = tetPti;
        face() = -1;
    }
    // r_ is at least the margin behind every face of the cell: the track
    // meets none (an internal face crossed by round-off would be crossed
    // correctly, a boundary face is a logic error)
    const scalar left = track(r_ - position(), 0);
    if (left > 0)
    {
        FatalErrorInFunction
            << "Particle " << id_ << " met boundary face " << face()
            << " while tracked to " << r_ << " inside cell " << cell()
            << " (lazy tracking)" << exit(FatalError);
    }
    state_ = trackState::inSync;
}


void Foam::emParticle::settle(const convexCells* cells)
{
    catchUp(cells);
    r_ = position();
    state_ = trackState::inSync;
    forgetClearance();
}


bool Foam::emParticle::move
(
    Cloud<emParticle>& cloud,
    trackingData& td,
    const scalar trackTime
)
{
    td.switchProcessor = false;
    td.keepParticle = true;
    if (stepFraction() >= 1)
    {
        // Moved already (OpenFOAM's Cloud::move passes every particle
        // again after a parallel transfer; moveParticles does not)
        return true;
    }
    return moveInCell(td, trackTime) || trackMove(cloud, td, trackTime);
}


bool Foam::emParticle::moveInCell(trackingData& td, const scalar trackTime)
{
    // Lazy tracking: an end inside a planar convex cell only moves r_.
    // The distance from a face plane changes by at most the move's
    // length (in a box cell: from the planes normal to an axis, by at
    // most the move's component along it), so a move within the
    // clearance needs no test; else the test gives the clearance of the
    // end point. Either decides as the test alone would: the bounds only
    // save the test where they suffice
    if (td.fastCells && state_ != trackState::stale)
    {
        const vector dr = (1 - stepFraction())*(trackTime*Ustep_);
        if (lazyMove(dr, *td.fastCells, td.cellTests))
        {
            r_ += dr;
            stepFraction() = 1;
            state_ = trackState::lagging;
            ++td.lazyMoves;
            return true;
        }
    }
    return false;
}


bool Foam::emParticle::trackMove
(
    Cloud<emParticle>& cloud,
    trackingData& td,
    const scalar trackTime
)
{
    td.switchProcessor = false;
    td.keepParticle = true;
    forgetClearance();
    catchUp(td.fastCells);

    while (td.keepParticle && !td.switchProcessor && stepFraction() < 1)
    {
        // Recomputed after a patch interaction changed Ustep
        const vector dr = trackTime*Ustep_;

        const scalar f = 1 - stepFraction();
        trackToAndHitFace(f*dr, f, cloud, td);
    }

    r_ = position();
    state_ = trackState::inSync;
    return td.keepParticle;
}


bool Foam::emParticle::lazyMove
(
    const vector& dr,
    const convexCells& cells,
    label& nTests
)
{
    // Bounds rounded down: still lower bounds in single precision
    const scalar down = 1 - 1e-6;
    float* c = clearance_;
    if (c[1] >= 0)
    {
        // Per axis (a box cell), or not known (all 0: no move fits)
        const scalar ax = mag(dr.x()), ay = mag(dr.y()), az = mag(dr.z());
        if (ax < c[0] && ay < c[1] && az < c[2])
        {
            c[0] = float((c[0] - ax)*down);
            c[1] = float((c[1] - ay)*down);
            c[2] = float((c[2] - az)*down);
            return true;
        }
    }
    else
    {
        const scalar left = c[0] - mag(dr);
        if (left > 0)
        {
            c[0] = float(left*down);
            return true;
        }
    }

    // The test at the end point
    ++nTests;
    const vector end(r_ + dr);
    scalar axes[3];
    if (cells.boxClearances(cell(), end, axes))
    {
        if (axes[0] > 0 && axes[1] > 0 && axes[2] > 0)
        {
            for (direction d = 0; d < 3; ++d)
            {
                c[d] = float(axes[d]*down);
            }
            return true;
        }
        return false;
    }
    const scalar left = cells.clearance(cell(), end);
    if (left > 0)
    {
        c[0] = float(left*down);
        c[1] = -1;
        c[2] = -1;
        return true;
    }
    return false;
}


bool Foam::emParticle::hitPatch(Cloud<emParticle>&, trackingData& td)
{
    ++td.patchHits;
    return
        td.probe
      ? td.patches.probe(*this, td.keepParticle)
      : td.patches.correct(*this, td.keepParticle);
}


void Foam::emParticle::hitProcessorPatch
(
    Cloud<emParticle>&,
    trackingData& td
)
{
    td.switchProcessor = true;
}


void Foam::emParticle::hitWallPatch(Cloud<emParticle>&, trackingData&)
{
    FatalErrorInFunction
        << "Particle " << id_ << " reached wall patch "
        << mesh().boundaryMesh()[patch()].name()
        << " without a patch interaction" << exit(FatalError);
}


void Foam::emParticle::transformProperties(const tensor& T)
{
    particle::transformProperties(T);
    U_ = transform(T, U_);
    Ustep_ = transform(T, Ustep_);
}


void Foam::emParticle::transformProperties(const vector& separation)
{
    particle::transformProperties(separation);
}


// ************************************************************************* //
