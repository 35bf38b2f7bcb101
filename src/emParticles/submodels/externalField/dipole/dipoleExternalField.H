/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::dipoleExternalField

Description
    The magnetic field of a point dipole of moment m [A m^2] at x0,
    B = mu0/(4 pi) (3 (m.n) n - m)/r^3, n = (x - x0)/r, with its analytic
    grad(B.B) (emp::DipoleField). The dipole must lie outside the region
    the particles visit (the field is singular at x0).

Usage
    \verbatim
    magneticField
    {
        type        dipole;
        moment      (0 0 100);      // [A m^2]
        origin      (1 0.5 -0.2);   // [m]
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef dipoleExternalField_H
#define dipoleExternalField_H

#include "externalField.H"
#include "eigenVector.H"
#include "externalFields.H"

namespace Foam
{

class dipoleExternalField
:
    public externalField
{
    emp::DipoleField field_;

public:

    TypeName("dipole");

    dipoleExternalField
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
        os  << name_ << ": dipole of moment " << dict_.get<vector>("moment")
            << " at " << dict_.get<vector>("origin");
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //
