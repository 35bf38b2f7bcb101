/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "pairLaw.H"
#include "selectModel.H"

namespace Foam
{
    defineTypeNameAndDebug(pairLaw, 0);
    defineRunTimeSelectionTable(pairLaw, dictionary);
}


Foam::autoPtr<Foam::pairLaw> Foam::pairLaw::New
(
    const word& name,
    const dictionary& dict,
    const word& what
)
{
    return selectModel
    (
        dictionaryConstructorTablePtr_, name, dict, what
    )(dict);
}


// ************************************************************************* //
