/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "overlapPairLaw.H"
#include "checkedRead.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(overlapPairLaw, 0);
    addToRunTimeSelectionTable(contactLaw, overlapPairLaw, dictionary);
}


Foam::overlapPairLaw::overlapPairLaw(const dictionary& dict)
:
    coeffs_{readPositive(dict, "Kp"), readPositive(dict, "pp")}
{
    checkKeys(dict, {"model", "Kp", "pp"});
}


void Foam::overlapPairLaw::describe(Ostream& os) const
{
    os  << "contact overlap, Eqs. (5.2)-(5.4), Kp " << coeffs_.Kp
        << " pp " << coeffs_.pp;
}


// ************************************************************************* //
