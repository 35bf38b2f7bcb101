/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::magnetizationParticleForce

Description
    Magnetization force on a particle of magnetization constant gamma,
    Eq. (3.15):

        F_mag = -grad(gamma B.B)

    evaluated at the particle centre from the magneticField's grad(B.B)
    (analytic, or computed once per field update for a volField). Exactly
    zero in a uniform field. gamma is per particle ('gamma' of
    initialParticles); gamma > 0 drives particles towards weaker field.

    Reference: T. I. Zohdi, Comp. Part. Mech. 1 (2014) 27-45, Sec. 3.

Usage
    \verbatim
    forces
    {
        magnetization {}
    }
    magneticField   { type dipole; moment (0 0 100); origin (1 0.5 -0.5); }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef magnetizationParticleForce_H
#define magnetizationParticleForce_H

#include "particleForce.H"
#include "externalField.H"

namespace Foam
{

class magnetizationParticleForce
:
    public particleForce
{
    const externalField& B_;

public:

    TypeName("magnetization");

    magnetizationParticleForce
    (
        externalFieldTable& fields,
        const incompressibleFluid& fluid,
        const dictionary& dict
    );

    //- A function of the position only, Eq. (3.15)
    virtual bool velocityIndependentLinearization() const
    {
        return true;
    }

    //- Zero when every gamma is zero, or B is uniform (grad(B.B) = 0)
    virtual bool vanishes(const scalar, const scalar maxGamma) const
    {
        return maxGamma == 0 || B_.uniformInSpace();
    }

    virtual void add
    (
        const particleForceInput& in,
        emp::LinearizedForce& F
    ) const;

    virtual void describe(Ostream& os) const
    {
        os  << "magnetization -grad(gamma B.B), Eq. (3.15)";
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //
