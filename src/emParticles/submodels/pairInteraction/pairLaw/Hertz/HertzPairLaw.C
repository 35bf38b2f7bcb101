/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "HertzPairLaw.H"
#include "checkedRead.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(HertzPairLaw, 0);
    addToRunTimeSelectionTable(contactLaw, HertzPairLaw, dictionary);
}


Foam::HertzPairLaw::HertzPairLaw(const dictionary& dict)
:
    coeffs_{readPositive(dict, "Estar")}
{
    checkKeys(dict, {"model", "Estar"});
}


void Foam::HertzPairLaw::describe(Ostream& os) const
{
    os  << "contact Hertz, Eq. (10.7), E* " << coeffs_.Estar;
}


// ************************************************************************* //
