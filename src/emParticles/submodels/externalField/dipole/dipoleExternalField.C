/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "dipoleExternalField.H"
#include "checkedRead.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(dipoleExternalField, 0);
    addToRunTimeSelectionTable
    (
        externalField,
        dipoleExternalField,
        dictionary
    );
}


Foam::dipoleExternalField::dipoleExternalField
(
    const word& name,
    const fvMesh& mesh,
    const dictionary& dict
)
:
    externalField(name, dict),
    field_
    (
        toEigen(dict.get<vector>("moment")),
        toEigen(dict.get<vector>("origin"))
    )
{
    checkKeys(dict, {"type", "moment", "origin"});
    if (mesh.bounds().contains(dict.get<vector>("origin")))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'origin' in " << dict.name() << " is "
            << dict.get<vector>("origin") << ", inside the mesh bounds "
            << mesh.bounds() << ": the dipole field is singular there; "
            << "place the dipole outside the domain" << exit(FatalIOError);
    }
}


// ************************************************************************* //
