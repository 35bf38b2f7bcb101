/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "tracerMotion.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(tracerMotion, 0);
    addToRunTimeSelectionTable(particleMotion, tracerMotion, dictionary);
}


Foam::tracerMotion::tracerMotion
(
    const dictionary&,
    const context& cloud
)
:
    particleMotion(cloud)
{}


void Foam::tracerMotion::setTrackingVelocity(const label, emParticle& p)
const
{
    p.U() = cloud_.fluid.U()[p.cell()];
    p.Ustep() = p.U();
}


void Foam::tracerMotion::describe(Ostream& os) const
{
    os  << "motion tracer (the fluid velocity of the particle's cell)";
}


// ************************************************************************* //
