/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "nearFieldPairLaw.H"
#include "checkedRead.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(nearFieldPairLaw, 0);
    addToRunTimeSelectionTable(pairLaw, nearFieldPairLaw, dictionary);
}


emp::NearFieldBasis Foam::nearFieldPairLaw::readBasis(const dictionary& dict)
{
    try
    {
        return emp::nearFieldBasis(dict.get<word>("basis"));
    }
    catch (const std::invalid_argument& err)
    {
        FatalIOErrorInFunction(dict)
            << err.what() << " (" << dict.name() << ")"
            << exit(FatalIOError);
    }
    return emp::NearFieldBasis::mass;
}


Foam::nearFieldPairLaw::nearFieldPairLaw(const dictionary& dict)
:
    basis_(readBasis(dict)),
    coeffs_
    {
        readInRange(dict, "a1", 0, GREAT),
        readInRange(dict, "beta1", 0, 100),
        readInRange(dict, "a2", 0, GREAT),
        readInRange(dict, "beta2", 0, 100),
        readPositive(dict, "cutoff")
    }
{
    checkKeys(dict, {"basis", "a1", "beta1", "a2", "beta2", "cutoff"});
}


void Foam::nearFieldPairLaw::describe(Ostream& os) const
{
    os  << "near field, Eq. (11.1), a1 " << coeffs_.a1 << " beta1 "
        << coeffs_.beta1 << " a2 " << coeffs_.a2 << " beta2 "
        << coeffs_.beta2 << " cutoff " << coeffs_.cutoff;
}


// ************************************************************************* //
