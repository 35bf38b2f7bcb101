/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "fluidVelocityAtParticle.H"
#include "checkedRead.H"

namespace
{

Foam::meshFieldInterpolation::scheme readScheme(const Foam::dictionary& dict)
{
    using Foam::meshFieldInterpolation;
    if (!dict.found("fluidVelocity", Foam::keyType::LITERAL))
    {
        return meshFieldInterpolation::scheme::cellPoint;
    }
    const Foam::dictionary& sub = dict.subDict("fluidVelocity");
    Foam::checkKeys(sub, {"interpolation"});
    return meshFieldInterpolation::read
    (
        sub, meshFieldInterpolation::scheme::cellPoint
    );
}

} // End anonymous namespace


Foam::fluidVelocityAtParticle::fluidVelocityAtParticle
(
    const fvMesh& mesh,
    const dictionary& cloudProperties
)
:
    mesh_(mesh),
    old_(readScheme(cloudProperties), mesh),
    new_(old_.type(), mesh)
{}


void Foam::fluidVelocityAtParticle::setOld(const volVectorField& U0)
{
    // U at t is usually the last step's accepted iterate: its gradient or
    // point values are taken over rather than computed again
    old_.update(U0, new_);
}


void Foam::fluidVelocityAtParticle::setNew(const volVectorField& U)
{
    new_.update(U);
}


void Foam::fluidVelocityAtParticle::describe(Ostream& os) const
{
    os  << "fluid velocity at the particles: interpolation " << new_.name();
    if (interpolated())
    {
        os  << " at each iterate (the mean over the particle's cells for"
            << " a particle wider than its cell)";
    }
    else
    {
        os  << " (the cell each particle starts the step in, or the mean"
            << " over the cells inside it)";
    }
}


// ************************************************************************* //
