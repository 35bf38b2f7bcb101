/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Tests of frictionForce.H: regularized stick/slip, Eqs. (5.5)-(5.8).

\*---------------------------------------------------------------------------*/

#include "frictionForce.H"

#include <gtest/gtest.h>
#include <cmath>
#include <limits>
#include <random>

namespace
{

const double eps = std::numeric_limits<double>::epsilon();

// K_f = 10, mu_s = 0.3, mu_d = 0.2, dt = 1e-3; with |F_con| = 2 the stick
// threshold of Eq. (5.5) is |v_t| = mu_s |F_con|/(K_f dt) = 60.
const emp::FrictionCoeffs coeffs{10, 0.3, 0.2, 1e-3};
const double fn = 2;
const Eigen::Vector3d n(0, 0, 1);


// Just below the threshold (|v_t| = 60 (1 - 1e-9)) the pair sticks:
// F = K_f v_t dt, of magnitude just under mu_s |F_con| = 0.6. Just above
// (60 (1 + 1e-9)) it slides: F = mu_d |F_con| v_t/|v_t|, magnitude 0.4.
// The normal component 5 of v_j - v_i plays no part. Tolerance 4 eps
// relative: two or three roundings.
TEST(frictionForce, switchesFromStickToSlipExactlyAtEquation5_5)
{
    const double below = 60*(1 - 1e-9), above = 60*(1 + 1e-9);

    const Eigen::Vector3d stick =
        emp::frictionForce(Eigen::Vector3d(below, 0, 5), n, fn, coeffs);
    EXPECT_NEAR(stick.x(), 1e-2*below, 4*eps*0.6);
    EXPECT_EQ(stick.y(), 0);
    EXPECT_EQ(stick.z(), 0);
    EXPECT_LT(stick.norm(), 0.3*fn);

    const Eigen::Vector3d slip =
        emp::frictionForce(Eigen::Vector3d(above, 0, 5), n, fn, coeffs);
    EXPECT_NEAR(slip.x(), 0.2*fn, 4*eps*0.4);
    EXPECT_EQ(slip.y(), 0);
    EXPECT_EQ(slip.z(), 0);
}


// Exactly at the threshold the paper slips ("if the threshold is met, or
// exceeded"): K_f = dt = 1, |v_t| = 0.5 = mu_s |F_con| in exact binary.
TEST(frictionForce, thresholdMetMeansSlip)
{
    const emp::FrictionCoeffs unit{1, 0.5, 0.2, 1};
    const Eigen::Vector3d F =
        emp::frictionForce(Eigen::Vector3d(0, 0.5, 0), n, 1, unit);
    EXPECT_EQ(F, Eigen::Vector3d(0, 0.2, 0));
}


// For random relative velocities and normals the force on i lies in the
// tangent plane and points along j's tangential motion relative to i, so
// that it opposes sliding. The projection of Eq. (5.7) leaves a normal
// residue of a few eps |v_ij|, i.e. |F.n| <= 4 eps |F| |v_ij|/|v_t|.
TEST(frictionForce, isTangentialAndOpposesSliding)
{
    std::mt19937 gen(7);
    std::normal_distribution<double> normal(0, 1);
    std::uniform_real_distribution<double> speed(0, 120);

    for (int k = 0; k < 1000; ++k)
    {
        const Eigen::Vector3d nk =
            Eigen::Vector3d(normal(gen), normal(gen), normal(gen))
           .normalized();
        const Eigen::Vector3d vij =
            speed(gen)*Eigen::Vector3d(normal(gen), normal(gen), normal(gen));
        const Eigen::Vector3d F = emp::frictionForce(vij, nk, fn, coeffs);

        const Eigen::Vector3d vt = emp::tangentialVelocity(vij, nk);

        EXPECT_LE
        (
            std::abs(F.dot(nk)), 4*eps*F.norm()*vij.norm()/vt.norm()
        );
        EXPECT_GT(F.dot(vt), 0);
    }
}


// No tangential motion, no friction: an exact, finite zero whether or not
// the spheres are pressed together, and no force without a normal force.
TEST(frictionForce, zeroTangentialVelocityGivesZeroNotNaN)
{
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    EXPECT_EQ(emp::frictionForce(3*n, n, fn, coeffs), zero);
    EXPECT_EQ(emp::frictionForce(3*n, n, 0, coeffs), zero);
    EXPECT_EQ(emp::frictionForce(zero, n, 0, coeffs), zero);
    EXPECT_EQ(emp::frictionForce(Eigen::Vector3d(1, 0, 0), n, 0, coeffs), zero);
}


// Masses 1 and 2 pressed together (|F_con| = 1 held fixed) slide past each
// other at 0.01, well below the stick threshold. Explicit Euler with
// F = K_f v_t dt on i, -F on j gives u(n+1) = q u(n) for the relative
// velocity u, q = 1 - (1/m_i + 1/m_j) K_f dt^2 = 0.99: the relative motion
// decays geometrically, u after 1000 steps is 0.99^1000 = 4.3e-5 of u(0).
// Tolerances: u(n) = q^n u(0) to 1000 steps x 4 eps, momentum to
// 1000 x 4 eps sum|m v|.
TEST(frictionForce, stickDampsRelativeTangentialMotion)
{
    const double m[2] = {1, 2}, dt = 1e-2;
    const emp::FrictionCoeffs stick{0.01/(1.5*dt*dt), 0.3, 0.2, dt};
    Eigen::Vector3d v[2] = {Eigen::Vector3d(0.01, 0, 0), {0, 0, 0}};
    const Eigen::Vector3d p0 = m[0]*v[0] + m[1]*v[1];

    const int nSteps = 1000;
    for (int step = 0; step < nSteps; ++step)
    {
        const Eigen::Vector3d F = emp::frictionForce(v[1] - v[0], n, 1, stick);
        ASSERT_LT(F.norm(), stick.muS*1) << "left stick at step " << step;
        v[0] += dt/m[0]*F;
        v[1] -= dt/m[1]*F;
    }

    const double u = (v[1] - v[0]).x();
    const double expected = -0.01*std::pow(0.99, nSteps);
    EXPECT_NEAR(u, expected, nSteps*4*eps*0.01);
    EXPECT_LT(std::abs(u), 1e-4*0.01);
    EXPECT_LE((m[0]*v[0] + m[1]*v[1] - p0).norm(), nSteps*4*eps*0.01);
}


// The same pair sliding at 100, far above the threshold, feels the
// constant sliding force mu_d |F_con| = 0.2 (to 4 eps relative): the
// relative speed falls linearly by (1/m_i + 1/m_j) mu_d |F_con| dt = 3e-3
// per step, to 100 - 0.3 after 100 steps (tolerance 100 x 4 eps x 100).
TEST(frictionForce, slipDeceleratesAtDynamicFriction)
{
    const double m[2] = {1, 2}, dt = 1e-2;
    const emp::FrictionCoeffs slide{0.01/(1.5*dt*dt), 0.3, 0.2, dt};
    Eigen::Vector3d v[2] = {Eigen::Vector3d(100, 0, 0), {0, 0, 0}};

    const int nSteps = 100;
    for (int step = 0; step < nSteps; ++step)
    {
        const Eigen::Vector3d F = emp::frictionForce(v[1] - v[0], n, 1, slide);
        EXPECT_NEAR(F.norm(), 0.2, 4*eps*0.2);
        v[0] += dt/m[0]*F;
        v[1] -= dt/m[1]*F;
    }

    EXPECT_NEAR((v[0] - v[1]).x(), 100 - 0.3, nSteps*4*eps*100);
}

} // End anonymous namespace

// ************************************************************************* //
