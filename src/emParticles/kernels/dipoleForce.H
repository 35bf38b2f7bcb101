/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Field-induced dipoles and the force between two of them (doc/physics.md
    Sec. "Induced dipole interactions").

    Induced moment of a sphere of radius R in the applied field F of the
    fluid (E [V/m] or B [T]), a point dipole at its centre:

        mu = 4 pi beta R^3 F/k

        electric: p = 4 pi eps0 epsF beta_e R^3 E, k = 1/(eps0 epsF),
                  beta_e = (epsP - epsF)/(epsP + 2 epsF)
        magnetic: m = 4 pi beta_m R^3 H = 4 pi beta_m R^3 B/muF, k = muF,
                  beta_m = (muP - muF)/(muP + 2 muF)

    beta the Clausius-Mossotti contrast, in (-1/2, 1) for any positive
    material constants; k the coupling of the fluid.

    Two point dipoles mu_i, mu_j at r_ij = r_j - r_i, d = |r_ij|,
    n = r_ij/d, a = mu_i.n, b = mu_j.n, c = mu_i.mu_j: the energy

        U = k/(4 pi) (c - 3 a b) s(d)

    with s(d) = 1/d^3 exactly (Jackson Eq. (5.73)), and the force on j,
    -grad_rij U,

        F_j = k/(4 pi) [ -(c - 3 a b) s'(d) n
                        + 3 s(d)/d (b mu_i + a mu_j - 2 a b n) ],

    F_i = -F_j. With s = 1/d^3 this is the exact point-dipole force
    3k/(4 pi d^4) [a mu_j + b mu_i + c n - 5 a b n]: head to tail
    (mu || n, |mu| = m) -3 k m^2/(2 pi d^4) n on j (attraction), side by
    side (mu perpendicular to n) +3 k m^2/(4 pi d^4) n (repulsion), no
    radial part at the magic angle cos^2 theta = 1/3.

    Cut-off rc: the shifted-force form (Allen & Tildesley Sec. 5.2.3, per
    orientation) of the radial function,

        s(d) = 1/d^3 - 1/rc^3 + 3 (d - rc)/rc^4,  d < rc;  0 beyond,

    which vanishes with its slope at rc: the energy and every component of
    the force (radial and angular) go to zero continuously at the cut-off.
    The force stays the exact gradient of U, so a cloud of fixed moments
    conserves the energy with this U (not with the unshifted one: U differs
    from it by k/(4 pi) (c - 3 a b) (1/rc^3 - 3 (d - rc)/rc^4) inside rc).
    The price is a force weaker than the exact one inside rc: with
    x = d/rc, the s' terms (the whole force of head-to-tail and side-by-side
    pairs) are 1 - x^4 of the exact (94 % at x = 1/2, 99.6 % at x = 1/4),
    the s/d terms 1 - 4 x^3 + 3 x^4 (69 % at x = 1/2, 95 % at x = 1/4).
    rc = infinity gives the exact form.

    Coincident centres (d = 0) give a zero force.

Usage
    \verbatim
    const double k = emp::magneticCoupling(muRF);
    const Eigen::Vector3d mi = emp::inducedMoment(betaM, Ri, Bi, k);
    const Eigen::Vector3d Fi =
        emp::dipoleForce(n, d, mi, mj, {k, rc});
    \endverbatim

Reference
    J. D. Jackson, Classical Electrodynamics, 3rd ed., Wiley 1999,
    Eqs. (4.56), (5.73) and Sec. 4.4 (Clausius-Mossotti).
    M. P. Allen, D. J. Tildesley, Computer Simulation of Liquids, 2nd ed.,
    Oxford 2017, Sec. 5.2.3 (shifted force).
    T. C. Halsey, Electrorheological fluids, Science 258 (1992) 761-766.

\*---------------------------------------------------------------------------*/

#ifndef emp_dipoleForce_H
#define emp_dipoleForce_H

#include "externalFields.H"
#include <Eigen/Dense>
#include <cmath>
#include <limits>

