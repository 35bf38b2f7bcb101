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

    At a particle's iterate x, in the cell c that holds it (the iterate is
    tracked there, phiSchemeMotion.H), the field is interpolated by the
    chosen scheme (meshFieldInterpolation.H): linear (the default), the
    cell's linear reconstruction F(x) = F_c + (x - C_c) . grad(F)_c, exact
    for a linear field, also in boundary cells; cellPoint, OpenFOAM's
    interpolationCellPoint, continuous across faces and exact for a linear
    field on hexes whose boundary values are the field's; or cell, F_c.
    grad(F.F) = 2 grad(F)_c . F(x) with F(x) so interpolated. grad(F) and
    the point values are computed once, when the field is read: nothing is
    differentiated per particle or iteration.

Usage
    \verbatim
    magneticField
    {
        type        volField;
        field       B0;                 // reads constant/B0
        scale       constant 1;         // optional Function1 s(t), default 1
        interpolation linear;           // linear (default) | cellPoint | cell
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef volFieldExternalField_H
#define volFieldExternalField_H

#include "externalField.H"
#include "volFields.H"
#include "Function1.H"
#include "meshFieldInterpolation.H"

namespace Foam
{

class volFieldExternalField
:
    public externalField
{
    volVectorField field_;

    volTensorField grad_;

    meshFieldInterpolation interpolation_;

    autoPtr<Function1<scalar>> scaleFunction_;

    scalar scale_;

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

    virtual bool steady() const
    {
        return !scaleFunction_.valid() || scaleFunction_->type() == "constant";
    }

    virtual vector value(const vector& x, const label celli) const
    {
        return scale_*interpolation_.value(x, celli);
    }

    virtual vector gradMagSqr(const vector& x, const label celli) const
    {
        return gradMagSqrAt(x, celli, nullptr);
    }

    virtual vector valueAt
    (
        const vector& x,
        const label celli,
        const particle* at
    ) const
    {
        return scale_*interpolation_.value(x, celli, at);
    }

    virtual vector gradMagSqrAt
    (
        const vector& x,
        const label celli,
        const particle* at
    ) const
    {
        return
            2*sqr(scale_)
           *(grad_[celli] & interpolation_.value(x, celli, at));
    }

    virtual void describe(Ostream& os) const
    {
        os  << name_ << ": cell field " << field_.objectPath()
            << (scaleFunction_.valid() ? " scaled in time" : "")
            << ", interpolation " << interpolation_.name();
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //
