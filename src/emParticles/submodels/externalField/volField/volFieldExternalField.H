/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::volFieldExternalField

Description
    A field given per cell in a case file, constant/<field> (a
    volVectorField, e.g. written by setFields or a utility), optionally
    scaled in time: F(x, t) = s(t) F(x).

    At a particle in cell c the field is the cell's linear reconstruction,
    F(x) = F_c + (x - C_c) . grad(F)_c, exact for a linear field, and
    grad(F.F) = 2 grad(F)_c . F(x). grad(F) is computed once, when the
    field is read: nothing is differentiated per particle or iteration.

Usage
    \verbatim
    magneticField
    {
        type        volField;
        field       B0;                 // reads constant/B0
        scale       constant 1;         // optional Function1 s(t), default 1
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef volFieldExternalField_H
#define volFieldExternalField_H

#include "externalField.H"
#include "volFields.H"
#include "Function1.H"

namespace Foam
{

class volFieldExternalField
:
    public externalField
{
    volVectorField field_;

    volTensorField grad_;

    autoPtr<Function1<scalar>> scaleFunction_;

    scalar scale_;

    vector reconstruct(const vector& x, const label celli) const
    {
        return
            field_[celli]
          + ((x - field_.mesh().C()[celli]) & grad_[celli]);
    }

public:

    TypeName("volField");

    volFieldExternalField
    (
        const word& name,
        const fvMesh& mesh,
        const dictionary& dict
    );

    virtual void setTime(const scalar t)
    {
        scale_ = scaleFunction_.valid() ? scaleFunction_->value(t) : 1;
    }

    virtual vector value(const vector& x, const label celli) const
    {
        return scale_*reconstruct(x, celli);
    }

    virtual vector gradMagSqr(const vector& x, const label celli) const
    {
        return 2*sqr(scale_)*(grad_[celli] & reconstruct(x, celli));
    }

    virtual void describe(Ostream& os) const
    {
        os  << name_ << ": cell field " << field_.objectPath()
            << (scaleFunction_.valid() ? " scaled in time" : "");
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //
