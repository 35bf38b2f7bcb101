/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Analytic, static vector fields for the applied E and B. Each kind gives
    its value at a point and, analytically, the gradient of its squared
    magnitude, which the magnetization force needs, Eq. (3.15):

        value(x)       F(x)
        gradMagSqr(x)  grad(F.F)(x)

    UniformField
        F = F0,                 grad(F.F) = 0.

    LinearGradientField
        F = F0 + G (x - x0),    grad(F.F) = 2 G^T F(x);
        G is the constant 3x3 gradient, G_ij = dF_i/dx_j.

    DipoleField (point magnetic dipole of moment m at x0; r = x - x0,
    r = |r|, n = r/r, k = mu0/(4 pi))
        B = k (3 (m.n) n - m)/r^3,
        B.B = k^2 (|m|^2 + 3 (m.n)^2)/r^6,
        grad(B.B) = 6 k^2 ((m.n) m - (|m|^2 + 4 (m.n)^2) n)/r^7.
    The last line follows from grad(m.n) = (m - (m.n) n)/r and
    grad(r^-6) = -6 n/r^7. The field is singular at x0: evaluate it
    only at r > 0.

Reference
    T. I. Zohdi, Embedded electromagnetically sensitive particle motion in
    functionalized fluids, Comp. Part. Mech. 1 (2014) 27-45.
    J. D. Jackson, Classical Electrodynamics, 3rd ed., Eq. (5.56) (dipole).

\*---------------------------------------------------------------------------*/

#ifndef emp_externalFields_H
#define emp_externalFields_H

#include <Eigen/Dense>
#include <cmath>

namespace emp
{

//- Vacuum permeability mu0 = 4 pi 1e-7 H/m (the pre-2019 exact SI value;
//  the present SI value differs by 1e-10 relative)
constexpr double vacuumPermeability = 4.0e-7*M_PI;


/*---------------------------------------------------------------------------*\
                        Class UniformField Declaration
\*---------------------------------------------------------------------------*/

class UniformField
{
    //- The field value
    Eigen::Vector3d value_;

public:

    explicit UniformField(const Eigen::Vector3d& value)
    :
        value_(value)
    {}

    Eigen::Vector3d value(const Eigen::Vector3d&) const
    {
        return value_;
    }

    Eigen::Vector3d gradMagSqr(const Eigen::Vector3d&) const
    {
        return Eigen::Vector3d::Zero();
    }
};


/*---------------------------------------------------------------------------*\
                     Class LinearGradientField Declaration
\*---------------------------------------------------------------------------*/

class LinearGradientField
{
    //- Value at the reference point
    Eigen::Vector3d value0_;

    //- Reference point
    Eigen::Vector3d x0_;

    //- Gradient, G_ij = dF_i/dx_j
    Eigen::Matrix3d G_;

public:

    LinearGradientField
    (
        const Eigen::Vector3d& value0,
        const Eigen::Vector3d& x0,
        const Eigen::Matrix3d& G
    )
    :
        value0_(value0),
        x0_(x0),
        G_(G)
    {}

    Eigen::Vector3d value(const Eigen::Vector3d& x) const
    {
        return value0_ + G_*(x - x0_);
    }

    Eigen::Vector3d gradMagSqr(const Eigen::Vector3d& x) const
    {
        return 2.0*G_.transpose()*value(x);
    }
};


/*---------------------------------------------------------------------------*\
                         Class DipoleField Declaration
\*---------------------------------------------------------------------------*/

class DipoleField
{
    //- Magnetic moment m [A m^2]
    Eigen::Vector3d moment_;

    //- Position of the dipole
    Eigen::Vector3d x0_;

    //- k = mu0/(4 pi)
    static double k()
    {
        return vacuumPermeability/(4.0*M_PI);
    }

public:

    DipoleField(const Eigen::Vector3d& moment, const Eigen::Vector3d& x0)
    :
        moment_(moment),
        x0_(x0)
    {}

    Eigen::Vector3d value(const Eigen::Vector3d& x) const
    {
        const Eigen::Vector3d r(x - x0_);
        const double rMag = r.norm();
        const Eigen::Vector3d n(r/rMag);

        return k()*(3.0*moment_.dot(n)*n - moment_)/(rMag*rMag*rMag);
    }

    Eigen::Vector3d gradMagSqr(const Eigen::Vector3d& x) const
    {
        const Eigen::Vector3d r(x - x0_);
        const double rMag = r.norm();
        const Eigen::Vector3d n(r/rMag);
        const double mn = moment_.dot(n);

        return
            6.0*k()*k()
           *(mn*moment_ - (moment_.squaredNorm() + 4.0*mn*mn)*n)
           /std::pow(rMag, 7);
    }
};

} // End namespace emp

#endif

// ************************************************************************* //
