/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Lorentz force on a point charge and its cyclotron frequency.

        F = Q (E + v x B)                                   Eq. (2.1)
        omega = Q |B| / m                                   Sec. 2

    omega is signed with Q: with B = |B| e3 the velocity turns as
    (v0 cos(omega t), -v0 sin(omega t)), Eq. (2.5). The gyration radius is
    v_perp/|omega|, Eq. (2.6).

Reference
    T. I. Zohdi, Embedded electromagnetically sensitive particle motion in
    functionalized fluids, Comp. Part. Mech. 1 (2014) 27-45.

\*---------------------------------------------------------------------------*/

#ifndef emp_lorentzForce_H
#define emp_lorentzForce_H

#include <Eigen/Dense>

namespace emp
{

//- Lorentz force on charge Q moving with v in the fields E and B, Eq. (2.1)
inline Eigen::Vector3d lorentzForce
(
    const double Q,
    const Eigen::Vector3d& E,
    const Eigen::Vector3d& v,
    const Eigen::Vector3d& B
)
{
    return Q*(E + v.cross(B));
}


//- Signed cyclotron frequency Q |B|/m of charge Q, mass m in |B| = Bmag
inline double cyclotronFrequency
(
    const double Q,
    const double Bmag,
    const double m
)
{
    return Q*Bmag/m;
}

} // End namespace emp

#endif

// ************************************************************************* //
