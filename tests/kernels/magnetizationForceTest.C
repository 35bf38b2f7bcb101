/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Tests of magnetizationForce.H, Eq. (3.15), with the analytic gradients
    of B.B of externalFields.H.

\*---------------------------------------------------------------------------*/

#include "externalFields.H"
#include "magnetizationForce.H"

#include <gtest/gtest.h>

using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace
{

//- Central-difference gradient of gamma B.B at x, step h
template<class Field>
Vector3d fdGradient
(
    const Field& field,
    const double gamma,
    const Vector3d& x,
    const double h
)
{
    Vector3d grad;
    for (int j = 0; j < 3; ++j)
    {
        const Vector3d dx(h*Vector3d::Unit(j));
        grad(j) =
            gamma
           *(
                field.value(x + dx).squaredNorm()
              - field.value(x - dx).squaredNorm()
            )/(2*h);
    }
    return grad;
}

} // End anonymous namespace


// In a uniform field B.B is constant: no magnetization force.
TEST(magnetizationForce, zeroInUniformField)
{
    const emp::UniformField field(Vector3d(3, -4, 1000));
    const Vector3d x(0.1, 0.2, 0.3);

    // Tolerance 0: the gradient is exactly zero.
    EXPECT_EQ
    (
        emp::magnetizationForce(2.0, field.gradMagSqr(x)),
        Vector3d::Zero()
    );
}


// The force is minus the gradient of gamma B.B. In a linear-gradient field
// B.B is quadratic in x, so central differences are exact up to round-off.
TEST(magnetizationForce, linearGradientFieldMatchesFiniteDifference)
{
    Matrix3d G;
    G << 0.5, -2, 1,
         3, 0.25, 0,
         -1, 2, 1.5;
    const emp::LinearGradientField field
    (
        Vector3d(1, -1, 2),
        Vector3d(0.2, 0.1, -0.3),
        G
    );
    const double gamma = 0.7;

    for (const Vector3d& x : {Vector3d(0, 0, 0), Vector3d(1.5, -2, 0.5)})
    {
        const Vector3d F =
            emp::magnetizationForce(gamma, field.gradMagSqr(x));
        const Vector3d Ffd = -fdGradient(field, gamma, x, 1e-3);

        // Tolerance: no truncation error for a quadratic; round-off
        // eps gamma B.B/h ~ 1e-16*0.7*100/1e-3 ~ 1e-11, against |F| ~ 10.
        EXPECT_LT((F - Ffd).norm(), 1e-10*F.norm());
    }
}


// Dipole: the force is the analytic gradient of externalFields.H at every
// point and orientation. B.B falls off as r^-6, so on the axis the force
// on gamma > 0 points away from the dipole, towards weaker field.
TEST(magnetizationForce, dipoleFieldMatchesFiniteDifference)
{
    const Vector3d x0(0.1, -0.2, 0.05);
    const emp::DipoleField field(Vector3d(0.4, -1.1, 0.8), x0);
    const double gamma = 3e5;

    const Vector3d points[] =
    {
        x0 + Vector3d(0.03, 0, 0),
        x0 + Vector3d(0, 0.02, -0.05),
        x0 + Vector3d(-0.4, 0.7, 0.3),
        x0 + 0.01*Vector3d(0.4, -1.1, 0.8)
    };

    for (const Vector3d& x : points)
    {
        const double r = (x - x0).norm();
        const Vector3d F =
            emp::magnetizationForce(gamma, field.gradMagSqr(x));
        const Vector3d Ffd = -fdGradient(field, gamma, x, 1e-5*r);

        // Step h = 1e-5 r. Truncation: B.B ~ r^-6, its third derivative
        // ~ 336 r^-9, error h^2/6 336 r^-9 against |grad| ~ 6 r^-7 gives
        // ~ 10 (h/r)^2 = 1e-9 relative; round-off eps r/h = 1e-11.
        // Tolerance 1e-7 relative.
        EXPECT_LT((F - Ffd).norm(), 1e-7*F.norm());
    }

    const Vector3d xAxis(points[3]);
    const Vector3d F =
        emp::magnetizationForce(gamma, field.gradMagSqr(xAxis));

    // Tolerance: F is parallel to xAxis - x0 up to round-off, 1e-14.
    EXPECT_NEAR
    (
        F.normalized().dot((xAxis - x0).normalized()),
        1.0,
        1e-14
    );
}


// ************************************************************************* //
