/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Tests of tangentialSpring.H: the Cundall-Strack tangential spring with
    a contact history (stick, slide, the tangent plane turning, contact
    onset, antisymmetry), and a block sliding on a fixed particle under a
    constant normal force, integrated with the trapezoidal rule as the
    phi-scheme does, against its closed form at h, h/2 and h/4.

\*---------------------------------------------------------------------------*/

#include "tangentialSpring.H"

#include <gtest/gtest.h>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>

namespace
{

const double eps = std::numeric_limits<double>::epsilon();

// k_t = 100 N/m, eta_t = 0.5 kg/s, mu_s = 0.4, mu_d = 0.25
const emp::TangentialSpringCoeffs coeffs{100, 0.5, 0.4, 0.25};
const Eigen::Vector3d n(0, 0, 1);

} // End anonymous namespace


// Stick: with fn = 10 the cap mu_s fn = 4 N is far; the force is
// k_t (xi0 + h/2 (v_t0 + v_t1)) + eta_t v_t1 with the normal part 3 of
// v_ij ignored, to round-off (4 eps of the force), and the new history is
// that xi, v_t1, sticking.
TEST(tangentialSpring, stickForceIsTheSpringAndDashpot)
{
    const emp::TangentialContact c{{1e-3, -2e-3, 0}, {0.1, 0.05, 0}, false};
    const Eigen::Vector3d vij(0.2, -0.1, 3);
    const double h = 1e-2;
    const emp::TangentialSpringResult r =
        emp::tangentialSpringForce(c, vij, n, 10, h, coeffs);

    const Eigen::Vector3d vt(0.2, -0.1, 0);
    const Eigen::Vector3d xi = c.xi + 0.5*h*(c.vt + vt);
    const Eigen::Vector3d F = coeffs.kt*xi + coeffs.etat*vt;
    for (int k = 0; k < 3; ++k)
    {
        EXPECT_NEAR(r.F[k], F[k], 4*eps*F.norm()) << k;
        EXPECT_NEAR(r.state.xi[k], xi[k], 4*eps*xi.norm()) << k;
        EXPECT_EQ(r.state.vt[k], vt[k]) << k;
    }
    EXPECT_FALSE(r.state.sliding);

    // h = 0: the force at the stored state itself
    const emp::TangentialSpringResult r0 =
        emp::tangentialSpringForce(r.state, vij, n, 10, 0, coeffs);
    EXPECT_LT((r0.F - r.F).norm(), 4*eps*F.norm());
}


// Slide: with fn = 1 a trial force of 5.6 N exceeds mu_s fn = 0.4 N; the
// force is mu_d fn = 0.25 N along the trial force, and the history lies on
// the cap: k_t xi + eta_t v_t reproduces that force (8 eps). The contact
// then slides on while the trial force exceeds mu_d fn (below mu_s fn: a
// sticking contact would stick there), and sticks again when the motion
// reverses.
TEST(tangentialSpring, slideForceIsTheDynamicCapAndHistoryLiesOnIt)
{
    const emp::TangentialContact c{{0.05, 0.02, 0}, {0.2, 0, 0}, false};
    const Eigen::Vector3d vij(0.2, 0.1, -1);
    const double h = 1e-2, fn = 1;
    const emp::TangentialSpringResult r =
        emp::tangentialSpringForce(c, vij, n, fn, h, coeffs);

    const Eigen::Vector3d vt(0.2, 0.1, 0);
    const Eigen::Vector3d trial =
        coeffs.kt*(c.xi + 0.5*h*(c.vt + vt)) + coeffs.etat*vt;
    ASSERT_GT(trial.norm(), coeffs.muS*fn);
    EXPECT_NEAR(r.F.norm(), coeffs.muD*fn, 4*eps);
    EXPECT_LT((r.F/r.F.norm() - trial/trial.norm()).norm(), 4*eps);
    EXPECT_TRUE(r.state.sliding);
    EXPECT_LT
    (
        (coeffs.kt*r.state.xi + coeffs.etat*r.state.vt - r.F).norm(),
        8*eps*r.F.norm()
    );

    // Trial force 0.3 N, between mu_d fn and mu_s fn: a sliding contact
    // slides on at 0.25 N, a sticking one sticks at 0.3 N
    const emp::TangentialContact between{{3e-3, 0, 0}, {0, 0, 0}, true};
    const Eigen::Vector3d still(0, 0, 0);
    const emp::TangentialSpringResult slides =
        emp::tangentialSpringForce(between, still, n, fn, h, coeffs);
    EXPECT_TRUE(slides.state.sliding);
    EXPECT_NEAR(slides.F.x(), 0.25, 4*eps);
    emp::TangentialContact sticking = between;
    sticking.sliding = false;
    const emp::TangentialSpringResult sticks =
        emp::tangentialSpringForce(sticking, still, n, fn, h, coeffs);
    EXPECT_FALSE(sticks.state.sliding);
    EXPECT_NEAR(sticks.F.x(), 0.3, 4*eps);

    // Sliding on the cap, the motion reverses: the trial force drops below
    // mu_d fn and the contact sticks
    const emp::TangentialSpringResult back = emp::tangentialSpringForce
    (
        r.state, Eigen::Vector3d(-0.2, -0.1, 0), n, fn, h, coeffs
    );
    EXPECT_FALSE(back.state.sliding);
    EXPECT_LT(back.F.norm(), coeffs.muD*fn);
}


