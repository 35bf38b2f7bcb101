/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::frictionPairLaw

Description
    Stick/slip friction between particles in contact, Eqs. (5.5)-(5.8): the
    stick force K_f dt v_t while it is below mu_s fn, else the sliding force
    mu_d fn v_t/|v_t| (kernels/frictionForce.H, doc/physics.md Sec. 5). It
    acts only while the contact law's normal force fn is positive, so it
    follows the contact law in the list; dt is the particle sub-step, so
    the energy it dissipates depends on the sub-step: the tangential
    spring (tangentialSpringPairLaw.H) is the form that does not.
    The default friction model ('model stickSlip' or no model key).

Usage
    In pairInteractions of constant/<cloud>Properties:
    \verbatim
    friction { Kf 0.01; muS 0.3; muD 0.2; }  // Kf > 0, 0 <= muD <= muS <= 10
    friction { model stickSlip; Kf 0.01; muS 0.3; muD 0.2; }    // the same
    \endverbatim

SourceFiles
    frictionPairLaw.C

\*---------------------------------------------------------------------------*/

#ifndef frictionPairLaw_H
#define frictionPairLaw_H

#include "pairLaw.H"

namespace Foam
{

class frictionPairLaw
:
    public pairLaw
{
    emp::FrictionCoeffs coeffs_;

public:

    TypeName("friction");

    explicit frictionPairLaw(const dictionary& dict);

    virtual void add
    (
        const emp::PairInput& pair,
        emp::PairResult& sum
    ) const
    {
        if (sum.fn > 0)
        {
            sum.F += emp::frictionForce(pair.vij, pair.n, sum.fn, coeffs_);
        }
    }

    //- Acts only in contact
    virtual scalar range(const scalar Rmax) const
    {
        return 0;
    }

    virtual void setSubStep(const scalar h)
    {
        coeffs_.dt = h;
    }

    virtual void describe(Ostream& os) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
