/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "springDashpotPairLaw.H"
#include "checkedRead.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(springDashpotPairLaw, 0);
    addToRunTimeSelectionTable(contactLaw, springDashpotPairLaw, dictionary);
}


Foam::springDashpotPairLaw::springDashpotPairLaw(const dictionary& dict)
:
    coeffs_{readPositive(dict, "kn"), readInRange(dict, "e", SMALL, 1)}
{
    checkKeys(dict, {"model", "kn", "e"});
}


void Foam::springDashpotPairLaw::describe(Ostream& os) const
{
    os  << "contact springDashpot (Cundall-Strack), kn " << coeffs_.kn
        << " e " << coeffs_.e << " (damping ratio "
        << emp::springDashpotDampingRatio(coeffs_.e) << ")";
}


// ************************************************************************* //
