/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "dipolePairLaw.H"
#include "checkedRead.H"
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


Foam::scalar Foam::dipolePairLaw::readBeta(const dictionary& dict)
{
    // The open interval of the Clausius-Mossotti factor of positive
    // material constants: -1/2 (particle 0) < beta < 1 (particle infinite)
    const scalar beta = dict.get<scalar>("beta");
    if (!(beta > -0.5 && beta < 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'beta' in " << dict.name() << " is " << beta
            << ", valid range is (-0.5, 1): the contrast (p - f)/(p + 2 f)"
            << " of positive material constants" << exit(FatalIOError);
    }
    return beta;
}


Foam::dipolePairLaw::dipolePairLaw(const dictionary& dict)
:
    field_(readField(dict)),
    k_(readCoupling(dict, field_)),
    beta_(readBeta(dict)),
    // Below 1 the cut-off would be inside the contact distance
    cutoff_(readInRange(dict, "cutoff", 1, 20))
{}


void Foam::dipolePairLaw::describe(Ostream& os) const
{
    os  << "induced dipoles (" << field_ << "), beta " << beta_
        << " coupling " << k_ << ", shifted-force cut-off " << cutoff_
        << " x (R_i + R_j)";
}


// ************************************************************************* //
