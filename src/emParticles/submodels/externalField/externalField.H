/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::externalField

Description
    An applied field F(x, t), electric E [V/m] or magnetic B [T], at the
    particle positions, with the gradient of F.F that the magnetization force
    of Eq. (3.15) needs. Runtime selectable by 'type':

      - uniform:         F(t), a Function1 of time (constant, table, sine...)
      - linearGradient:  F = F0 + G (x - x0), G_ij = dF_i/dx_j
      - dipole:          the field of a point magnetic dipole
      - volField:        a volVectorField read from constant/<field>,
                         optionally scaled by a Function1 of time

    setTime(t) is called before the fields are evaluated at time t: at the
    start of each step and at the end of each particle sub-step, again in
    every staggered iterate. value and gradMagSqr are then evaluated per
    particle and iterate at the iterate's position x in the cell celli
    that holds it, found by tracking (phiSchemeMotion.H); the ...At
    variants also receive the tracked particle (its tet and barycentric
    coordinates), which volField's cellPoint interpolation uses. Only
    volField uses celli.

SourceFiles
    externalField.C

\*---------------------------------------------------------------------------*/

#ifndef externalField_H
#define externalField_H

#include "fvMesh.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "particle.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class externalField Declaration
\*---------------------------------------------------------------------------*/

class externalField
{
protected:

    //- Name of its dictionary ("electricField" or "magneticField"), for
    //  messages
    const word name_;

    //- Its dictionary (for error messages)
    const dictionary dict_;


public:

    //- Runtime type information
    TypeName("externalField");

    declareRunTimeSelectionTable
    (
        autoPtr,
        externalField,
        dictionary,
        (
            const word& name,
            const fvMesh& mesh,
            const dictionary& dict
        ),
        (name, mesh, dict)
    );


    // Constructors

        externalField(const word& name, const dictionary& dict);

        //- Select by dict's 'type'
        static autoPtr<externalField> New
        (
            const word& name,
            const fvMesh& mesh,
            const dictionary& dict
        );


    virtual ~externalField() = default;


    // Member Functions

        const word& name() const
        {
            return name_;
        }

        //- Evaluate the time dependence at time t
        virtual void setTime(const scalar t)
        {}

        //- Field value at x
        virtual vector value(const vector& x, const label celli) const = 0;

        //- grad(F.F) at x
        virtual vector gradMagSqr(const vector& x, const label celli) const
            = 0;

        //- Field value at x in celli, 'at' the particle tracked to x
        //  (nullptr: none); the same as value() unless overridden
        virtual vector valueAt
        (
            const vector& x,
            const label celli,
            const particle* at
        ) const
        {
            return value(x, celli);
        }

        //- grad(F.F) at x in celli, 'at' as for valueAt
        virtual vector gradMagSqrAt
        (
            const vector& x,
            const label celli,
            const particle* at
        ) const
        {
            return gradMagSqr(x, celli);
        }

        //- Is the field the same everywhere (at every time)? Then the
        //  particles' iterates need not be tracked for it
        virtual bool uniformInSpace() const
        {
            return false;
        }

        //- Is the field the same at every time (setTime changes nothing)?
        virtual bool steady() const
        {
            return true;
        }

        //- Is the field zero everywhere at every time? Then a force of
        //  this field alone is not evaluated (particleForce::vanishes)
        virtual bool zero() const
        {
            return false;
        }

        //- One line for the log
        virtual void describe(Ostream& os) const = 0;
};

} // End namespace Foam

#endif

// ************************************************************************* //
