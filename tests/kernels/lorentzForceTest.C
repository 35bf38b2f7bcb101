/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Tests of lorentzForce.H, Eq. (2.1), in both its forms: the value
    lorentzForce, and the linearized force that the solver's lorentz force
    (lorentzParticleForce) builds with addElectric and addMagnetic and the
    particle update solves. Each test checks the hand-computed value on
    both, so that neither form can change alone.

\*---------------------------------------------------------------------------*/

#include "lorentzForce.H"
#include "exponentialUpdate.H"

#include <gtest/gtest.h>

#include <cmath>

using Eigen::Vector3d;

namespace
{

//- The force as lorentzParticleForce::add builds it, with E and B
emp::LinearizedForce solverForm
(
    const double Q,
    const Vector3d& E,
    const Vector3d& B
)
{
    emp::LinearizedForce F = emp::noForce();
    emp::addElectric(F, Q, E);
    emp::addMagnetic(F, Q, B);
    return F;
}

} // End anonymous namespace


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
    EXPECT_EQ
    (
        emp::linearizedForce(solverForm(2, E, B), v),
        Vector3d(8, 0, 0)
    );
}


// A charge at rest feels Q E only; the magnetic field does nothing to it.
TEST(lorentzForce, chargeAtRestFeelsOnlyE)
{
    const Vector3d E(0.3, -1.2, 4.5);
    const Vector3d B(7, 8, 9);

    // Tolerance 0: v x B is exactly zero for v = 0.
    EXPECT_EQ(emp::lorentzForce(-1.5, E, Vector3d::Zero(), B), -1.5*E);
    EXPECT_EQ
    (
        emp::linearizedForce(solverForm(-1.5, E, B), Vector3d::Zero()),
        -1.5*E
    );
}


// The magnetic force Q v x B does no work: F.v = Q E.v for any v and B;
// and the two forms are the same force.
TEST(lorentzForce, magneticForceDoesNoWork)
{
    const double Q = 1.7;
    const Vector3d E(0.2, 0.5, -0.1);
    const Vector3d v(3.1, -2.2, 0.7);
    const Vector3d B(-40, 25, 90);

    const Vector3d F = emp::lorentzForce(Q, E, v, B);
    const Vector3d G = emp::linearizedForce(solverForm(Q, E, B), v);

    // Tolerance: round-off of the dot product of terms of size
    // |Q| |v|^2 |B| ~ 1.7e3, a few ulps: 1e-15 relative of that.
    const double tol = 1e-15*Q*v.squaredNorm()*B.norm();
    EXPECT_NEAR(F.dot(v), Q*E.dot(v), tol);
    EXPECT_NEAR(G.dot(v), Q*E.dot(v), tol);

    // Same operations on the same values: bit for bit
    EXPECT_EQ(F, G);
}


// Two magnetic parts (two charges' worth, or two fields) add as one term
// 1 v x (Q_1 B_1 + Q_2 B_2): v = e1, Q_1 B_1 = 2 e3, Q_2 B_2 = -3 e2, so
// v x (2 e3 - 3 e2) = -2 e2 - 3 e3, exact.
TEST(lorentzForce, magneticPartsAdd)
{
    emp::LinearizedForce F =
        solverForm(2, Vector3d(1, 0, 0), Vector3d(0, 0, 1));
    emp::addMagnetic(F, 0.5, Vector3d(0, -6, 0));
    emp::addElectric(F, -1, Vector3d(0, 0, 4));
    EXPECT_EQ
    (
        emp::linearizedForce(F, Vector3d(1, 0, 0)),
        Vector3d(2, -2, -3 - 4)
    );
}


// The solver's form in the update turns a positive charge the way of
// Eq. (2.5): with B = B e3, v0 e1 goes to v0 (cos theta, -sin theta, 0),
// theta = 2 atan(omega h/2) per trapezoidal step (the Cayley rotation)
// and omega h exactly per exponential step. A flipped sign in either form
// turns it the other way.
TEST(lorentzForce, solverFormTurnsAsEq2_5)
{
    const double Q = 0.5, B = 3, m = 0.25, h = 0.2, v0 = 1.5;
    const double omegaH = emp::cyclotronFrequency(Q, B, m)*h;
    const emp::LinearizedForce F =
        solverForm(Q, Vector3d::Zero(), Vector3d(0, 0, B));
    const emp::ParticleState start{Vector3d::Zero(), Vector3d(v0, 0, 0)};
    const Vector3d F0 = emp::linearizedForce(F, start.v);

    // The direction at the start is -e2: the force of Eq. (2.1)
    EXPECT_EQ(F0, Vector3d(0, -Q*v0*B, 0));

    // Tolerance: a few ulps of v0
    const double theta = 2*std::atan(omegaH/2);
    const emp::ParticleState trapezoidal =
        emp::particleUpdate(start, F0, F, m, h, 0.5);
    EXPECT_NEAR(trapezoidal.v.x(), v0*std::cos(theta), 4e-16*v0);
    EXPECT_NEAR(trapezoidal.v.y(), -v0*std::sin(theta), 4e-16*v0);
    EXPECT_EQ(trapezoidal.v.z(), 0);

    const emp::ParticleState exponential =
        emp::exponentialUpdate(start, F, F, m, h);
    EXPECT_NEAR(exponential.v.x(), v0*std::cos(omegaH), 4e-16*v0);
    EXPECT_NEAR(exponential.v.y(), -v0*std::sin(omegaH), 4e-16*v0);
    EXPECT_EQ(exponential.v.z(), 0);
}


// omega = Q |B|/m, signed with Q.
TEST(lorentzForce, cyclotronFrequency)
{
    // Tolerance 0: 2*3/4 = 1.5 is exact in floating point.
    EXPECT_EQ(emp::cyclotronFrequency(2, 3, 4), 1.5);
    EXPECT_EQ(emp::cyclotronFrequency(-2, 3, 4), -1.5);
}


// ************************************************************************* //
