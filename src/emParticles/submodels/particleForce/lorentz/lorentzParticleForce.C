/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "lorentzParticleForce.H"
#include "emParticleCloud.H"
#include "eigenVector.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(lorentzParticleForce, 0);
    addToRunTimeSelectionTable(particleForce, lorentzParticleForce, dictionary);
}


Foam::lorentzParticleForce::lorentzParticleForce
(
    emParticleCloud& cloud,
    const dictionary& dict
)
:
    E_(cloud.externalFieldPtr("electricField")),
    B_(cloud.externalFieldPtr("magneticField"))
{
    if (!E_ && !B_)
    {
        FatalIOErrorInFunction(cloud.properties())
            << "The lorentz force in " << cloud.properties().name()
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
    F.Q = Q;
    if (E_)
    {
        F.Fexplicit += Q*toEigen(E_->value(in.x, in.celli));
    }
    if (B_)
    {
        F.B = toEigen(B_->value(in.x, in.celli));
    }
}


void Foam::lorentzParticleForce::describe(Ostream& os) const
{
    os  << "lorentz Q (E + v x B), Eq. (2.1), with "
        << (E_ ? "E" : "") << (E_ && B_ ? " and " : "") << (B_ ? "B" : "");
}


// ************************************************************************* //
