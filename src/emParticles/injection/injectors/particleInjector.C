/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "particleInjector.H"
#include "selectModel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(particleInjector, 0);
    defineRunTimeSelectionTable(particleInjector, dictionary);
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::particleInjector> Foam::particleInjector::New
(
    const word& name,
    const fvMesh& mesh,
    const volVectorField& U,
    const dictionary& dict
)
{
    const word injectorType(dict.get<word>("type"));

    return selectModel
    (
        dictionaryConstructorTablePtr_, injectorType, dict, "injector"
    )(name, mesh, U, dict);
}


// ************************************************************************* //
