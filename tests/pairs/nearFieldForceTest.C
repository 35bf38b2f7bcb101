/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Tests of nearFieldForce.H: the near-field interaction, Eq. (11.1).

\*---------------------------------------------------------------------------*/

#include "nearFieldForce.H"

#include <gtest/gtest.h>
#include <cmath>
#include <limits>

namespace
{

const double eps = std::numeric_limits<double>::epsilon();

// a1 = 2, beta1 = 2, a2 = 8, beta2 = 4, cut-off 10:
// F(d) = w (2/d^2 - 8/d^4), zero at d* = (8/2)^(1/2) = 2.
const emp::NearFieldCoeffs coeffs{2, 2, 8, 4, 10};


// By hand: F(1) = 2 - 8 = -6 (repulsion), F(4) = 2/16 - 8/256 = 0.09375
// (attraction), both scaled by w = 1.5. Along n_ij the force on i points
// away from j when repelled. Tolerance 8 eps relative (two pow calls,
// each within an ulp or so, and a subtraction).
TEST(nearFieldForce, matchesHandComputedValues)
{
    EXPECT_NEAR(emp::nearFieldMagnitude(1, 1.5, coeffs), -9, 8*eps*9);
    EXPECT_NEAR
    (
        emp::nearFieldMagnitude(4, 1.5, coeffs), 0.140625, 8*eps*0.25
    );

    const Eigen::Vector3d n(0, 1, 0);
    const Eigen::Vector3d F = emp::nearFieldForce(n, 1, 1.5, coeffs);
    EXPECT_NEAR(F.y(), -9, 8*eps*9);
    EXPECT_EQ(F.x(), 0);
    EXPECT_EQ(F.z(), 0);
}


// The terms balance at d* = 2: the force there is a round-off residue of
// two terms of size 0.5 each (tolerance 8 eps x 0.5), attractive beyond
// d* and repulsive inside it: a stable equilibrium.
TEST(nearFieldForce, equilibriumDistanceBalancesTheTerms)
{
    const double dStar = emp::equilibriumDistance(coeffs);
    EXPECT_NEAR(dStar, 2, 2*eps*2);
    EXPECT_NEAR(emp::nearFieldMagnitude(dStar, 1, coeffs), 0, 8*eps*0.5);
    EXPECT_GT(emp::nearFieldMagnitude(1.01*dStar, 1, coeffs), 0);
    EXPECT_LT(emp::nearFieldMagnitude(0.99*dStar, 1, coeffs), 0);
}


// Without a balance (equal exponents, or terms of opposite sign) there is
// no equilibrium distance: a clear exception, not a NaN.
TEST(nearFieldForce, noEquilibriumThrows)
{
    EXPECT_THROW
    (
        emp::equilibriumDistance({2, 2, 8, 2, 10}), std::domain_error
    );
    EXPECT_THROW
    (
        emp::equilibriumDistance({2, 2, -8, 4, 10}), std::domain_error
    );
}


// The force acts within the cut-off only, and is zero for coincident
// centres where its direction is undefined.
TEST(nearFieldForce, zeroBeyondCutoffAndAtZeroDistance)
{
    EXPECT_EQ(emp::nearFieldMagnitude(10, 1, coeffs), 0);
    EXPECT_EQ(emp::nearFieldMagnitude(11, 1, coeffs), 0);
    EXPECT_GT(emp::nearFieldMagnitude(9.99, 1, coeffs), 0);
    EXPECT_EQ(emp::nearFieldMagnitude(0, 1, coeffs), 0);
}


// The strengths s = b c of the four bases, and the species sign: a pair of
// opposite signs (c_i c_j = -1) feels the negated force. Tolerance 4 eps.
TEST(nearFieldForce, basesAndSpeciesSigns)
{
    const double R = 0.5, m = 3, Q = 1e-6;
    const emp::NearFieldBasis mass = emp::NearFieldBasis::mass;

    EXPECT_EQ(emp::nearFieldStrength(mass, R, m, Q, -1), -3);
    EXPECT_NEAR
    (
        emp::nearFieldStrength(emp::NearFieldBasis::area, R, m, Q, 1),
        0.25*M_PI, 4*eps
    );
    EXPECT_NEAR
    (
        emp::nearFieldStrength(emp::NearFieldBasis::volume, R, m, Q, 1),
        M_PI/6, 4*eps
    );
    EXPECT_EQ
    (
        emp::nearFieldStrength(emp::NearFieldBasis::charge, R, m, Q, 1), Q
    );

    const double si = emp::nearFieldStrength(mass, R, m, Q, 1);
    const double sj = emp::nearFieldStrength(mass, R, m, Q, -1);
    EXPECT_EQ
    (
        emp::nearFieldMagnitude(3, si*sj, coeffs),
        -emp::nearFieldMagnitude(3, si*si, coeffs)
    );

    EXPECT_EQ(emp::nearFieldBasis("charge"), emp::NearFieldBasis::charge);
    EXPECT_THROW(emp::nearFieldBasis("surface"), std::invalid_argument);
}


// Two unit masses released at rest at d = 3 = 1.5 d*, each with a linear
// drag -c v, c = 1. Near d* the relative coordinate obeys
// x'' = -omega^2 (x - d*) - (c/m) x' with omega^2 = 2 F'(d*)/m = 1: an
// underdamped oscillator whose amplitude decays as exp(-t/2). Integrated
// with symplectic Euler, drag implicit, dt = 0.01 to t = 80: the decay
// exp(-40) leaves 4e-18 of the initial offset 1. The scheme's fixed point
// is F = 0 exactly, so the pair settles at d* whatever dt; tolerance 1e-9
// relative on d and 1e-9 on the speeds, far above the residue and
// round-off.
TEST(nearFieldForce, dampedPairSettlesAtEquilibriumDistance)
{
    const double m = 1, c = 1, dt = 1e-2, w = 1;
    Eigen::Vector3d x[2] = {Eigen::Vector3d(0, 0, 0), {0, 3, 0}};
    Eigen::Vector3d v[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};

    for (int step = 0; step < 8000; ++step)
    {
        const Eigen::Vector3d rij = x[1] - x[0];
        const double d = rij.norm();
        const Eigen::Vector3d F = emp::nearFieldForce(rij/d, d, w, coeffs);
        v[0] = (v[0] + dt/m*F)/(1 + c*dt/m);
        v[1] = (v[1] - dt/m*F)/(1 + c*dt/m);
        x[0] += dt*v[0];
        x[1] += dt*v[1];
    }

    const double dStar = emp::equilibriumDistance(coeffs);
    EXPECT_NEAR((x[1] - x[0]).norm(), dStar, 1e-9*dStar);
    EXPECT_LT(v[0].norm() + v[1].norm(), 1e-9);
    EXPECT_NEAR(x[0].y() + x[1].y(), 3, 1e-12) << "centre of mass moved";
}

} // End anonymous namespace

// ************************************************************************* //
