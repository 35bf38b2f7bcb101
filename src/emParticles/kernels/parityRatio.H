/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Parity ratio of the electromagnetic to the drag force on an isolated
    particle of radius R and charge per unit volume q, Eq. (3.4):

        L = |q V (E + v_p x B)| / (1/2 C_D rho_f |v_f - v_p|^2 pi R^2)
          = 8 |q| R |E + v_p x B| / (3 C_D rho_f |v_f - v_p|^2),

    and its triangle-inequality bound, Eq. (3.5):

        L <= 8 |q| R (|E| + |v_p| |B|) / (3 C_D rho_f |v_f - v_p|^2).

    L = 1 is parity, Eqs. (3.6)-(3.8). The paper reports L at
    v_p = 0.5 v_f, Eq. (3.10). L is infinite where v_p = v_f (no drag).

Reference
    T. I. Zohdi, Embedded electromagnetically sensitive particle motion in
    functionalized fluids, Comp. Part. Mech. 1 (2014) 27-45.

\*---------------------------------------------------------------------------*/

#ifndef emp_parityRatio_H
#define emp_parityRatio_H

#include <Eigen/Dense>
#include <cmath>

namespace emp
{

//- 8 |q| R/(3 C_D rho_f |v_f - v_p|^2): L per unit electromagnetic force
//  per charge, Eqs. (3.4), (3.5)
inline double parityRatioFactor
(
    const double q,
    const double R,
    const Eigen::Vector3d& vf,
    const Eigen::Vector3d& vp,
    const double Cd,
    const double rhoF
)
{
    return 8.0*std::abs(q)*R/(3.0*Cd*rhoF*(vf - vp).squaredNorm());
}


//- Parity ratio L, Eq. (3.4)
inline double parityRatio
(
    const double q,
    const double R,
    const Eigen::Vector3d& E,
    const Eigen::Vector3d& B,
    const Eigen::Vector3d& vf,
    const Eigen::Vector3d& vp,
    const double Cd,
    const double rhoF
)
{
    return parityRatioFactor(q, R, vf, vp, Cd, rhoF)*(E + vp.cross(B)).norm();
}


//- Triangle-inequality bound of L, Eq. (3.5)
inline double parityRatioBound
(
    const double q,
    const double R,
    const Eigen::Vector3d& E,
    const Eigen::Vector3d& B,
    const Eigen::Vector3d& vf,
    const Eigen::Vector3d& vp,
    const double Cd,
    const double rhoF
)
{
    return
        parityRatioFactor(q, R, vf, vp, Cd, rhoF)
       *(E.norm() + vp.norm()*B.norm());
}


//- L at v_p = 0.5 v_f, as the paper reports it, Eq. (3.10)
inline double parityRatioAtHalfFluidVelocity
(
    const double q,
    const double R,
    const Eigen::Vector3d& E,
    const Eigen::Vector3d& B,
    const Eigen::Vector3d& vf,
    const double Cd,
    const double rhoF
)
{
    return parityRatio(q, R, E, B, vf, 0.5*vf, Cd, rhoF);
}


//- Bound of L at v_p = 0.5 v_f, Eq. (3.5)
inline double parityRatioBoundAtHalfFluidVelocity
(
    const double q,
    const double R,
    const Eigen::Vector3d& E,
    const Eigen::Vector3d& B,
    const Eigen::Vector3d& vf,
    const double Cd,
    const double rhoF
)
{
    return parityRatioBound(q, R, E, B, vf, 0.5*vf, Cd, rhoF);
}

} // End namespace emp

#endif

// ************************************************************************* //
