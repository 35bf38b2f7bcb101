/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "cloudFunctionObject.H"

namespace Foam
{
    defineTypeNameAndDebug(cloudFunctionObject, 0);
    defineRunTimeSelectionTable(cloudFunctionObject, dictionary);
}


Foam::cloudFunctionObjectList::cloudFunctionObjectList
(
    const cloudFunctionObject::context& cloud
)
{
    const wordList names
    (
        cloudFunctionObject::dictionaryConstructorTablePtr_->sortedToc()
    );
    for (const word& name : names)
    {
        const dictionary* dict = cloud.properties.findDict(name);
        if (dict || name == "parityRatio")
        {
            append
            (
                cloudFunctionObject::dictionaryConstructorTablePtr_
                    ->cfind(name)()(cloud, dict ? *dict : dictionary::null)
            );
        }
    }
}


void Foam::cloudFunctionObjectList::report()
{
    for (cloudFunctionObject& f : *this)
    {
        f.report();
    }
}


void Foam::cloudFunctionObjectList::atStart()
{
    for (cloudFunctionObject& f : *this)
    {
        f.atStart();
    }
}


void Foam::cloudFunctionObjectList::postMove()
{
    for (cloudFunctionObject& f : *this)
    {
        f.postMove();
    }
}


// ************************************************************************* //
