/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Tangential spring friction with a contact history (Cundall and Strack
    1979), the form DEM codes use beside the stick/slip law of Eqs.
    (5.5)-(5.8) (frictionForce.H, doc/physics.md Sec. 5). Per contact the
    tangential displacement xi of j relative to i is accumulated over the
    contact's life; with n = n_ij of Eq. (5.4), v_ij = v_j - v_i,
    v_t = v_ij - (v_ij . n) n (Eq. (5.7)) and fn = |F_con|:

        xi(t)   = integral of v_t over the contact's life, kept in the
                  current tangent plane
        F_trial = k_t xi + eta_t v_t                   (force on i)
        stick:  F_t,ij = F_trial             if |F_trial| <= mu fn
        slide:  F_t,ij = mu_d fn F_trial/|F_trial|,
                xi     = (F_t,ij - eta_t v_t)/k_t      (xi on the cap)

    with mu = mu_s while the contact sticks and mu = mu_d while it slides
    (it slides on while |F_trial| > mu_d fn, and sticks again when the
    relative motion reverses), so the static/dynamic hysteresis does not
    depend on the step. The force is on i (on j it is the negative): it
    drags i along with j, as the stick/slip law does.

    One sub-step h from a stored state (xi0, v_t0) at its start:

        xi1 = R(xi0) + h/2 (R(v_t0) + v_t1)            (trapezoidal rule)

    R() turns a vector into the current tangent plane keeping its length
    (toTangentPlane()). In stick with a fixed normal xi1 is then exactly
    the relative tangential displacement the phi-scheme's position update
    Eq. (5.12) gives for phi = 1/2, so the spring's energy k_t |xi|^2/2 is
    exchanged with the kinetic energy without loss, and what is dissipated
    (only in sliding and by eta_t) converges at second order in h instead
    of scaling with h as K_f v_t dt does. h = 0 gives the force at the
    stored state itself.

    A contact that begins within the sub-step: its age is estimated from
    the overlap and the approach speed (contactAge()), xi1 = age v_t1, so
    the onset costs no first-order error in xi either.

    Exactly antisymmetric: swapping i and j (n -> -n, v_ij -> -v_ij,
    xi0 -> -xi0, v_t0 -> -v_t0) negates the force and the new state bit
    for bit.

Usage
    \verbatim
    const emp::TangentialSpringCoeffs coeffs{kt, etat, muS, muD};
    emp::TangentialContact c{xi0, vt0, sliding0};     // at the sub-step start
    const emp::TangentialSpringResult r =
        emp::tangentialSpringForce(c, vj - vi, n, fn, h, coeffs);
    // r.F: force on i at the iterate; r.state: the history if accepted
    \endverbatim

Reference
    P. A. Cundall, O. D. L. Strack, A discrete numerical model for granular
    assemblies, Geotechnique 29 (1979) 47-65.
    T. I. Zohdi, Embedded electromagnetically sensitive particle motion in
    functionalized fluids, Comp. Part. Mech. 1 (2014) 27-45.

\*---------------------------------------------------------------------------*/

#ifndef emp_tangentialSpring_H
#define emp_tangentialSpring_H

#include "frictionForce.H"

#include <Eigen/Dense>
#include <algorithm>

namespace emp
{

//- Coefficients of the tangential spring
struct TangentialSpringCoeffs
{
    //- Tangential stiffness k_t [N/m]
    double kt;

    //- Tangential damping eta_t [kg/s] (0: no dashpot)
    double etat;

    //- Static friction coefficient mu_s [-]
    double muS;

    //- Dynamic (sliding) friction coefficient mu_d [-], <= mu_s
    double muD;
};


//- The history of one contact, oriented from i to j: the displacement xi
//  of j relative to i, the tangential relative velocity v_t at the state
//  xi belongs to, and whether the contact slides
struct TangentialContact
{
    Eigen::Vector3d xi;
    Eigen::Vector3d vt;
    bool sliding;

    //- The same contact seen from j (i and j swapped)
    TangentialContact reversed() const
    {
        return {-xi, -vt, sliding};
    }
};


struct TangentialSpringResult
{
    //- Tangential force on i
    Eigen::Vector3d F;

    //- The contact's history at the end of the sub-step
    TangentialContact state;
};


//- The vector a turned into the plane normal to the unit vector n, its
//  length kept (its normal part projected out, the rest rescaled); zero
//  if a is zero or parallel to n
inline Eigen::Vector3d toTangentPlane
(
    const Eigen::Vector3d& a,
    const Eigen::Vector3d& n
)
{
    const Eigen::Vector3d p = a - a.dot(n)*n;
    const double pMag = p.norm();
    if (pMag == 0)
    {
        return Eigen::Vector3d::Zero();
    }
    return (a.norm()/pMag)*p;
}


//- Estimated time a contact that began within the last sub-step h has
//  lasted: overlap/approach speed, at most h (h when the pair does not
//  approach). overlap = R_i + R_j - d > 0, vn = v_ij . n (< 0 approaching)
inline double contactAge
(
    const double overlap,
    const double vn,
    const double h
)
{
    if (!(vn < 0) || overlap >= -vn*h)
    {
        return h;
    }
    return std::max(0.0, overlap/(-vn));
}


//- Tangential force on i after a sub-step h from the stored contact c,
//  for the relative velocity vij = v_j - v_i, unit normal n and normal
//  force magnitude fn >= 0 at the end of the sub-step; and the new history
inline TangentialSpringResult tangentialSpringForce
(
    const TangentialContact& c,
    const Eigen::Vector3d& vij,
    const Eigen::Vector3d& n,
    const double fn,
    const double h,
    const TangentialSpringCoeffs& coeffs
)
{
    const Eigen::Vector3d vt = tangentialVelocity(vij, n);
    const Eigen::Vector3d xi =
        toTangentPlane(c.xi, n) + (0.5*h)*(toTangentPlane(c.vt, n) + vt);
    const Eigen::Vector3d trial = coeffs.kt*xi + coeffs.etat*vt;
    const double trialMag = trial.norm();
    const double limit = (c.sliding ? coeffs.muD : coeffs.muS)*fn;

    if (trialMag <= limit)
    {
        return {trial, {xi, vt, false}};
    }

    const Eigen::Vector3d F = (coeffs.muD*fn/trialMag)*trial;
    return {F, {(F - coeffs.etat*vt)/coeffs.kt, vt, true}};
}

} // End namespace emp

#endif

// ************************************************************************* //
