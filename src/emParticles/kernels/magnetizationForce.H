/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Magnetization force on a magnetizable particle, evaluated at its centre:

        F_mag = -grad(gamma B.B) = -gamma grad(B.B)         Eq. (3.15)

    gamma is a per-species material constant (it lumps the susceptibility,
    permeability and internal moment density of the particle material).
    The force needs the gradient of B.B: an analytic field provides it
    (externalFields.H), a case field its finite-volume gradient. In a
    uniform field the force is zero. With this sign, gamma > 0 drives a
    particle towards weaker field and gamma < 0 towards stronger field
    (paramagnetic attraction).

Reference
    T. I. Zohdi, Embedded electromagnetically sensitive particle motion in
    functionalized fluids, Comp. Part. Mech. 1 (2014) 27-45.

\*---------------------------------------------------------------------------*/

#ifndef emp_magnetizationForce_H
#define emp_magnetizationForce_H

#include <Eigen/Dense>

namespace emp
{

//- Magnetization force -gamma grad(B.B) from the gradient gradBB of B.B,
//  Eq. (3.15)
inline Eigen::Vector3d magnetizationForce
(
    const double gamma,
    const Eigen::Vector3d& gradBB
)
{
    return -gamma*gradBB;
}

} // End namespace emp

#endif

// ************************************************************************* //