namespace emp
{

//- Vacuum permittivity eps0 = 1/(mu0 c^2) [F/m] (c = 299792458 m/s)
constexpr double vacuumPermittivity =
    1.0/(vacuumPermeability*299792458.0*299792458.0);


//- The Clausius-Mossotti contrast (particle - fluid)/(particle + 2 fluid)
//  of two material constants (permittivities or permeabilities)
inline double contrastFactor(const double particle, const double fluid)
{
    return (particle - fluid)/(particle + 2*fluid);
}


//- Coupling k of a fluid of relative permeability muRF: muF = mu0 muRF
inline double magneticCoupling(const double muRF)
{
    return vacuumPermeability*muRF;
}


//- Coupling k of a fluid of relative permittivity epsRF: 1/(eps0 epsRF)
inline double electricCoupling(const double epsRF)
{
    return 1/(vacuumPermittivity*epsRF);
}


//- Induced moment 4 pi beta R^3 F/k of a sphere of radius R and contrast
//  beta in the applied field F, fluid coupling k
inline Eigen::Vector3d inducedMoment
(
    const double beta,
    const double R,
    const Eigen::Vector3d& F,
    const double k
)
{
    return (4*M_PI*beta*R*R*R/k)*F;
}


//- The magnetization constant gamma of Eq. (3.15) that gives a sphere of
//  radius R and contrast betaM, in a fluid of coupling k = muF, the force
//  of its induced moment: F = (m.grad) B = (2 pi betaM R^3/muF) grad(B.B)
//  = -gamma grad(B.B), so gamma = -2 pi betaM R^3/muF
inline double magnetizationConstant
(
    const double betaM,
    const double R,
    const double k
)
{
    return -2*M_PI*betaM*R*R*R/k;
}


//- Coupling and cut-off of the dipole force
struct DipoleCoeffs
{
    //- Coupling k of the fluid (muF, or 1/(eps0 epsF))
    double k;

    //- Cut-off distance [m]; infinity: the exact force
    double rc;
};


//- The shifted-force radial function s(d) and its derivative s'(d), for
//  0 < d < rc, from id = 1/d (one division per pair: the caller's)
inline void dipoleRadial
(
    const double d,
    const double id,
    const double rc,
    double& s,
    double& ds
)
{
    const double id2 = id*id;
    s = id2*id;
    ds = -3*id2*id2;
    if (rc < std::numeric_limits<double>::infinity())
    {
        const double irc = 1/rc;
        const double irc3 = irc*irc*irc;
        s += -irc3 + 3*(d - rc)*irc3*irc;
        ds += 3*irc3*irc;
    }
}


//- Force on i of the dipole pair (mu_i at r_i, mu_j at r_j): n = r_ij/d,
//  d = |r_j - r_i|; zero for d = 0 and d >= rc
inline Eigen::Vector3d dipoleForce
(
    const Eigen::Vector3d& n,
    const double d,
    const Eigen::Vector3d& mui,
    const Eigen::Vector3d& muj,
    const DipoleCoeffs& coeffs
)
{
    if (d == 0 || d >= coeffs.rc)
    {
        return Eigen::Vector3d::Zero();
    }
    const double id = 1/d;
    double s, ds;
    dipoleRadial(d, id, coeffs.rc, s, ds);
    const double a = mui.dot(n);
    const double b = muj.dot(n);
    const double ab = a*b;
    const double c = mui.dot(muj);
    const double f = coeffs.k/(4*M_PI);

    // -F_j. Swapping i and j maps a -> -b, b -> -a, n -> -n: ab and c are
    // unchanged bit for bit (a product commutes exactly), every vector term
    // changes sign, so the force on j computed as the pair (j, i) is the
    // negative of this bit for bit
    return f*((c - 3*ab)*ds*n - (3*s*id)*(b*mui + a*muj - 2*ab*n));
}


//- Energy of the dipole pair, the potential of dipoleForce()
inline double dipoleEnergy
(
    const Eigen::Vector3d& n,
    const double d,
    const Eigen::Vector3d& mui,
    const Eigen::Vector3d& muj,
    const DipoleCoeffs& coeffs
)
{
    if (d == 0 || d >= coeffs.rc)
    {
        return 0;
    }
    double s, ds;
    dipoleRadial(d, 1/d, coeffs.rc, s, ds);
    return coeffs.k/(4*M_PI)*(mui.dot(muj) - 3*mui.dot(n)*muj.dot(n))*s;
}


//- Force (mu.grad) B on a point dipole mu in a field of Jacobian G,
//  G_ij = dB_i/dx_j
inline Eigen::Vector3d dipoleFieldForce
(
    const Eigen::Vector3d& mu,
    const Eigen::Matrix3d& G
)
{
    return G*mu;
}

} // End namespace emp

#endif

// ************************************************************************* //
