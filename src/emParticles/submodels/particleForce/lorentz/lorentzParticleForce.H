/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::lorentzParticleForce

Description
    Lorentz force on a charge Q, Eq. (2.1):

        F_lor = Q (E(x, t) + v x B(x, t))

    Q E is explicit; Q v x B is linear in v and solved exactly in the
    particle update, so that a strong field (large omega dt, omega = Q|B|/m)
    limits neither stability nor the convergence of the iteration. The
    force is built by the kernels emp::addElectric and emp::addMagnetic
    (kernels/lorentzForce.H, tested in tests/kernels/lorentzForceTest.C).
    Uses the cloud's electricField and/or magneticField (at least one).

    Reference: T. I. Zohdi, Comp. Part. Mech. 1 (2014) 27-45, Sec. 2.

Usage
    \verbatim
    forces
    {
        lorentz {}
    }
    electricField   { type uniform; value constant (0 0 1); }    // optional
    magneticField   { type uniform; value constant (0 0 1000); } // optional
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef lorentzParticleForce_H
#define lorentzParticleForce_H

#include "particleForce.H"
#include "externalField.H"

namespace Foam
{

class lorentzParticleForce
:
    public particleForce
{
    //- Electric field, or nullptr
    externalField* E_;

    //- Magnetic field, or nullptr
    externalField* B_;

public:

    TypeName("lorentz");

    lorentzParticleForce
    (
        externalFieldTable& fields,
        const incompressibleFluid& fluid,
        const dictionary& dict
    );

    //- Q E explicit and Q v x B implicit: no coefficient depends on v
    virtual bool velocityIndependentLinearization() const
    {
        return true;
    }

    //- Zero without charge, or without E and B (each absent or zero
    //  everywhere at every time)
    virtual bool vanishes(const scalar maxQ, const scalar) const
    {
        return
            maxQ == 0
         || ((!E_ || E_->zero()) && (!B_ || B_->zero()));
    }

    virtual void add
    (
        const particleForceInput& in,
        emp::LinearizedForce& F
    ) const;

    virtual void describe(Ostream& os) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
