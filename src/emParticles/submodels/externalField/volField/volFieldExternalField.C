/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "volFieldExternalField.H"
#include "checkedRead.H"
#include "addToRunTimeSelectionTable.H"
#include "fvcGrad.H"

namespace Foam
{
    defineTypeNameAndDebug(volFieldExternalField, 0);
    addToRunTimeSelectionTable
    (
        externalField,
        volFieldExternalField,
        dictionary
    );
}


Foam::volFieldExternalField::volFieldExternalField
(
    const word& name,
    const fvMesh& mesh,
    const dictionary& dict
)
:
    externalField(name, dict),
    field_
    (
        IOobject
        (
            dict.get<word>("field"),
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh
    ),
    grad_(fvc::grad(field_)),
    interpolation_
    (
        meshFieldInterpolation::read
        (
            dict, meshFieldInterpolation::scheme::linear
        ),
        mesh
    ),
    scaleFunction_
    (
        dict.found("scale")
      ? Function1<scalar>::New("scale", dict)
      : autoPtr<Function1<scalar>>()
    ),
    scale_(1)
{
    // scaleCoeffs: where a Function1 may keep its coefficients
    checkKeys
    (
        dict, {"type", "field", "scale", "scaleCoeffs", "interpolation"}
    );
    interpolation_.update(field_);
    setTime(mesh.time().value());
}


// ************************************************************************* //
