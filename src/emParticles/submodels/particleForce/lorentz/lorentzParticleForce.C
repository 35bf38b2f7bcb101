/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "lorentzParticleForce.H"
#include "eigenVector.H"
#include "lorentzForce.H"
#include "checkedRead.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(lorentzParticleForce, 0);
    addToRunTimeSelectionTable(particleForce, lorentzParticleForce, dictionary);
}


Foam::lorentzParticleForce::lorentzParticleForce
(
    externalFieldTable& fields,
    const incompressibleFluid&,
    const dictionary& dict
)
:
    E_(fields.get("electricField")),
    B_(fields.get("magneticField"))
{
    checkKeys(dict, {});
    if (!E_ && !B_)
    {
        FatalIOErrorInFunction(fields.properties())
            << "The lorentz force in " << fields.properties().name()
            << " needs an electricField or a magneticField dictionary"
            << exit(FatalIOError);
    }
}


void Foam::lorentzParticleForce::add
(
    const particleForceInput& in,
    emp::LinearizedForce& F
) const
{
    const scalar Q = in.p.Q();
    if (E_)
    {
        emp::addElectric(F, Q, toEigen(E_->valueAt(in.x, in.celli, in.at)));
    }
    if (B_)
    {
        emp::addMagnetic
        (
            F, Q, toEigen(B_->valueAt(in.x, in.celli, in.at))
        );
    }
}


void Foam::lorentzParticleForce::describe(Ostream& os) const
{
    os  << "lorentz Q (E + v x B), Eq. (2.1), with "
        << (E_ ? "E" : "") << (E_ && B_ ? " and " : "") << (B_ ? "B" : "");
}


// ************************************************************************* //
