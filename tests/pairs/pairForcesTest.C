/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Tests of pairForces.H: the combined pair force of Sec. 5 and App. 2.

\*---------------------------------------------------------------------------*/

#include "pairForces.H"

#include <gtest/gtest.h>
#include <cmath>
#include <limits>
#include <random>

namespace
{

const double eps = std::numeric_limits<double>::epsilon();


//- Everything on: overlap contact, friction, near-field to 2.5
emp::PairForceCoeffs allOn()
{
    emp::PairForceCoeffs c;
    c.contactModel = emp::ContactModel::overlap;
    c.overlap = {50, 2};
    c.hertz = {100};
    c.withFriction = true;
    c.friction = {20, 0.3, 0.2, 1e-2};
    c.withNearField = true;
    c.nearField = {1e-3, 2, 2e-3, 4, 2.5};
    return c;
}


// Swapping i and j (r -> -r, v -> -v, R_i <-> R_j) negates the force bit
// for bit, for both contact laws, in and out of contact, sticking and
// sliding: Newton's third law holds exactly, not to round-off.
TEST(pairForces, exactlyAntisymmetric)
{
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> u(-1, 1);
    std::uniform_real_distribution<double> radius(0.5, 1);

    for (const emp::ContactModel model :
        {emp::ContactModel::overlap, emp::ContactModel::Hertz})
    {
        emp::PairForceCoeffs c = allOn();
        c.contactModel = model;
        for (int k = 0; k < 10000; ++k)
        {
            const Eigen::Vector3d r(2*u(gen), 2*u(gen), 2*u(gen));
            const Eigen::Vector3d v(u(gen), u(gen), u(gen));
            const double Ri = radius(gen), Rj = radius(gen), w = u(gen);

            const Eigen::Vector3d Fij = emp::pairForce(r, v, Ri, Rj, w, c);
            const Eigen::Vector3d Fji = emp::pairForce(-r, -v, Rj, Ri, w, c);
            ASSERT_EQ(Fij, -Fji) << "r = " << r.transpose();
        }
    }
}


// Each part switched on alone is its own kernel: -fn n for either contact
// law, friction added on top of contact only while in contact, the
// near-field force alone. Tolerance 4 eps of the largest term.
TEST(pairForces, partsAreTheirKernels)
{
    const Eigen::Vector3d r(0.3, 1.2, -0.9), v(0.4, -2, 1);
    const double Ri = 0.8, Rj = 0.9, w = 0.7, d = r.norm();
    const Eigen::Vector3d n = r/d;
    const emp::PairForceCoeffs all = allOn();

    emp::PairForceCoeffs c = all;
    c.withFriction = false;
    c.withNearField = false;
    const double fOverlap = emp::overlapContactForce(d, Ri, Rj, all.overlap);
    ASSERT_GT(fOverlap, 0);
    const Eigen::Vector3d overlap = -fOverlap*n;
    EXPECT_LE((emp::pairForce(r, v, Ri, Rj, w, c) - overlap).norm(),
        4*eps*fOverlap);

    c.contactModel = emp::ContactModel::Hertz;
    const double fHertz = emp::hertzContactForce(d, Ri, Rj, all.hertz);
    EXPECT_LE((emp::pairForce(r, v, Ri, Rj, w, c) + fHertz*n).norm(),
        4*eps*fHertz);

    c.contactModel = emp::ContactModel::overlap;
    c.withFriction = true;
    const Eigen::Vector3d friction =
        emp::frictionForce(v, n, fOverlap, all.friction);
    EXPECT_LE
    (
        (emp::pairForce(r, v, Ri, Rj, w, c) - overlap - friction).norm(),
        4*eps*(fOverlap + friction.norm())
    );

    c.contactModel = emp::ContactModel::none;
    c.withNearField = true;
    const Eigen::Vector3d nearField =
        emp::nearFieldForce(n, d, w, all.nearField);
    ASSERT_GT(nearField.norm(), 0);
    EXPECT_LE((emp::pairForce(r, v, Ri, Rj, w, c) - nearField).norm(),
        4*eps*nearField.norm());
}


// Without normal contact there is no friction: apart (d > R_i + R_j) or
// with the contact law switched off, friction alone gives exactly zero.
TEST(pairForces, noFrictionWithoutNormalForce)
{
    emp::PairForceCoeffs c = allOn();
    c.withNearField = false;
    const Eigen::Vector3d v(0, 5, 0), zero = Eigen::Vector3d::Zero();

    EXPECT_EQ(emp::pairForce(Eigen::Vector3d(2, 0, 0), v, 0.9, 1, 0, c), zero);
    c.contactModel = emp::ContactModel::none;
    EXPECT_EQ(emp::pairForce(Eigen::Vector3d(1, 0, 0), v, 0.9, 1, 0, c), zero);
}


// Coincident centres: a finite zero with every part on.
TEST(pairForces, coincidentCentresGiveZero)
{
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    EXPECT_EQ
    (
        emp::pairForce(zero, Eigen::Vector3d(1, 2, 3), 1, 1, 1, allOn()),
        zero
    );
}


// The interaction range is the largest distance with a force: contact at
// 2 R_max, the near-field cut-off if that is larger, nothing if all off.
TEST(pairForces, interactionRange)
{
    emp::PairForceCoeffs c = allOn();
    EXPECT_EQ(emp::interactionRange(1, c), 2.5);
    EXPECT_EQ(emp::interactionRange(1.5, c), 3);
    c.withNearField = false;
    EXPECT_EQ(emp::interactionRange(1, c), 2);
    c.contactModel = emp::ContactModel::none;
    EXPECT_EQ(emp::interactionRange(1, c), 0);

    const Eigen::Vector3d v(0, 1, 0);
    c = allOn();
    for (const double d : {2.5, 3.0})
    {
        EXPECT_EQ
        (
            emp::pairForce(Eigen::Vector3d(d, 0, 0), v, 1, 1, 1, c),
            Eigen::Vector3d::Zero()
        );
    }
}

} // End anonymous namespace

// ************************************************************************* //
