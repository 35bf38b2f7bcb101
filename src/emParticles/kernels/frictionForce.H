/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Regularized stick/slip friction between two spheres in contact (no
    particle rotation), Eqs. (5.5)-(5.8). With n = n_ij of Eq. (5.4),
    v_ij = v_j - v_i and |F_con| the normal contact force magnitude:

        v_t = v_ij - (v_ij . n) n                           Eq. (5.7)
        stick if |K_f v_t dt| < mu_s |F_con|:               Eq. (5.5)
            F_fric,ij = K_f v_t dt                          Eq. (5.6)
        else slip:
            F_fric,ij = mu_d |F_con| v_t/|v_t|              Eq. (5.8)

    The force is on i (on j it is the negative); it drags i along with
    the tangential motion of j, so it opposes the relative sliding. With
    v_t = 0 the force is zero, never a NaN: the stick branch gives zero
    when |F_con| > 0, the slip branch is guarded when |F_con| = 0.

Usage
    \verbatim
    const emp::FrictionCoeffs coeffs{Kf, muS, muD, dt};
    const Eigen::Vector3d Fi = emp::frictionForce(vj - vi, n, fn, coeffs);
    \endverbatim

Reference
    T. I. Zohdi, Embedded electromagnetically sensitive particle motion in
    functionalized fluids, Comp. Part. Mech. 1 (2014) 27-45.

\*---------------------------------------------------------------------------*/

#ifndef emp_frictionForce_H
#define emp_frictionForce_H

#include <Eigen/Dense>

namespace emp
{

//- Coefficients of the stick/slip law, Eqs. (5.5)-(5.8)
struct FrictionCoeffs
{
    //- Frictional contact compliance K_f [kg/s^2]
    double Kf;

    //- Static friction coefficient mu_s [-]
    double muS;

    //- Dynamic (sliding) friction coefficient mu_d [-]
    double muD;

    //- Time step dt [s] of Eq. (5.6); the caller sets it every step
    double dt;
};


//- Tangential part of the relative velocity vij = v_j - v_i for the unit
//  normal n, Eq. (5.7)
inline Eigen::Vector3d tangentialVelocity
(
    const Eigen::Vector3d& vij,
    const Eigen::Vector3d& n
)
{
    return vij - vij.dot(n)*n;
}


//- Friction force on i, Eqs. (5.5)-(5.8), for the relative velocity
//  vij = v_j - v_i, unit normal n and normal force magnitude fn = |F_con|
inline Eigen::Vector3d frictionForce
(
    const Eigen::Vector3d& vij,
    const Eigen::Vector3d& n,
    const double fn,
    const FrictionCoeffs& coeffs
)
{
    const Eigen::Vector3d vt = tangentialVelocity(vij, n);
    const Eigen::Vector3d stick = coeffs.Kf*coeffs.dt*vt;

    if (stick.norm() < coeffs.muS*fn)
    {
        return stick;
    }

    const double vtMag = vt.norm();

    if (vtMag == 0)
    {
        return Eigen::Vector3d::Zero();
    }

    return (coeffs.muD*fn/vtMag)*vt;
}

} // End namespace emp

#endif

// ************************************************************************* //
