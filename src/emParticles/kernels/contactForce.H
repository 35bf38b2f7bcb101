/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Normal contact between two spheres i and j, centres r_i, r_j, radii
    R_i, R_j, distance d = |r_j - r_i|. The functions return magnitudes
    fn >= 0 of a repulsion; the force on i is -fn n_ij, on j +fn n_ij.

        n_ij = (r_j - r_i)/d                                Eq. (5.4)

    Overlap law (the paper's own), in contact when d < R_i + R_j:

        delta_ij = (d - (R_i + R_j))/(R_i + R_j)            Eq. (5.3)
        F_con,ij = -K_p |delta_ij|^p_p A_ij n_ij            Eq. (5.2)
        A_ij = pi (R_i^2 - L_i^2)                           Eq. (10.5)
        L_i = (d - (R_j^2 - R_i^2)/d)/2                     Eq. (10.6)

    A_ij is the area of the circle where the two sphere surfaces cross,
    L_i the distance from r_i to its plane. It is evaluated in the equal,
    factored form (Heron's formula for the circle's radius)

        A_ij = pi (R_i + R_j - d)(R_i + R_j + d) (d + e)/(2d) (d - e)/(2d),

    e = R_i - R_j: exactly symmetric in i and j, and free of the
    cancellation R_i^2 - L_i^2 suffers at small overlaps. The circle exists
    for |R_i - R_j| < d < R_i + R_j. Closer, one sphere lies inside the
    other: no circle, A_ij = 0 and so no overlap force. This covers
    coincident centres (d = 0, also when |r_j - r_i| < 1e-154 is so small
    that Eigen's norm() underflows to 0), where n_ij is undefined too: the
    force is zero there, never a NaN. Overlaps that deep mean a time step
    far too large for K_p.

    Hertz law, the paper's alternative (10.7), delta = R_i + R_j - d > 0:

        F = 4/3 sqrt(R*) E* delta^(3/2)                     Eq. (10.7)
        1/R* = 1/R_i + 1/R_j
        1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j

    finite at d = 0, where unitNormal() gives the zero vector.

Usage
    \verbatim
    const double d = rij.norm();                   // rij = r_j - r_i
    const double fn = emp::overlapContactForce(d, Ri, Rj, {Kp, pp});
    const Eigen::Vector3d Fi = -fn*emp::unitNormal(rij, d);
    \endverbatim

Reference
    T. I. Zohdi, Embedded electromagnetically sensitive particle motion in
    functionalized fluids, Comp. Part. Mech. 1 (2014) 27-45.

\*---------------------------------------------------------------------------*/

#ifndef emp_contactForce_H
#define emp_contactForce_H

#include "powerOf.H"
#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace emp
{

//- Which normal contact law
enum class ContactModel
{
    none,
    overlap,
    Hertz
};


//- The contact model of the given name; throws std::invalid_argument
//  listing the valid names for an unknown one
inline ContactModel contactModel(const std::string& name)
{
    static const std::pair<const char*, ContactModel> models[] =
    {
        {"none", ContactModel::none},
        {"overlap", ContactModel::overlap},
        {"Hertz", ContactModel::Hertz}
    };

    std::string valid;
    for (const auto& model : models)
    {
        if (name == model.first)
        {
            return model.second;
        }
        valid += std::string(" ") + model.first;
    }

    throw std::invalid_argument
    (
        "Unknown contact model '" + name + "'; valid contact models:" + valid
    );
}


//- The name of a contact model, as contactModel() reads it
inline const char* contactModelName(const ContactModel model)
{
    switch (model)
    {
        case ContactModel::overlap: return "overlap";
        case ContactModel::Hertz: return "Hertz";
        default: return "none";
    }
}


//- Coefficients of the overlap law, Eq. (5.2)
struct OverlapContactCoeffs
{
    //- Contact compliance K_p [N/m^2]
    double Kp;

    //- Exponent p_p [-]
    double pp;
};


//- Coefficient of the Hertz law, Eq. (10.7)
struct HertzContactCoeffs
{
    //- Effective modulus E* [Pa], see effectiveModulus()
    double Estar;
};


//- Unit normal from i to j, Eq. (5.4), of rij = r_j - r_i with d = |rij|;
//  the zero vector for coincident centres (d = 0)
inline Eigen::Vector3d unitNormal(const Eigen::Vector3d& rij, const double d)
{
    return d > 0 ? Eigen::Vector3d(rij/d) : Eigen::Vector3d::Zero();
}


//- Normalized separation delta_ij, Eq. (5.3): negative in contact
inline double normalizedSeparation
(
    const double d,
    const double Ri,
    const double Rj
)
{
    return (d - (Ri + Rj))/(Ri + Rj);
}


//- Contact area A_ij, Eqs. (10.5)-(10.6), in the factored form above;
//  zero where the sphere surfaces do not cross (d >= R_i + R_j or
//  d <= |R_i - R_j|)
inline double contactArea(const double d, const double Ri, const double Rj)
{
    if (d >= Ri + Rj || d <= std::abs(Ri - Rj))
    {
        return 0;
    }

    const double s = Ri + Rj;
    const double e = Ri - Rj;

    return M_PI*((s - d)*(s + d))*(((d + e)/(2*d))*((d - e)/(2*d)));
}


//- Magnitude of the overlap contact force, Eq. (5.2)
inline double overlapContactForce
(
    const double d,
    const double Ri,
    const double Rj,
    const OverlapContactCoeffs& coeffs
)
{
    const double A = contactArea(d, Ri, Rj);

    if (A == 0)
    {
        return 0;
    }

    const double delta = normalizedSeparation(d, Ri, Rj);

    return coeffs.Kp*powerOf(std::abs(delta), coeffs.pp)*A;
}


//- Effective radius R* of Eq. (10.7)
inline double effectiveRadius(const double Ri, const double Rj)
{
    return Ri*Rj/(Ri + Rj);
}


//- Effective modulus E* of Eq. (10.7) from the Young's moduli and
//  Poisson ratios of the two materials
inline double effectiveModulus
(
    const double Ei,
    const double nui,
    const double Ej,
    const double nuj
)
{
    return 1/((1 - nui*nui)/Ei + (1 - nuj*nuj)/Ej);
}


//- Hertz's force 4/3 sqrt(R*) E* delta^(3/2) of Eq. (10.7) for the overlap
//  delta and effective radius R*; zero unless delta > 0. Shared by the
//  pair (hertzContactForce) and the wall (R* = R_i, wallContact.H)
inline double hertzNormalForce
(
    const double delta,
    const double Rstar,
    const HertzContactCoeffs& coeffs
)
{
    if (delta <= 0)
    {
        return 0;
    }

    return 4.0/3.0*std::sqrt(Rstar)*coeffs.Estar*delta*std::sqrt(delta);
}


//- Magnitude of the Hertz contact force, Eq. (10.7)
inline double hertzContactForce
(
    const double d,
    const double Ri,
    const double Rj,
    const HertzContactCoeffs& coeffs
)
{
    return hertzNormalForce(Ri + Rj - d, effectiveRadius(Ri, Rj), coeffs);
}

} // End namespace emp

#endif

// ************************************************************************* //
