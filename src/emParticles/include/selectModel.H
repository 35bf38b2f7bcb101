/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    The one look-up of a runtime-selected model's constructor: the
    constructor registered under 'name' in a selection table, or an error
    naming the dictionary, what was looked for and every valid name.

Usage
    \verbatim
    return selectModel(dictionaryConstructorTablePtr_, name, dict, "pair law")
        (dict);
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef selectModel_H
#define selectModel_H

#include "dictionary.H"
#include "error.H"

namespace Foam
{

template<class Table>
typename Table::mapped_type selectModel
(
    const Table* table,
    const word& name,
    const dictionary& dict,
    const word& what
)
{
    auto cstrIter = table->cfind(name);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup(dict, what, name, *table) << exit(FatalIOError);
    }
    return cstrIter();
}

} // End namespace Foam

#endif

// ************************************************************************* //
