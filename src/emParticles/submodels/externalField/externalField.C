/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "externalField.H"
#include "selectModel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(externalField, 0);
    defineRunTimeSelectionTable(externalField, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::externalField::externalField(const word& name, const dictionary& dict)
:
    name_(name),
    dict_(dict)
{}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::externalField> Foam::externalField::New
(
    const word& name,
    const fvMesh& mesh,
    const dictionary& dict
)
{
    const word fieldType(dict.get<word>("type"));

    return selectModel
    (
        dictionaryConstructorTablePtr_, fieldType, dict, "external field"
    )(name, mesh, dict);
}


// ************************************************************************* //
