/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "dipolePairLaw.H"
#include "checkedRead.H"
#include "particleProperties.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(dipolePairLaw, 0);
    addToRunTimeSelectionTable(pairLaw, dipolePairLaw, dictionary);
}


Foam::word Foam::dipolePairLaw::readField(const dictionary& dict)
{
    const word kind(dict.get<word>("field"));
    if (kind != "magnetic" && kind != "electric")
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'field' in " << dict.name() << " is '" << kind
            << "', valid names are (magnetic electric)"
            << exit(FatalIOError);
    }
    return kind + "Field";
}


Foam::scalar Foam::dipolePairLaw::readCoupling
(
    const dictionary& dict,
    const word& field
)
{
    if (field == "magneticField")
    {
        checkKeys
        (
            dict, {"field", "fluidRelativePermeability", "beta", "cutoff"}
        );
        return emp::magneticCoupling
        (
            readPositive(dict, "fluidRelativePermeability")
        );
    }
    checkKeys
    (
        dict, {"field", "fluidRelativePermittivity", "beta", "cutoff"}
    );
    return emp::electricCoupling
    (
        readPositive(dict, "fluidRelativePermittivity")
    );
}


Foam::dipolePairLaw::dipolePairLaw(const dictionary& dict)
:
    field_(readField(dict)),
    k_(readCoupling(dict, field_)),
    beta_(particleProperties::readContrast(dict, "beta")),
    // Below 1 the cut-off would be inside the contact distance
    cutoff_(readInRange(dict, "cutoff", 1, 20))
{}


void Foam::dipolePairLaw::describe(Ostream& os) const
{
    os  << "induced dipoles (" << field_ << "), default beta " << beta_
        << " coupling " << k_ << ", shifted-force cut-off " << cutoff_
        << " x (R_i + R_j)";
}


// ************************************************************************* //
