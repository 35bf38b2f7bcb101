/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "contactLaw.H"

namespace Foam
{
    defineTypeNameAndDebug(contactLaw, 0);
    defineRunTimeSelectionTable(contactLaw, dictionary);
}


Foam::autoPtr<Foam::contactLaw> Foam::contactLaw::New(const dictionary& dict)
{
    const word model(dict.get<word>("model"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(model);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "contact model",
            model,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return cstrIter()(dict);
}


// ************************************************************************* //
