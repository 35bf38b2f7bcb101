/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Linear spring-dashpot (Cundall-Strack) normal contact between two
    spheres i and j, centres r_i, r_j, radii R_i, R_j, masses m_i, m_j,
    velocities v_i, v_j, distance d = |r_j - r_i|:

        delta = R_i + R_j - d               overlap, contact while > 0
        n = (r_j - r_i)/d                   unitNormal(), contactForce.H
        ddelta/dt = -(v_j - v_i) . n        approach rate
        f_n = k_n delta + eta_n ddelta/dt   while delta > 0, else 0

    f_n is the magnitude on the pair, repulsive positive; the force on i is
    -f_n n, on j +f_n n. The damping eta_n follows from a coefficient of
    restitution e in (0, 1]:

        eta_n = 2 zeta sqrt(m_eff k_n)
        zeta = -ln(e)/sqrt(pi^2 + ln(e)^2)
        m_eff = m_i m_j/(m_i + m_j)

    In contact the overlap obeys the damped oscillator

        m_eff delta'' + eta_n delta' + k_n delta = 0,

    omega_n = sqrt(k_n/m_eff), damped frequency omega_d = omega_n
    sqrt(1 - zeta^2). From first touch (delta = 0, delta' = u > 0) it is
    delta = u/omega_d exp(-zeta omega_n t) sin(omega_d t), back at delta = 0
    after the contact duration

        t_c = pi/sqrt(k_n/m_eff - (eta_n/(2 m_eff))^2)
            = pi/(omega_n sqrt(1 - zeta^2))
            = sqrt((pi^2 + ln(e)^2) m_eff/k_n)

    with the separation speed u exp(-zeta pi/sqrt(1 - zeta^2)) = e u. The
    last form of t_c (1 - zeta^2 = pi^2/(pi^2 + ln(e)^2)) is the one
    evaluated: free of cancellation for any e. e = 1 gives zeta = 0, no
    damping, and t_c = pi sqrt(m_eff/k_n).

    f_n is not clipped at zero: this is what makes the restitution exact,
    since the pair then follows the oscillator above for the whole contact.
    Near its end, while the spheres separate (ddelta/dt < 0), the dashpot
    outweighs the spring and a slightly attractive force (f_n < 0) acts; at
    the last instant of contact f_n tends to eta_n ddelta/dt < 0. Clipping
    f_n at 0 would release the pair early, faster than e u. The friction of
    pairForces.H acts only while f_n > 0, so none acts in that phase.

    springDashpotNormalForce() is exactly antisymmetric, bit for bit:
    swapping i and j (r_j - r_i -> -(r_j - r_i), v_j - v_i -> -(v_j - v_i),
    n -> -n, R_i <-> R_j, m_i <-> m_j) gives the same f_n, hence the force
    on j is exactly the negative of the force on i. Coincident centres
    (d = 0) give the finite f_n = k_n (R_i + R_j) with unitNormal() the zero
    vector, so the force -f_n n is zero, never a NaN. Resolve the contact in
    time: a step of a small fraction of t_c.

Usage
    \verbatim
    const emp::SpringDashpotCoeffs coeffs{kn, e};
    const Eigen::Vector3d rij = rj - ri, vij = vj - vi;
    const double d = rij.norm();
    const Eigen::Vector3d n = emp::unitNormal(rij, d);
    const double fn = emp::springDashpotNormalForce
    (
        rij, vij, d, n, Ri, Rj, mi, mj, coeffs
    );
    const Eigen::Vector3d Fi = -fn*n;    // on j: +fn*n

    const double tc = emp::springDashpotContactDuration
    (
        kn, e, emp::effectiveMass(mi, mj)
    );
    \endverbatim

Reference
    P. A. Cundall, O. D. L. Strack, A discrete numerical model for granular
    assemblies, Geotechnique 29 (1979) 47-65.

\*---------------------------------------------------------------------------*/

#ifndef emp_springDashpotContact_H
#define emp_springDashpotContact_H

#include "contactForce.H"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace emp
{

//- Coefficients of the linear spring-dashpot law
struct SpringDashpotCoeffs
{
    //- Normal spring stiffness k_n [N/m]
    double kn;

    //- Normal coefficient of restitution e in (0, 1] [-]
    double e;
};


//- Damping ratio zeta = -ln(e)/sqrt(pi^2 + ln(e)^2) of the restitution
//  coefficient e; exactly +0 for e = 1. Throws std::invalid_argument for e
//  outside (0, 1] (e = 0 would need infinite damping, e > 1 negative)
inline double springDashpotDampingRatio(const double e)
{
    if (!(e > 0 && e <= 1))
    {
        std::ostringstream msg;
        msg << "Spring-dashpot contact: restitution coefficient e = " << e
            << " is not in (0, 1]";
        throw std::invalid_argument(msg.str());
    }

    // |ln e| = -ln e on (0, 1]; std::abs makes e = 1 a +0, not a -0
    const double lnE = std::log(e);

    return std::abs(lnE)/std::sqrt(M_PI*M_PI + lnE*lnE);
}


//- Effective (reduced) mass m_eff = m_i m_j/(m_i + m_j); bit-for-bit
//  symmetric in i and j, since * and + commute in floating point
inline double effectiveMass(const double mi, const double mj)
{
    return mi*mj/(mi + mj);
}


//- Normal damping eta_n = 2 zeta sqrt(m_eff k_n) [kg/s] for the stiffness
//  kn, restitution coefficient e and effective mass meff
inline double springDashpotDamping
(
    const double kn,
    const double e,
    const double meff
)
{
    return 2*springDashpotDampingRatio(e)*std::sqrt(meff*kn);
}


//- Contact duration t_c = pi/sqrt(k_n/m_eff - (eta_n/(2 m_eff))^2) [s],
//  evaluated as sqrt((pi^2 + ln(e)^2) m_eff/k_n); throws as
//  springDashpotDampingRatio() for e outside (0, 1]
inline double springDashpotContactDuration
(
    const double kn,
    const double e,
    const double meff
)
{
    springDashpotDampingRatio(e);

    const double lnE = std::log(e);

    return std::sqrt((M_PI*M_PI + lnE*lnE)*meff/kn);
}


//- f_n = k_n delta + eta_n ddelta/dt for the overlap delta, its rate
//  ddelta/dt and the effective mass meff, zero unless delta > 0; shared
//  by the pair (springDashpotNormalForce) and the wall (meff = m_i, the
//  wall's mass infinite: wallContact.H). Throws as springDashpotDamping()
//  in contact if c.e is outside (0, 1]
inline double springDashpotForce
(
    const double delta,
    const double approachRate,
    const double meff,
    const SpringDashpotCoeffs& c
)
{
    if (delta <= 0)
    {
        return 0;
    }

    return c.kn*delta + springDashpotDamping(c.kn, c.e, meff)*approachRate;
}


//- Magnitude f_n of the spring-dashpot normal force on the pair i, j,
//  repulsive positive, zero unless delta = R_i + R_j - d > 0; the force on
//  i is -f_n n. rij = r_j - r_i (not read: the law needs only d and n
//  taken from it), vij = v_j - v_i, d = |rij|, n = unitNormal(rij, d).
//  Throws std::invalid_argument in contact if c.e is outside (0, 1]
inline double springDashpotNormalForce
(
    const Eigen::Vector3d& /*rij*/,
    const Eigen::Vector3d& vij,
    const double d,
    const Eigen::Vector3d& n,
    const double Ri,
    const double Rj,
    const double mi,
    const double mj,
    const SpringDashpotCoeffs& c
)
{
    return springDashpotForce
    (
        Ri + Rj - d, -vij.dot(n), effectiveMass(mi, mj), c
    );
}

} // End namespace emp

#endif

// ************************************************************************* //
