/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "magnetizationParticleForce.H"
#include "eigenVector.H"
#include "magnetizationForce.H"
#include "checkedRead.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(magnetizationParticleForce, 0);
    addToRunTimeSelectionTable
    (
        particleForce,
        magnetizationParticleForce,
        dictionary
    );
}


Foam::magnetizationParticleForce::magnetizationParticleForce
(
    externalFieldTable& fields,
    const incompressibleFluid&,
    const dictionary& dict
)
:
    B_(fields.require("magneticField", "magnetization"))
{
    checkKeys(dict, {});
}


void Foam::magnetizationParticleForce::add
(
    const particleForceInput& in,
    emp::LinearizedForce& F
) const
{
    F.Fexplicit += emp::magnetizationForce
    (
        in.p.gamma(),
        toEigen(B_.gradMagSqrAt(in.x, in.celli, in.at))
    );
}


// ************************************************************************* //
