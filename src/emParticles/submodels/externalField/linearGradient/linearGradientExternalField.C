/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "linearGradientExternalField.H"
#include "checkedRead.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(linearGradientExternalField, 0);
    addToRunTimeSelectionTable
    (
        externalField,
        linearGradientExternalField,
        dictionary
    );
}


Foam::linearGradientExternalField::linearGradientExternalField
(
    const word& name,
    const fvMesh& mesh,
    const dictionary& dict
)
:
    externalField(name, dict),
    field_
    (
        toEigen(dict.get<vector>("value")),
        toEigen(dict.get<vector>("origin")),
        toEigen(dict.get<tensor>("gradient"))
    )
{
    checkKeys(dict, {"type", "value", "origin", "gradient"});
}


// ************************************************************************* //