// The normal turns by 30 degrees between two sub-steps: the stored
// displacement and velocity are turned into the new tangent plane with
// their lengths kept (to 4 eps) and normal parts zero (to 4 eps); with no
// motion and no dashpot the force keeps its magnitude k_t |xi|. A vector
// along the normal has no tangential part: zero, not a NaN.
TEST(tangentialSpring, turningTangentPlaneKeepsTheDisplacementLength)
{
    const double a = M_PI/6;
    const Eigen::Vector3d n1(std::sin(a), 0, std::cos(a));
    const Eigen::Vector3d xi0(2e-3, 1e-3, 0);
    const Eigen::Vector3d xi1 = emp::toTangentPlane(xi0, n1);
    EXPECT_NEAR(xi1.norm(), xi0.norm(), 4*eps*xi0.norm());
    EXPECT_NEAR(xi1.dot(n1), 0, 4*eps*xi0.norm());
    EXPECT_GT((xi1 - xi0).norm(), 0.1*xi0.norm()) << "did not turn";

    const emp::TangentialSpringCoeffs springOnly{100, 0, 0.4, 0.25};
    const emp::TangentialSpringResult r = emp::tangentialSpringForce
    (
        {xi0, Eigen::Vector3d::Zero(), false}, Eigen::Vector3d::Zero(), n1,
        10, 1e-2, springOnly
    );
    EXPECT_NEAR(r.F.norm(), 100*xi0.norm(), 8*eps*100*xi0.norm());
    EXPECT_NEAR(r.state.xi.norm(), xi0.norm(), 4*eps*xi0.norm());

    const Eigen::Vector3d along = emp::toTangentPlane(3*n1, n1);
    EXPECT_EQ(along.norm(), 0);
}


// Swapping i and j (n, v_ij and the stored history negated) negates the
// force and the new history bit for bit, in stick and in slide, for
// random pairs.
TEST(tangentialSpring, exactlyAntisymmetric)
{
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(-1, 1);
    int nSlide = 0;
    for (int k = 0; k < 200; ++k)
    {
        const Eigen::Vector3d nk =
            Eigen::Vector3d(u(gen), u(gen), u(gen)).normalized();
        const emp::TangentialContact c
        {
            1e-2*Eigen::Vector3d(u(gen), u(gen), u(gen)),
            Eigen::Vector3d(u(gen), u(gen), u(gen)),
            u(gen) > 0
        };
        const Eigen::Vector3d vij(u(gen), u(gen), u(gen));
        const double fn = 2*(u(gen) + 1);
        const emp::TangentialSpringResult ij =
            emp::tangentialSpringForce(c, vij, nk, fn, 1e-2, coeffs);
        const emp::TangentialSpringResult ji = emp::tangentialSpringForce
        (
            c.reversed(), -vij, -nk, fn, 1e-2, coeffs
        );
        for (int d = 0; d < 3; ++d)
        {
            EXPECT_EQ(ji.F[d], -ij.F[d]);
            EXPECT_EQ(ji.state.xi[d], -ij.state.xi[d]);
            EXPECT_EQ(ji.state.vt[d], -ij.state.vt[d]);
        }
        EXPECT_EQ(ji.state.sliding, ij.state.sliding);
        nSlide += ij.state.sliding;
    }
    EXPECT_GT(nSlide, 10) << "no slides: a weak test";
    EXPECT_LT(nSlide, 190) << "no sticks: a weak test";
}


