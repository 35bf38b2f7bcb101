/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::externalFieldTable

Description
    The external fields of a cloud by dictionary name (electricField,
    magneticField), each constructed when a force first asks for it: a
    field no force uses is never read. setTime() evaluates the time
    dependence of every constructed field.

SourceFiles
    externalFieldTable.C

\*---------------------------------------------------------------------------*/

#ifndef externalFieldTable_H
#define externalFieldTable_H

#include "externalField.H"
#include "HashPtrTable.H"

namespace Foam
{

class externalFieldTable
{
    const fvMesh& mesh_;

    //- The cloud properties the field dictionaries are read from
    const dictionary& properties_;

    HashPtrTable<externalField> fields_;

    //- Does every constructed field have the property?
    template<class Property>
    bool all(const Property& property) const;

public:

    externalFieldTable(const fvMesh& mesh, const dictionary& properties);

    externalFieldTable(const externalFieldTable&) = delete;
    void operator=(const externalFieldTable&) = delete;


    // Member Functions

        //- The cloud properties (for messages)
        const dictionary& properties() const
        {
            return properties_;
        }

        //- The field of the given dictionary name, constructed on first
        //  use; nullptr when the dictionary is absent
        externalField* get(const word& dictName);

        //- As get(), but the field is required by the force 'user'
        externalField& require(const word& dictName, const word& user);

        //- The field if a force has constructed it, else nullptr
        const externalField* find(const word& dictName) const
        {
            return fields_.lookup(dictName, nullptr);
        }

        //- Number of fields constructed
        label size() const
        {
            return fields_.size();
        }

        //- Is every constructed field uniform in space?
        bool uniformInSpace() const;

        //- Is every constructed field the same at every time?
        bool steady() const;

        void setTime(const scalar t);

        //- One log line per constructed field
        void describe(Ostream& os) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
