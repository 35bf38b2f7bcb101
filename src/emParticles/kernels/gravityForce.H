/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Weight and buoyancy of a sphere of volume V and density rho_p in a
    fluid of density rho_f at rest in the gravitational acceleration g
    (Archimedes):

        F_g = (rho_p - rho_f) V g = m (1 - rho_f/rho_p) g

    With Stokes drag beta = 6 pi mu R alone the particle relaxes to the
    settling velocity

        v_s = F_g/beta = 2/9 (rho_p - rho_f) g R^2/mu

    exponentially, v(t) = v_s + (v0 - v_s) exp(-t/tau_p), with
    tau_p = m/beta = 2/9 rho_p R^2/mu (doc/physics.md Sec. 8).

Reference
    G. G. Stokes, On the effect of the internal friction of fluids on the
    motion of pendulums, Trans. Cambridge Phil. Soc. 9 (1851) 8-106.

\*---------------------------------------------------------------------------*/

#ifndef emp_gravityForce_H
#define emp_gravityForce_H

#include <Eigen/Dense>

namespace emp
{

//- Weight less buoyancy of a particle of mass m and density rhoP in a
//  fluid of density rhoF, in the gravitational acceleration g
inline Eigen::Vector3d buoyantWeight
(
    const double m,
    const double rhoP,
    const double rhoF,
    const Eigen::Vector3d& g
)
{
    return m*(1 - rhoF/rhoP)*g;
}


//- Stokes settling velocity of a sphere of radius R, density rhoP in a
//  fluid of density rhoF and dynamic viscosity mu
inline Eigen::Vector3d stokesSettlingVelocity
(
    const double R,
    const double rhoP,
    const double rhoF,
    const double mu,
    const Eigen::Vector3d& g
)
{
    return 2.0/9.0*(rhoP - rhoF)*R*R/mu*g;
}

} // End namespace emp

#endif

// ************************************************************************* //
