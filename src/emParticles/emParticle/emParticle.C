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

void Foam::emParticle::catchUp()
{
    if (state_ != trackState::lagging)
    {
        return;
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


void Foam::emParticle::settle()
{
    catchUp();
    r_ = position();
    state_ = trackState::inSync;
    clearance_ = 0;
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

    // Lazy tracking: an end inside a planar convex cell only moves r_.
    // The distance from a face plane changes by at most the move's
    // length, so a move shorter than the clearance needs no test; else
    // the test gives the clearance of the end point
    if (td.fastCells && state_ != trackState::stale)
    {
        const vector dr = (1 - stepFraction())*(trackTime*Ustep_);
        const scalar length = mag(dr);
        scalar left = clearance_ - length;
        if (!(left > 0))
        {
            left = td.fastCells->clearance(cell(), r_ + dr);
        }
        if (left > 0)
        {
            r_ += dr;
            // Rounded down: still a lower bound in single precision
            clearance_ = float(left*(1 - 1e-6));
            stepFraction() = 1;
            state_ = trackState::lagging;
            ++td.lazyMoves;
            return true;
        }
    }
    clearance_ = 0;
    catchUp();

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
