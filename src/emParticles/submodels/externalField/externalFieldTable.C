/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "externalFieldTable.H"

Foam::externalFieldTable::externalFieldTable
(
    const fvMesh& mesh,
    const dictionary& properties
)
:
    mesh_(mesh),
    properties_(properties),
    fields_()
{}


Foam::externalField* Foam::externalFieldTable::get(const word& dictName)
{
    if (!fields_.found(dictName))
    {
        const dictionary* dict = properties_.findDict(dictName);
        if (!dict)
        {
            return nullptr;
        }
        fields_.set
        (
            dictName,
            externalField::New(dictName, mesh_, *dict).ptr()
        );
    }
    return fields_[dictName];
}


Foam::externalField& Foam::externalFieldTable::require
(
    const word& dictName,
    const word& user
)
{
    externalField* fieldPtr = get(dictName);
    if (!fieldPtr)
    {
        FatalIOErrorInFunction(properties_)
            << "The " << user << " force in " << properties_.name()
            << " needs a dictionary '" << dictName << "'"
            << exit(FatalIOError);
    }
    return *fieldPtr;
}


template<class Property>
bool Foam::externalFieldTable::all(const Property& property) const
{
    forAllConstIters(fields_, iter)
    {
        if (!property(*iter.val()))
        {
            return false;
        }
    }
    return true;
}


bool Foam::externalFieldTable::uniformInSpace() const
{
    return all([](const externalField& f) { return f.uniformInSpace(); });
}


bool Foam::externalFieldTable::steady() const
{
    return all([](const externalField& f) { return f.steady(); });
}


void Foam::externalFieldTable::setTime(const scalar t)
{
    forAllIters(fields_, iter)
    {
        iter.val()->setTime(t);
    }
}


void Foam::externalFieldTable::describe(Ostream& os) const
{
    forAllConstIters(fields_, iter)
    {
        os  << "    field ";
        iter.val()->describe(os);
        os  << nl;
    }
}


// ************************************************************************* //
