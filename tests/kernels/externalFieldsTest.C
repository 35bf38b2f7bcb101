/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Tests of the values of the analytic fields of externalFields.H. Their
    gradients of B.B are tested in magnetizationForceTest.C.

\*---------------------------------------------------------------------------*/

#include "externalFields.H"

#include <gtest/gtest.h>

using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace
{

//- Central-difference Jacobian J_ij = dB_i/dx_j of a field at x
template<class Field>
Matrix3d jacobian(const Field& field, const Vector3d& x, const double h)
{
    Matrix3d J;
    for (int j = 0; j < 3; ++j)
    {
        const Vector3d dx(h*Vector3d::Unit(j));
        J.col(j) = (field.value(x + dx) - field.value(x - dx))/(2*h);
    }
    return J;
}

} // End anonymous namespace


// A uniform field is the same everywhere and has no gradient of B.B.
TEST(externalFields, uniformField)
{
    const Vector3d B0(0.1, -2, 3);
    const emp::UniformField field(B0);

    // Tolerance 0: the value is returned as stored.
    EXPECT_EQ(field.value(Vector3d(5, 6, -7)), B0);
    EXPECT_EQ(field.gradMagSqr(Vector3d(5, 6, -7)), Vector3d::Zero());
}


// B(x) = B0 + G (x - x0): B0 at x0, and its Jacobian is G everywhere.
TEST(externalFields, linearGradientField)
{
    const Vector3d B0(1, 2, 3);
    const Vector3d x0(0.5, 0, -0.5);
    Matrix3d G;
    G << 1, 2, 0,
         0, -1, 4,
         3, 0, 0.5;
    const emp::LinearGradientField field(B0, x0, G);

    // Tolerance 0: G (x0 - x0) = 0 exactly.
    EXPECT_EQ(field.value(x0), B0);

    // Tolerance: a linear field has no truncation error in central
    // differences; round-off eps |B|/h ~ 1e-16*10/1e-3 = 1e-12.
    EXPECT_LT((jacobian(field, Vector3d(2, -1, 3), 1e-3) - G).norm(), 1e-11);
}


// A dipole m = m e3 at the origin: B = k 2 m/r^3 e3 on its axis and
// B = -k m/r^3 e3 in its equatorial plane, k = mu0/(4 pi) = 1e-7.
TEST(externalFields, dipoleOnAxisAndEquator)
{
    const double m = 2.5;
    const double r = 0.2;
    const emp::DipoleField field(Vector3d(0, 0, m), Vector3d::Zero());
    const double k = 1e-7;

    // Tolerance: round-off of a few operations, 1e-14 relative; k is
    // mu0/(4 pi) up to one rounding of 4 pi 1e-7/(4 pi).
    const double Baxis = 2*k*m/(r*r*r);
    EXPECT_LT((field.value(Vector3d(0, 0, r)) - Baxis*Vector3d::UnitZ())
        .norm(), 1e-14*Baxis);
    EXPECT_LT((field.value(Vector3d(0, 0, -r)) - Baxis*Vector3d::UnitZ())
        .norm(), 1e-14*Baxis);

    const double Beq = -k*m/(r*r*r);
    const Vector3d xEq(r/std::sqrt(2.0), r/std::sqrt(2.0), 0);
    EXPECT_LT((field.value(xEq) - Beq*Vector3d::UnitZ()).norm(),
        1e-14*std::abs(Beq));
}


// Away from the dipole, B is a vacuum magnetostatic field: divergence- and
// curl-free. The Jacobian is symmetric with zero trace.
TEST(externalFields, dipoleIsDivergenceAndCurlFree)
{
    const emp::DipoleField field(Vector3d(0.3, -1, 2), Vector3d(1, 1, 1));
    const Vector3d x(1.3, 0.6, 1.2);
    const double r = (x - Vector3d(1, 1, 1)).norm();

    // Step h = 1e-5 r: truncation ~ (h/r)^2 |J| ~ 1e-10 |J|, round-off
    // ~ eps |B|/h ~ 1e-11 |J|: tolerance 1e-8 of |J|.
    const Matrix3d J = jacobian(field, x, 1e-5*r);
    const double tol = 1e-8*J.norm();

    EXPECT_LT(std::abs(J.trace()), tol);
    EXPECT_LT((J - J.transpose()).norm(), tol);
}


// ************************************************************************* //
