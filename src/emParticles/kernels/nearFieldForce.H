/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Near-field interaction of two particles at distance d, App. 2:

        F_nf,ij = (alpha1_ij d^-beta1 - alpha2_ij d^-beta2) n_ij   Eq. (11.1)

    on i, n_ij = (r_j - r_i)/d of Eq. (5.4): the first term attracts, the
    second repels. It acts within a cut-off distance and is zero beyond.
    The coefficients share one basis (App. 2),

        alpha_k,ij = a_k s_i s_j,    s_i = b_i c_i,

    b_i the particle's mass m_i, cross-section pi R_i^2 (the paper's "surface
    area"; the constant factor 4 of 4 pi R^2 goes into a_k), volume
    4/3 pi R_i^3 or charge Q_i, c_i = +-1 a per-species sign; w_ij = s_i s_j
    is the pair's weight. The two terms balance at

        d* = (a2/a1)^(1/(beta2 - beta1)),

    independent of w_ij: a stable equilibrium for w_ij > 0, a1, a2 > 0 and
    beta2 > beta1. For coincident centres (d = 0) the force is zero.

Usage
    \verbatim
    const emp::NearFieldCoeffs coeffs{a1, beta1, a2, beta2, cutoff};
    const double si = emp::nearFieldStrength
    (
        emp::NearFieldBasis::charge, Ri, mi, Qi, ci
    );
    const Eigen::Vector3d Fi = emp::nearFieldForce(n, d, si*sj, coeffs);
    \endverbatim

Reference
    T. I. Zohdi, Embedded electromagnetically sensitive particle motion in
    functionalized fluids, Comp. Part. Mech. 1 (2014) 27-45.

\*---------------------------------------------------------------------------*/

#ifndef emp_nearFieldForce_H
#define emp_nearFieldForce_H

#include "powerOf.H"
#include <Eigen/Dense>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace emp
{

//- The per-particle quantity the coefficients of Eq. (11.1) scale with
enum class NearFieldBasis
{
    mass,
    area,
    volume,
    charge
};


//- The near-field basis of the given name; throws std::invalid_argument
//  listing the valid names for an unknown one
inline NearFieldBasis nearFieldBasis(const std::string& name)
{
    static const std::pair<const char*, NearFieldBasis> bases[] =
    {
        {"mass", NearFieldBasis::mass},
        {"area", NearFieldBasis::area},
        {"volume", NearFieldBasis::volume},
        {"charge", NearFieldBasis::charge}
    };

    std::string valid;
    for (const auto& basis : bases)
    {
        if (name == basis.first)
        {
            return basis.second;
        }
        valid += std::string(" ") + basis.first;
    }

    throw std::invalid_argument
    (
        "Unknown near-field basis '" + name + "'; valid bases:" + valid
    );
}


//- Coefficients of Eq. (11.1)
struct NearFieldCoeffs
{
    //- Attraction coefficient a1 (alpha1_ij = a1 w_ij)
    double a1;

    //- Attraction exponent beta1
    double beta1;

    //- Repulsion coefficient a2 (alpha2_ij = a2 w_ij)
    double a2;

    //- Repulsion exponent beta2
    double beta2;

    //- Cut-off distance [m]: no force for d >= cutoff
    double cutoff;
};


//- Strength s_i = b_i c_i of a particle of radius R, mass m, charge Q and
//  species sign c = +-1 in the given basis (App. 2)
inline double nearFieldStrength
(
    const NearFieldBasis basis,
    const double R,
    const double m,
    const double Q,
    const double c
)
{
    switch (basis)
    {
        case NearFieldBasis::mass: return m*c;
        case NearFieldBasis::area: return M_PI*R*R*c;
        case NearFieldBasis::volume: return 4.0/3.0*M_PI*R*R*R*c;
        case NearFieldBasis::charge: return Q*c;
    }

    return 0;
}


//- Signed magnitude of Eq. (11.1) at distance d for the pair weight wij:
//  positive attracts; zero for d >= cutoff and for d = 0
inline double nearFieldMagnitude
(
    const double d,
    const double wij,
    const NearFieldCoeffs& coeffs
)
{
    if (d >= coeffs.cutoff || d == 0)
    {
        return 0;
    }

    // A term of coefficient 0 (no repulsion, as in the paper's RVE) is
    // not evaluated: the same value
    const double attraction = coeffs.a1*powerOf(d, -coeffs.beta1);
    return
        coeffs.a2 == 0
      ? wij*attraction
      : wij*(attraction - coeffs.a2*powerOf(d, -coeffs.beta2));
}


//- Near-field force on i, Eq. (11.1), for the unit normal n = n_ij and
//  distance d
inline Eigen::Vector3d nearFieldForce
(
    const Eigen::Vector3d& n,
    const double d,
    const double wij,
    const NearFieldCoeffs& coeffs
)
{
    return nearFieldMagnitude(d, wij, coeffs)*n;
}


//- Distance d* = (a2/a1)^(1/(beta2 - beta1)) where the two terms of
//  Eq. (11.1) balance; throws std::domain_error when there is none
inline double equilibriumDistance(const NearFieldCoeffs& coeffs)
{
    const double ratio = coeffs.a2/coeffs.a1;

    if (!(ratio > 0) || coeffs.beta2 == coeffs.beta1)
    {
        std::ostringstream msg;
        msg << "Near-field terms never balance: need a2/a1 > 0 and "
            << "beta2 != beta1, have a1 = " << coeffs.a1
            << ", a2 = " << coeffs.a2 << ", beta1 = " << coeffs.beta1
            << ", beta2 = " << coeffs.beta2;
        throw std::domain_error(msg.str());
    }

    return std::pow(ratio, 1/(coeffs.beta2 - coeffs.beta1));
}

} // End namespace emp

#endif

// ************************************************************************* //
