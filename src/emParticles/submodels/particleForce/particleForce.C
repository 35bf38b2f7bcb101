/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "particleForce.H"
#include "selectModel.H"

namespace Foam
{
    defineTypeNameAndDebug(particleForce, 0);
    defineRunTimeSelectionTable(particleForce, dictionary);
}


Foam::autoPtr<Foam::particleForce> Foam::particleForce::New
(
    const word& name,
    externalFieldTable& fields,
    const incompressibleFluid& fluid,
    const dictionary& dict
)
{
    return selectModel
    (
        dictionaryConstructorTablePtr_, name, dict, "particle force"
    )(fields, fluid, dict);
}


// ************************************************************************* //