// The age of a contact found overlapping at the end of a sub-step h =
// 1e-3 s: overlap 2e-5 m approached at 0.05 m/s began 4e-4 s ago; an
// overlap deeper than the approach in h, or a pair not approaching, has
// lasted the whole sub-step.
TEST(tangentialSpring, contactAgeFromOverlapAndApproachSpeed)
{
    EXPECT_NEAR(emp::contactAge(2e-5, -0.05, 1e-3), 4e-4, 1e-18);
    EXPECT_EQ(emp::contactAge(1e-4, -0.05, 1e-3), 1e-3);
    EXPECT_EQ(emp::contactAge(1e-5, 0.02, 1e-3), 1e-3);
    EXPECT_EQ(emp::contactAge(1e-5, 0, 1e-3), 1e-3);
}


namespace
{

//- A block of mass m sliding at v0 along x on a fixed particle below it,
//  pressed by a constant normal force fn, under the tangential spring
//  without dashpot; the trapezoidal rule (the phi-scheme at phi = 1/2,
//  its sub-step iterated to a fixed point) to time T with sub-step h.
//  Returns the energy dissipated: m v0^2/2 - (m v^2/2 + k_t |xi|^2/2)
double blockDissipation(const double h, const double T)
{
    const double m = 0.1, v0 = 1, fn = 2;
    const emp::TangentialSpringCoeffs c{200, 0, 0.5, 0.3};
    emp::TangentialContact state
    {
        Eigen::Vector3d::Zero(), Eigen::Vector3d(v0, 0, 0), false
    };
    // F on i (the fixed particle) of the pair i = fixed, j = block; on
    // the block -F. The first sub-step is the contact's onset: age h
    double v = v0, F0 = 0;
    const long nSteps = std::lround(T/h);
    for (long s = 0; s < nSteps; ++s)
    {
        double v1 = v;
        emp::TangentialSpringResult r{};
        for (int it = 0; it < 200; ++it)
        {
            r = emp::tangentialSpringForce
            (
                state, Eigen::Vector3d(v1, 0, 0), n, fn, h, c
            );
            const double next = v + 0.5*h/m*(F0 - r.F.x());
            const bool done = std::abs(next - v1) <= 1e-15*std::abs(v0);
            v1 = next;
            if (done)
            {
                break;
            }
        }
        r = emp::tangentialSpringForce
        (
            state, Eigen::Vector3d(v1, 0, 0), n, fn, h, c
        );
        state = r.state;
        F0 = -r.F.x();
        v = v1;
    }
    return 0.5*m*v0*v0 - (0.5*m*v*v + 0.5*c.kt*state.xi.squaredNorm());
}

} // End anonymous namespace


