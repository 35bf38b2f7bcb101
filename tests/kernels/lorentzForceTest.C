/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Tests of lorentzForce.H, Eq. (2.1).

\*---------------------------------------------------------------------------*/

#include "lorentzForce.H"

#include <gtest/gtest.h>

using Eigen::Vector3d;

// A hand-built case: Q = 2, E = e1, v = e2, B = 3 e3, so v x B = 3 e1 and
// F = 2 (1 + 3) e1 = 8 e1. All inputs are small integers: exact in floating
// point, so the comparison is exact.
TEST(lorentzForce, handComputedValue)
{
    const Vector3d E(1, 0, 0);
    const Vector3d v(0, 1, 0);
    const Vector3d B(0, 0, 3);

    // Tolerance 0: see above.
    EXPECT_EQ(emp::lorentzForce(2, E, v, B), Vector3d(8, 0, 0));
}


// A charge at rest feels Q E only; the magnetic field does nothing to it.
TEST(lorentzForce, chargeAtRestFeelsOnlyE)
{
    const Vector3d E(0.3, -1.2, 4.5);

    // Tolerance 0: v x B is exactly zero for v = 0.
    EXPECT_EQ
    (
        emp::lorentzForce(-1.5, E, Vector3d::Zero(), Vector3d(7, 8, 9)),
        -1.5*E
    );
}


// The magnetic force Q v x B does no work: F.v = Q E.v for any v and B.
TEST(lorentzForce, magneticForceDoesNoWork)
{
    const double Q = 1.7;
    const Vector3d E(0.2, 0.5, -0.1);
    const Vector3d v(3.1, -2.2, 0.7);
    const Vector3d B(-40, 25, 90);

    const double power = emp::lorentzForce(Q, E, v, B).dot(v);

    // Tolerance: round-off of the dot product of terms of size
    // |Q| |v|^2 |B| ~ 1.7e3, a few ulps: 1e-15 relative of that.
    EXPECT_NEAR(power, Q*E.dot(v), 1e-15*Q*v.squaredNorm()*B.norm());
}


// omega = Q |B|/m, signed with Q.
TEST(lorentzForce, cyclotronFrequency)
{
    // Tolerance 0: 2*3/4 = 1.5 is exact in floating point.
    EXPECT_EQ(emp::cyclotronFrequency(2, 3, 4), 1.5);
    EXPECT_EQ(emp::cyclotronFrequency(-2, 3, 4), -1.5);
}


// ************************************************************************* //
