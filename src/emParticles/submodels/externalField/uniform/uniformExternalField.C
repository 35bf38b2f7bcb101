/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "uniformExternalField.H"
#include "checkedRead.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(uniformExternalField, 0);
    addToRunTimeSelectionTable
    (
        externalField,
        uniformExternalField,
        dictionary
    );
}


Foam::uniformExternalField::uniformExternalField
(
    const word& name,
    const fvMesh& mesh,
    const dictionary& dict
)
:
    externalField(name, dict),
    valueFunction_(Function1<vector>::New("value", dict)),
    value_(valueFunction_->value(mesh.time().value()))
{
    // valueCoeffs: where a Function1 may keep its coefficients
    checkKeys(dict, {"type", "value", "valueCoeffs"});
}


// ************************************************************************* //
