/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "emParticle.H"
#include "particlePatchInteraction.H"
#include "Cloud.H"
#include "transform.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTemplateTypeNameAndDebug(Cloud<emParticle>, 0);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::emParticle::move
(
    Cloud<emParticle>& cloud,
    trackingData& td,
    const scalar trackTime
)
{
    td.switchProcessor = false;
    td.keepParticle = true;

    while (td.keepParticle && !td.switchProcessor && stepFraction() < 1)
    {
        // Recomputed after a patch interaction changed Ustep
        const vector dr = trackTime*Ustep_;

        const scalar f = 1 - stepFraction();
        trackToAndHitFace(f*dr, f, cloud, td);
    }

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
