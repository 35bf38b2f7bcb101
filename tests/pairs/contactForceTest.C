/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Tests of contactForce.H: normal contact, Eqs. (5.2)-(5.4), (10.5)-(10.7).

\*---------------------------------------------------------------------------*/

#include "contactForce.H"

#include <gtest/gtest.h>
#include <cmath>
#include <functional>
#include <limits>

namespace
{

const double eps = std::numeric_limits<double>::epsilon();


// Radii 1 and 2 at distance 2.5 overlap by 0.5: delta = -0.5/3 = -1/6,
// L_i = (2.5 - 3/2.5)/2 = 0.65, L_j = (2.5 + 3/2.5)/2 = 1.85, both giving
// A = pi (1 - 0.65^2) = pi (4 - 1.85^2) = 0.5775 pi, and with K_p = 0.01,
// p_p = 2 the force on i is 0.01 (1/36) 0.5775 pi, pointing away from j.
// Tolerance 1e-14 relative: a dozen roundings of 1.1e-16 each.
TEST(contactForce, overlapLawMatchesHandComputedValues)
{
    const double Ri = 1, Rj = 2, d = 2.5;
    const double A = 0.5775*M_PI;
    const double F = 0.01/36*0.5775*M_PI;

    EXPECT_NEAR(emp::normalizedSeparation(d, Ri, Rj), -1.0/6, 1e-15);
    EXPECT_NEAR(emp::contactArea(d, Ri, Rj), A, 1e-14*A);

    const double fn = emp::overlapContactForce(d, Ri, Rj, {0.01, 2});
    EXPECT_NEAR(fn, F, 1e-14*F);

    const Eigen::Vector3d rij(0, d, 0);
    const Eigen::Vector3d Fi = -fn*emp::unitNormal(rij, rij.norm());
    EXPECT_NEAR(Fi.y(), -F, 1e-14*F);
    EXPECT_EQ(Fi.x(), 0);
    EXPECT_EQ(Fi.z(), 0);
}


// The factored area equals the paper's literal form pi (R_i^2 - L_i^2),
// L_i = (d - (R_j^2 - R_i^2)/d)/2, across the whole contact range, and is
// bit-for-bit symmetric in i and j. The literal form loses eps R_i^2/A to
// cancellation; sampling where A >= 1e-2 pi R_i^2 bounds that by 2.2e-14,
// so the tolerance is 1e-12 relative.
TEST(contactForce, contactAreaIsEquations10_5and10_6)
{
    const double Ri = 0.7, Rj = 1.3;
    int compared = 0;
    for (int k = 1; k < 200; ++k)
    {
        const double d = (Rj - Ri) + k/200.0*(2*Ri);
        const double Li = 0.5*(d - (Rj*Rj - Ri*Ri)/d);
        const double literal = M_PI*(Ri*Ri - Li*Li);
        const double A = emp::contactArea(d, Ri, Rj);

        EXPECT_EQ(A, emp::contactArea(d, Rj, Ri));
        if (literal >= 1e-2*M_PI*Ri*Ri)
        {
            EXPECT_NEAR(A, literal, 1e-12*literal);
            ++compared;
        }
    }
    EXPECT_GT(compared, 150);
}


// Hertz, Eq. (10.7): equal spheres R = 1 of E = 1.82, nu = 0.3 give
// 1/E* = 2 (1 - 0.09)/1.82 = 1 and R* = 1/2; at d = 1.96, delta = 0.04 and
// F = 4/3 sqrt(1/2) 0.04^1.5 = 0.032/3 sqrt(1/2). Tolerance 1e-14 relative
// (a dozen roundings).
TEST(contactForce, hertzLawMatchesHandComputedValues)
{
    EXPECT_NEAR(emp::effectiveModulus(1.82, 0.3, 1.82, 0.3), 1, 1e-15);
    EXPECT_NEAR(emp::effectiveRadius(1, 1), 0.5, 1e-16);

    const double F = 0.032/3*std::sqrt(0.5);
    const double fn = emp::hertzContactForce(1.96, 1, 1, {1});
    EXPECT_NEAR(fn, F, 1e-14*F);
}


// Out of contact (d >= R_i + R_j) neither law pushes; the touching point
// itself gives exactly zero, so the force is continuous there.
TEST(contactForce, zeroWithoutContact)
{
    for (const double d : {3.0, 3.3, 100.0})
    {
        EXPECT_EQ(emp::contactArea(d, 1, 2), 0);
        EXPECT_EQ(emp::overlapContactForce(d, 1, 2, {0.01, 2}), 0);
        EXPECT_EQ(emp::hertzContactForce(d, 1, 2, {1e9}), 0);
    }
}


// One sphere inside the other (d <= |R_i - R_j|) leaves no intersection
// circle: A = 0, no overlap force. Coincident centres, equal radii or not,
// have no normal: unitNormal is the zero vector and every force is an
// exact zero. A separation vector of length 1e-300 has a norm of 0 (its
// square underflows): coincident too. Given d = 1e-300 itself, the area of
// equal spheres is the full cross-section pi R^2 (to 1e-15), never a NaN.
TEST(contactForce, deepOverlapAndCoincidentCentresGiveNoNaN)
{
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    EXPECT_EQ(emp::unitNormal(zero, 0), zero);

    for (const double d : {0.0, 1e-300, 0.5, 1.0})
    {
        EXPECT_EQ(emp::contactArea(d, 1, 2), 0);
        EXPECT_EQ(emp::overlapContactForce(d, 1, 2, {0.01, 2}), 0);
    }
    EXPECT_EQ(emp::contactArea(0, 1, 1), 0);
    EXPECT_NEAR(emp::contactArea(1e-300, 1, 1), M_PI, 1e-15*M_PI);

    const Eigen::Vector3d tiny(1e-300, 0, 0);
    const Eigen::Vector3d n = emp::unitNormal(tiny, tiny.norm());
    EXPECT_EQ(n, zero);
    EXPECT_TRUE
    (
        std::isfinite(emp::overlapContactForce(1e-300, 1, 1, {1, 2}))
    );

    for (const double Rj : {1.0, 2.0})
    {
        const double hertz = emp::hertzContactForce(0, 1, Rj, {1});
        EXPECT_TRUE(std::isfinite(hertz));
        EXPECT_EQ(hertz*emp::unitNormal(zero, 0), zero);
    }
}


// Head-on collision of masses 1 and 3, radii 1, closing at 0.2, integrated
// with velocity Verlet. The pair force is applied as +F to one and -F to
// the other, so momentum is conserved to round-off: each of the 4000
// steps rounds the two momenta by at most 2 eps sum|m v|, hence the bound
// 4000*4 eps sum|m v|. A force that depends on d alone is conservative:
// the bounce is elastic up to Verlet's energy error O((omega dt)^2), here
// omega = sqrt(k/mu) at the deepest overlap is below 5 and dt = 1e-3, so
// (omega dt)^2 <= 2.5e-5; tolerance 1e-4 either way on the kinetic energy.
// The overlap reaches 2-8 % of the diameter: a real, moderate contact.
void checkBounce(const std::function<double(double)>& normalForce)
{
    const double R = 1, m[2] = {1, 3}, dt = 1e-3;
    Eigen::Vector3d x[2] = {Eigen::Vector3d(0, 0, 0), {2.2, 0, 0}};
    Eigen::Vector3d v[2] = {Eigen::Vector3d(0.1, 0, 0), {-0.1, 0, 0}};

    const auto force = [&]()
    {
        const Eigen::Vector3d rij = x[1] - x[0];
        const double d = rij.norm();
        return Eigen::Vector3d(-normalForce(d)*emp::unitNormal(rij, d));
    };
    const auto momentum = [&]()
    {
        return Eigen::Vector3d(m[0]*v[0] + m[1]*v[1]);
    };
    const auto energy = [&]()
    {
        return 0.5*(m[0]*v[0].squaredNorm() + m[1]*v[1].squaredNorm());
    };

    const Eigen::Vector3d p0 = momentum();
    const double E0 = energy();
    const double scale = m[0]*v[0].norm() + m[1]*v[1].norm();
    const int nSteps = 4000;
    double maxOverlap = 0;

    Eigen::Vector3d F = force();
    for (int step = 0; step < nSteps; ++step)
    {
        v[0] += 0.5*dt/m[0]*F;
        v[1] -= 0.5*dt/m[1]*F;
        x[0] += dt*v[0];
        x[1] += dt*v[1];
        F = force();
        v[0] += 0.5*dt/m[0]*F;
        v[1] -= 0.5*dt/m[1]*F;
        maxOverlap = std::max(maxOverlap, 2*R - (x[1] - x[0]).norm());
    }

    EXPECT_LE((momentum() - p0).norm(), nSteps*4*eps*scale);
    EXPECT_GT(maxOverlap, 0.04*R);
    EXPECT_LT(maxOverlap, 0.16*R);
    EXPECT_GT((x[1] - x[0]).norm(), 2*R);
    EXPECT_GT(v[1].x() - v[0].x(), 0) << "no rebound";
    EXPECT_LE(energy(), E0*(1 + 1e-4));
    EXPECT_GE(energy(), E0*(1 - 1e-4));
}


// The overlap law with K_p = 764, p_p = 2 stores the approach energy
// 0.015 at an overlap near 0.1.
TEST(contactForce, overlapBounceConservesMomentumAndEnergy)
{
    checkBounce
    (
        [](const double d)
        {
            return emp::overlapContactForce(d, 1, 1, {764, 2});
        }
    );
}


// Hertz with E* = 12.6 stores the approach energy at an overlap near 0.1.
TEST(contactForce, hertzBounceConservesMomentumAndEnergy)
{
    checkBounce
    (
        [](const double d)
        {
            return emp::hertzContactForce(d, 1, 1, {12.6});
        }
    );
}


// Model names select the law; an unknown name lists the valid ones.
TEST(contactForce, modelNames)
{
    EXPECT_EQ(emp::contactModel("overlap"), emp::ContactModel::overlap);
    EXPECT_EQ(emp::contactModel("Hertz"), emp::ContactModel::Hertz);
    EXPECT_EQ(emp::contactModel("none"), emp::ContactModel::none);
    try
    {
        emp::contactModel("hertz");
        ADD_FAILURE() << "no exception for an unknown model";
    }
    catch (const std::invalid_argument& e)
    {
        const std::string what(e.what());
        EXPECT_NE(what.find("none overlap Hertz"), std::string::npos) << what;
    }
}

} // End anonymous namespace

// ************************************************************************* //
