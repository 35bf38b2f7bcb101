/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    The force one particle pair exerts on particle i (Sec. 5, App. 2):

        F_ij = F_con,ij + F_fric,ij + F_nf,ij

    normal contact (overlap law Eq. (5.2) or Hertz Eq. (10.7), or none),
    stick/slip friction Eqs. (5.5)-(5.8) (optional, acting only while the
    normal contact force is positive) and the near-field force Eq. (11.1)
    (optional). pairForce() is exactly antisymmetric, bit for bit:
    swapping i and j (rij -> -rij, vij -> -vij, Ri <-> Rj) negates every
    term. A loop that computes it once per pair and adds +F to i and -F
    to j obeys F_ji = -F_ij by construction (see neighbourSearch.H).

    Coincident centres (d = 0) give a zero force, see contactForce.H.

Usage
    \verbatim
    emp::PairForceCoeffs coeffs;
    coeffs.contactModel = emp::ContactModel::overlap;
    coeffs.overlap = {Kp, pp};
    coeffs.withFriction = true;
    coeffs.friction = {Kf, muS, muD, dt};
    coeffs.withNearField = false;

    const double range = emp::interactionRange(Rmax, coeffs);
    const Eigen::Vector3d Fi =
        emp::pairForce(xj - xi, vj - vi, Ri, Rj, si*sj, coeffs);
    \endverbatim

Reference
    T. I. Zohdi, Embedded electromagnetically sensitive particle motion in
    functionalized fluids, Comp. Part. Mech. 1 (2014) 27-45.

\*---------------------------------------------------------------------------*/

#ifndef emp_pairForces_H
#define emp_pairForces_H

#include "contactForce.H"
#include "frictionForce.H"
#include "nearFieldForce.H"

#include <Eigen/Dense>
#include <algorithm>
#include <vector>

namespace emp
{

//- Which pair physics is on, and its coefficients; the coefficients of a
//  disabled part are not read
struct PairForceCoeffs
{
    //- Normal contact law
    ContactModel contactModel;

    //- Coefficients of the overlap law, read if contactModel is overlap
    OverlapContactCoeffs overlap;

    //- Coefficient of the Hertz law, read if contactModel is Hertz
    HertzContactCoeffs hertz;

    //- Stick/slip friction on contact
    bool withFriction;

    //- Coefficients of the friction law, read if withFriction
    FrictionCoeffs friction;

    //- Near-field force
    bool withNearField;

    //- Coefficients of the near-field force, read if withNearField
    NearFieldCoeffs nearField;
};


//- One pair i, j as a pair law sees it (the force it returns acts on i)
struct PairInput
{
    //- r_j - r_i and its length
    Eigen::Vector3d rij;
    double d;

    //- unitNormal(rij, d)
    Eigen::Vector3d n;

    //- v_j - v_i
    Eigen::Vector3d vij;

    //- Radii and masses
    double Ri, Rj, mi, mj;

    //- Near-field weight s_i s_j
    double wij;

    //- The particles' persistent ids (laws with a contact history key it
    //  by them)
    long idi, idj;

    //- The particles' induced dipole moments (laws that read them:
    //  dipole; nullptr for the others)
    const Eigen::Vector3d* mui;
    const Eigen::Vector3d* muj;
};


//- What the laws of one pair accumulate, in the order they are listed:
//  the force on i, and the magnitude of the normal contact force (set by
//  the contact law, read by friction)
struct PairResult
{
    Eigen::Vector3d F;
    double fn;
};


//- Magnitude of the normal contact force of the selected law
inline double normalContactForce
(
    const double d,
    const double Ri,
    const double Rj,
    const PairForceCoeffs& coeffs
)
{
    switch (coeffs.contactModel)
    {
        case ContactModel::overlap:
            return overlapContactForce(d, Ri, Rj, coeffs.overlap);
        case ContactModel::Hertz:
            return hertzContactForce(d, Ri, Rj, coeffs.hertz);
        case ContactModel::none:
            return 0;
    }

    return 0;
}


//- Distance beyond which pairForce() is zero for particles of radius at
//  most Rmax: the neighbour search's interaction range
inline double interactionRange
(
    const double Rmax,
    const PairForceCoeffs& coeffs
)
{
    const double contact =
        coeffs.contactModel == ContactModel::none ? 0 : 2*Rmax;

    return coeffs.withNearField
      ? std::max(contact, coeffs.nearField.cutoff)
      : contact;
}


//- Force on i of the pair i, j: rij = r_j - r_i, vij = v_j - v_i, radii
//  Ri, Rj, near-field weight wij = s_i s_j (not read without near-field)
inline Eigen::Vector3d pairForce
(
    const Eigen::Vector3d& rij,
    const Eigen::Vector3d& vij,
    const double Ri,
    const double Rj,
    const double wij,
    const PairForceCoeffs& coeffs
)
{
    const double d = rij.norm();
    const Eigen::Vector3d n = unitNormal(rij, d);
    const double fn = normalContactForce(d, Ri, Rj, coeffs);

    Eigen::Vector3d F = -fn*n;

    if (coeffs.withFriction && fn > 0)
    {
        F += frictionForce(vij, n, fn, coeffs.friction);
    }

    if (coeffs.withNearField)
    {
        F += nearFieldForce(n, d, wij, coeffs.nearField);
    }

    return F;
}

//- pairForce() over particle arrays, for the pair loops of neighbourSearch.H:
//  velocity v, radius R and near-field strength s by particle index
struct PairForceOver
{
    const std::vector<Eigen::Vector3d>& v;
    const std::vector<double>& R;
    const std::vector<double>& s;
    const PairForceCoeffs& coeffs;

    Eigen::Vector3d operator()
    (
        const int i,
        const int j,
        const Eigen::Vector3d& rij
    ) const
    {
        return pairForce(rij, v[j] - v[i], R[i], R[j], s[i]*s[j], coeffs);
    }
};

} // End namespace emp

#endif

// ************************************************************************* //
