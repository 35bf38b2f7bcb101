/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::linearGradientExternalField

Description
    F(x) = F0 + G (x - x0), G_ij = dF_i/dx_j constant;
    grad(F.F) = 2 G^T F(x) (emp::LinearGradientField).

Usage
    \verbatim
    magneticField
    {
        type        linearGradient;
        value       (0 0 1);            // F0 at origin
        origin      (0 0 0);            // x0
        gradient    (0 0 0  0 0 0  0 0 10);  // G row by row, G_zz = dBz/dz
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef linearGradientExternalField_H
#define linearGradientExternalField_H

#include "externalField.H"
#include "eigenVector.H"
#include "externalFields.H"

namespace Foam
{

class linearGradientExternalField
:
    public externalField
{
    emp::LinearGradientField field_;

public:

    TypeName("linearGradient");

    linearGradientExternalField
    (
        const word& name,
        const fvMesh& mesh,
        const dictionary& dict
    );

    virtual vector value(const vector& x, const label) const
    {
        return toFoam(field_.value(toEigen(x)));
    }

    virtual vector gradMagSqr(const vector& x, const label) const
    {
        return toFoam(field_.gradMagSqr(toEigen(x)));
    }

    virtual void describe(Ostream& os) const
    {
        os  << name_ << ": linear gradient " << dict_.get<tensor>("gradient")
            << " from " << dict_.get<vector>("value") << " at "
            << dict_.get<vector>("origin");
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //
