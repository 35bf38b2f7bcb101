/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::gravityParticleForce

Description
    Weight and buoyancy (kernels/gravityForce.H):

        F_g = m (1 - rho_f/rho_p) g

    with g the uniform gravitational acceleration of constant/g, read as
    OpenFOAM's own solvers read it (a uniformDimensionedVectorField of
    dimensions [0 1 -2 0 0 0 0]; the file is required), and rho_f the
    fluid density of constant/transportProperties. The force is constant
    per particle: it adds to the explicit part only, and a particle under
    gravity and Stokes drag keeps the first iterate as its fixed point
    (velocityIndependentLinearization). It acts on the particles alone:
    the fluid's own weight is balanced by its hydrostatic pressure, which
    the kinematic pressure p leaves out.

    Checked against the Stokes settling velocity and its exponential
    approach for both integrators (doc/verification.md, 'Settling').

Usage
    In constant/<cloud>Properties:
    \verbatim
    forces
    {
        gravity     {}          // no keys; g from constant/g
    }
    \endverbatim
    constant/g:
    \verbatim
    FoamFile { version 2.0; format ascii; class uniformDimensionedVectorField;
               object g; }
    dimensions      [0 1 -2 0 0 0 0];
    value           (0 -9.81 0);
    \endverbatim

SourceFiles
    gravityParticleForce.C

\*---------------------------------------------------------------------------*/

#ifndef gravityParticleForce_H
#define gravityParticleForce_H

#include "particleForce.H"

namespace Foam
{

class gravityParticleForce
:
    public particleForce
{
    //- Gravitational acceleration [m/s^2]
    const vector g_;

    //- Fluid density [kg/m^3]
    const scalar rhoF_;

public:

    TypeName("gravity");

    //- g of constant/g (the registered object if one exists)
    static vector readGravity(const fvMesh& mesh);

    gravityParticleForce
    (
        externalFieldTable& fields,
        const incompressibleFluid& fluid,
        const dictionary& dict
    );

    const vector& g() const
    {
        return g_;
    }

    //- A constant force: no velocity in it
    virtual bool velocityIndependentLinearization() const
    {
        return true;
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
