/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "ballisticMotion.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(ballisticMotion, 0);
    addToRunTimeSelectionTable(particleMotion, ballisticMotion, dictionary);
}


Foam::ballisticMotion::ballisticMotion
(
    const dictionary&,
    const context& cloud
)
:
    particleMotion(cloud)
{}


void Foam::ballisticMotion::setTrackingVelocity(const label, emParticle& p)
const
{
    p.Ustep() = p.U();
}


void Foam::ballisticMotion::describe(Ostream& os) const
{
    os  << "motion ballistic (constant velocity)";
}


// ************************************************************************* //
