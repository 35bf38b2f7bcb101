/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::uniformExternalField

Description
    A field uniform in space, F(t) given by any OpenFOAM Function1 of time.
    grad(F.F) = 0: a uniform field exerts no magnetization force.

Usage
    \verbatim
    magneticField
    {
        type    uniform;
        value   constant (0 0 1000);     // or table, sine, ... [T or V/m]
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef uniformExternalField_H
#define uniformExternalField_H

#include "externalField.H"
#include "Function1.H"

namespace Foam
{

class uniformExternalField
:
    public externalField
{
    autoPtr<Function1<vector>> valueFunction_;

    vector value_;

public:

    TypeName("uniform");

    uniformExternalField
    (
        const word& name,
        const fvMesh& mesh,
        const dictionary& dict
    );

    virtual void setTime(const scalar t)
    {
        value_ = valueFunction_->value(t);
    }

    virtual vector value(const vector&, const label) const
    {
        return value_;
    }

    virtual vector gradMagSqr(const vector&, const label) const
    {
        return Zero;
    }

    virtual bool uniformInSpace() const
    {
        return true;
    }

    virtual bool steady() const
    {
        return valueFunction_->type() == "constant";
    }

    //- Constant in time and zero
    virtual bool zero() const
    {
        return steady() && value_ == vector::zero;
    }

    virtual void describe(Ostream& os) const
    {
        os  << name_ << ": uniform " << valueFunction_->type()
            << ", value at the start " << value_;
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //
