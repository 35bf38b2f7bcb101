/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "dragParticleForce.H"
#include "eigenVector.H"
#include "checkedRead.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(dragParticleForce, 0);
    addToRunTimeSelectionTable(particleForce, dragParticleForce, dictionary);
}


emp::DragLaw Foam::dragParticleForce::readLaw(const dictionary& dict)
{
    const word name(dict.get<word>("law"));
    try
    {
        const emp::DragLawType type = emp::dragLawType(name);
        if (type == emp::DragLawType::constant)
        {
            checkKeys(dict, {"law", "Cd"});
            return emp::DragLaw(readInRange(dict, "Cd", 0, GREAT));
        }
        checkKeys(dict, {"law"});
        return emp::DragLaw(type);
    }
    catch (const std::invalid_argument& err)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'law' in " << dict.name() << ": " << err.what()
            << exit(FatalIOError);
    }
    return emp::DragLaw(emp::DragLawType::Stokes);
}


Foam::dragParticleForce::dragParticleForce
(
    externalFieldTable&,
    const incompressibleFluid& fluid,
    const dictionary& dict
)
:
    law_(readLaw(dict)),
    rhoF_(fluid.rho()),
    mu_(fluid.rho()*fluid.nu())
{}


void Foam::dragParticleForce::add
(
    const particleForceInput& in,
    emp::LinearizedForce& F
) const
{
    // Stokes' beta does not depend on the slip (C_D Re = 24)
    const scalar slip =
        law_.type() == emp::DragLawType::Stokes ? 0 : mag(in.Uf - in.v);
    emp::addDrag
    (
        F,
        emp::dragCoefficientBeta(law_, in.p.R(), rhoF_, mu_, slip),
        toEigen(in.Uf)
    );
}


void Foam::dragParticleForce::describe(Ostream& os) const
{
    os  << "drag 1/2 rho C_D |u - v| (u - v) A, Eq. (6.5), C_D law ";
    switch (law_.type())
    {
        case emp::DragLawType::constant: os << "constant " << law_.Cd(1); break;
        case emp::DragLawType::Chow: os << "Chow"; break;
        case emp::DragLawType::Stokes: os << "Stokes"; break;
    }
}


// ************************************************************************* //