// The block (m 0.1 kg, v0 1 m/s, fn 2 N, k_t 200 N/m, mu_s 0.5, mu_d 0.3)
// sticks first (the spring loads to mu_s fn = 1 N), slides at mu_d fn =
// 0.6 N until it stops (0.17 s), sticks again and oscillates on the spring
// about the contact point, losing nothing more. The energy dissipated is
// then m v0^2/2 - (mu_d fn)^2/(2 k_t) = 0.0491 J whatever the path:
// at T = 0.4 s with h = 4e-3, 2e-3, 1e-3, 5e-4 s it is within 1e-4 of
// it, and the error shrinks at least 1.5x per halving of h. Measured:
// errors 7.0e-7, 1.8e-7, 6.7e-8, 3.8e-8 J, ratios 3.9, 2.7, 1.7: second
// order at first, then the first-order part of the moments the contact
// switches between stick and slide inside a sub-step shows.
TEST(tangentialSpring, blockDissipatesTheClosedFormIndependentOfTheStep)
{
    const double exact = 0.5*0.1*1 - 0.6*0.6/(2*200);
    double previous = 0;
    for (const double h : {4e-3, 2e-3, 1e-3, 5e-4})
    {
        const double D = blockDissipation(h, 0.4);
        const double err = std::abs(D - exact);
        std::cout << "    h " << h << ": dissipated " << D << " J, closed"
            << " form " << exact << " J, error " << err << " J\n";
        EXPECT_LT(err, 1e-4*exact) << "h " << h;
        if (previous > 0)
        {
            EXPECT_LT(err, previous/1.5) << "h " << h;
        }
        previous = err;
    }
}


namespace
{

//- The same block under the paper's stick/slip law, Eqs. (5.5)-(5.8),
//  K_f = 200 kg/s^2, with its dt the sub-step h: the energy dissipated
//  to time T
double paperBlockDissipation(const double h, const double T)
{
    const double m = 0.1, v0 = 1, fn = 2;
    const emp::FrictionCoeffs c{200, 0.5, 0.3, h};
    double v = v0, F0 = -emp::frictionForce
    (
        Eigen::Vector3d(v0, 0, 0), n, fn, c
    ).x();
    const long nSteps = std::lround(T/h);
    for (long s = 0; s < nSteps; ++s)
    {
        double v1 = v, F1 = F0;
        for (int it = 0; it < 200; ++it)
        {
            F1 = -emp::frictionForce(Eigen::Vector3d(v1, 0, 0), n, fn, c).x();
            const double next = v + 0.5*h/m*(F0 + F1);
            const bool done = std::abs(next - v1) <= 1e-15*std::abs(v0);
            v1 = next;
            if (done)
            {
                break;
            }
        }
        F0 = -emp::frictionForce(Eigen::Vector3d(v1, 0, 0), n, fn, c).x();
        v = v1;
    }
    return 0.5*m*(v0*v0 - v*v);
}

} // End anonymous namespace


// What the issue reports, shown on the same block: the stick force of
// Eq. (5.6) is K_f v_t dt with dt the sub-step, so its damping rate
// K_f h/m halves with h. At T = 0.1 s the block has lost 80 % of its
// energy with h = 4e-3 s but 55 % with h = 2e-3 s (1 - exp(-2 K_f h T/m));
// the tangential spring, mid-slide then, loses 81.9 % and 81.7 % (the
// step shifts its stick-slip switch by O(h): 1.5e-3 E_0 measured,
// tolerance 3e-3 E_0, a hundredth of the paper's change).
TEST(tangentialSpring, paperFrictionDissipationDependsOnTheStep)
{
    const double E0 = 0.05;
    const double paperH = paperBlockDissipation(4e-3, 0.1);
    const double paperH2 = paperBlockDissipation(2e-3, 0.1);
    const double springH = blockDissipation(4e-3, 0.1);
    const double springH2 = blockDissipation(2e-3, 0.1);
    std::cout << "    dissipated by T = 0.1 s, h 4e-3 / 2e-3 s: Eq. (5.6) "
        << paperH/E0 << " / " << paperH2/E0 << " of E0, tangential"
        << " spring " << springH/E0 << " / " << springH2/E0 << "\n";
    EXPECT_NEAR(paperH/E0, 1 - std::exp(-2*200*4e-3*0.1/0.1), 0.02);
    EXPECT_NEAR(paperH2/E0, 1 - std::exp(-2*200*2e-3*0.1/0.1), 0.02);
    EXPECT_GT(std::abs(paperH - paperH2), 0.2*E0);
    EXPECT_LT(std::abs(springH - springH2), 3e-3*E0);
}


// ************************************************************************* //
