/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "frictionPairLaw.H"
#include "checkedRead.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(frictionPairLaw, 0);
    addToRunTimeSelectionTable(pairLaw, frictionPairLaw, dictionary);
}


Foam::frictionPairLaw::frictionPairLaw(const dictionary& dict)
:
    coeffs_{readPositive(dict, "Kf"), readInRange(dict, "muS", 0, 10), 0, 0}
{
    checkKeys(dict, {"model", "Kf", "muS", "muD"});
    coeffs_.muD = readInRange(dict, "muD", 0, coeffs_.muS);
}


void Foam::frictionPairLaw::describe(Ostream& os) const
{
    os  << "friction stick/slip, Eqs. (5.5)-(5.8), Kf " << coeffs_.Kf
        << " muS " << coeffs_.muS << " muD " << coeffs_.muD;
}


// ************************************************************************* //
