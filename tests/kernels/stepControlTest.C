/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    The step controller of Eq. (7.14) on synthetic contractions
    w_K = w_0 rho^(K-1): the decisions, the step ratio to round-off, and the
    guards (exact iterates, divergence, the dt floor); the step-size
    ladder (onLadder, doc/numerics.md Sec. 16).

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "stepControl.H"
#include <cmath>

namespace
{

emp::StepControlCoeffs coeffs()
{
    emp::StepControlCoeffs c;
    c.tol = 1e-3;
    c.Kd = 10;
    c.p = 2;
    c.dtMax = 1;
    c.dtMin = 1e-9;
    c.growthMax = 1e3;      // wide: the tests see Eq. (7.14) unclipped
    c.shrinkMin = 1e-3;
    return c;
}

//- Run the controller over the contraction w_K = w0 rho^(K-1) until it
//  accepts, restarts or fails; returns the verdict and the last K
std::pair<emp::StepVerdict, int> iterate
(
    const emp::StepControlCoeffs& c,
    const double w0,
    const double rho,
    const double dt
)
{
    for (int K = 1; ; ++K)
    {
        const double wK = w0*std::pow(rho, K - 1);
        const emp::StepVerdict v = emp::stepVerdict(c, w0, wK, K, dt);
        if (v.decision != emp::StepDecision::iterate)
        {
            return {v, K};
        }
    }
}

} // End anonymous namespace


// A fast contraction (rho = 0.09 from w0 = 0.1) meets TOL = 1e-3 at K = 3
// < K_d = 10: accepted, and dt grows by exactly Eq. (7.14)'s
// (TOL/w0)^(1/(p K_d)) / (w_3/w0)^(1/(p 3)) = 0.01^0.05/0.0081^(1/6) > 1.
TEST(stepControl, acceptsEarlyAndEnlargesByEq714)
{
    const emp::StepControlCoeffs c = coeffs();
    const auto r = iterate(c, 0.1, 0.09, 0.01);
    EXPECT_EQ(r.second, 3);
    ASSERT_EQ(r.first.decision, emp::StepDecision::accept);
    const double Lambda = std::pow(0.01, 0.05)/std::pow(0.0081, 1.0/6);
    EXPECT_GT(Lambda, 1);
    EXPECT_NEAR(r.first.Lambda, Lambda, 1e-15*Lambda);
    EXPECT_NEAR(r.first.dt, 0.01*Lambda, 1e-15*0.01*Lambda);
}


// A slow contraction (rho = 0.8) still above TOL at K = K_d: restart with
// Lambda_Kd = (TOL/w_Kd)^(1/(p K_d)) < 1, to round-off.
TEST(stepControl, restartsAndShrinksAtKd)
{
    const emp::StepControlCoeffs c = coeffs();
    const double w0 = 0.1, rho = 0.8;
    const auto r = iterate(c, w0, rho, 0.01);
    EXPECT_EQ(r.second, c.Kd);
    ASSERT_EQ(r.first.decision, emp::StepDecision::restart);
    const double wKd = w0*std::pow(rho, c.Kd - 1);
    const double Lambda = std::pow(c.tol/wKd, 1/(c.p*c.Kd));
    EXPECT_LT(Lambda, 1);
    EXPECT_NEAR(r.first.Lambda, Lambda, 1e-14);
    EXPECT_NEAR(r.first.dt, 0.01*Lambda, 1e-16);
}


// Accepting exactly at K = K_d with w_Kd = TOL keeps dt: Lambda = 1.
TEST(stepControl, convergingAtKdKeepsStep)
{
    const emp::StepControlCoeffs c = coeffs();
    const emp::StepVerdict v =
        emp::stepVerdict(c, 0.1, c.tol*(1 - 1e-12), c.Kd, 0.01);
    ASSERT_EQ(v.decision, emp::StepDecision::accept);
    EXPECT_NEAR(v.Lambda, 1, 1e-12);
}


// Restarting repeatedly on the synthetic problem whose contraction
// constant scales with dt^p (rho = rho1 (dt/dt1)^p) converges to a dt that
// is accepted: the controller does not loop.
TEST(stepControl, restartsReachAnAcceptedStep)
{
    const emp::StepControlCoeffs c = coeffs();
    double dt = 0.1;
    int restarts = 0;
    for (;;)
    {
        const double rho = std::min(0.95, 0.9*std::pow(dt/0.1, c.p));
        const auto r = iterate(c, 0.05, rho, dt);
        if (r.first.decision == emp::StepDecision::accept)
        {
            break;
        }
        ASSERT_EQ(r.first.decision, emp::StepDecision::restart);
        ASSERT_LT(r.first.dt, dt);
        dt = r.first.dt;
        ASSERT_LT(++restarts, 20);
    }
    EXPECT_GE(restarts, 1);
}


// Just above TOL at K_d, Eq. (7.14) asks for almost no shrink; the
// restart shrinks by restartMax (0.9) at least.
TEST(stepControl, restartShrinksAtLeastByRestartMax)
{
    const emp::StepControlCoeffs c = coeffs();
    const emp::StepVerdict v =
        emp::stepVerdict(c, 0.1, c.tol*1.01, c.Kd, 0.01);
    ASSERT_EQ(v.decision, emp::StepDecision::restart);
    EXPECT_GT(emp::stepRatio(c.tol, 0.1, c.tol*1.01, c.Kd, c.Kd, c.p), 0.99);
    EXPECT_EQ(v.Lambda, 0.9);
    EXPECT_NEAR(v.dt, 0.009, 1e-17);
}


// dt never exceeds dtMax.
TEST(stepControl, stepBoundedByDtMax)
{
    emp::StepControlCoeffs c = coeffs();
    c.dtMax = 0.011;
    const auto r = iterate(c, 0.1, 0.01, 0.01);
    ASSERT_EQ(r.first.decision, emp::StepDecision::accept);
    EXPECT_EQ(r.first.dt, 0.011);
}


// Guards: an exact iterate (w = 0) is accepted with the largest growth;
// a NaN or infinite error restarts with the smallest factor; a restart
// below dtMin fails; nothing returns a NaN.
TEST(stepControl, guardsDegenerateErrors)
{
    emp::StepControlCoeffs c = coeffs();
    c.growthMax = 2;
    c.shrinkMin = 0.2;

    emp::StepVerdict v = emp::stepVerdict(c, 0, 0, 1, 0.01);
    EXPECT_EQ(v.decision, emp::StepDecision::accept);
    EXPECT_EQ(v.dt, 0.02);

    v = emp::stepVerdict(c, 0.1, 0, 2, 0.01);
    EXPECT_EQ(v.decision, emp::StepDecision::accept);
    EXPECT_EQ(v.dt, 0.02);

    v = emp::stepVerdict(c, 0.1, NAN, 2, 0.01);
    EXPECT_EQ(v.decision, emp::StepDecision::restart);
    EXPECT_NEAR(v.dt, 0.002, 1e-18);

    v = emp::stepVerdict(c, 0.1, HUGE_VAL, 1, 0.01);
    EXPECT_EQ(v.decision, emp::StepDecision::restart);
    EXPECT_FALSE(std::isnan(v.dt));

    // Lambda = (1e-3/0.09)^(1/20) = 0.80: 0.008 < dtMin = 0.009
    c.dtMin = 0.009;
    v = emp::stepVerdict(c, 0.1, 0.09, c.Kd, 0.01);
    EXPECT_EQ(v.decision, emp::StepDecision::fail);
    EXPECT_LT(v.dt, 0.009);

    // Clipped growth: a lucky first iterate far below TOL
    v = emp::stepVerdict(c, 1e-12, 1e-12, 1, 0.01);
    EXPECT_EQ(v.decision, emp::StepDecision::accept);
    EXPECT_LE(v.dt, 0.02);
}


// The particles' own iteration (withParticles, doc/numerics.md Sec. 5.3):
// an unconverged particle iteration restarts at once, even when the fluid
// would accept or iterate on, shrinking dt by at least restartMax; a
// converged one limits the fluid's accepted or restarted step to its own
// ratio, and leaves an 'iterate' alone.
TEST(stepControl, particlesRejectAndLimit)
{
    const emp::StepControlCoeffs c = coeffs();
    const emp::StepVerdict accept{emp::StepDecision::accept, 0.5, 1.5, 0.015};
    const emp::StepVerdict more{emp::StepDecision::iterate, 2, 2, 0.01};

    // Not converged, asking for 0.5: restart at 0.5 dt
    emp::StepVerdict v = emp::withParticles(c, accept, 0.5, false, 0.01);
    EXPECT_EQ(v.decision, emp::StepDecision::restart);
    EXPECT_DOUBLE_EQ(v.dt, 0.005);
    v = emp::withParticles(c, more, 0.5, false, 0.01);
    EXPECT_EQ(v.decision, emp::StepDecision::restart);
    EXPECT_DOUBLE_EQ(v.dt, 0.005);

    // Not converged but asking for more (a poor estimate): at least
    // restartMax; a ratio that is not finite: shrinkMin
    v = emp::withParticles(c, accept, 3, false, 0.01);
    EXPECT_DOUBLE_EQ(v.dt, c.restartMax*0.01);
    v = emp::withParticles(c, accept, NAN, false, 0.01);
    EXPECT_DOUBLE_EQ(v.dt, c.shrinkMin*0.01);

    // Converged: the smaller ratio wins, clipped to [shrinkMin, growthMax]
    v = emp::withParticles(c, accept, 0.7, true, 0.01);
    EXPECT_EQ(v.decision, emp::StepDecision::accept);
    EXPECT_DOUBLE_EQ(v.dt, 0.007);
    v = emp::withParticles(c, accept, 1e300, true, 0.01);
    EXPECT_DOUBLE_EQ(v.dt, 0.015);
    v = emp::withParticles(c, accept, 1e-6, true, 0.01);
    EXPECT_DOUBLE_EQ(v.dt, c.shrinkMin*0.01);
    v = emp::withParticles(c, more, 0.1, true, 0.01);
    EXPECT_EQ(v.decision, emp::StepDecision::iterate);
    EXPECT_EQ(v.dt, 0.01);

    // Below the floor: fail
    emp::StepControlCoeffs floor = c;
    floor.dtMin = 0.009;
    v = emp::withParticles(floor, accept, 0.5, false, 0.01);
    EXPECT_EQ(v.decision, emp::StepDecision::fail);
}


// The ladder (doc/numerics.md Sec. 16), 8 rungs per factor 2 from dtMax 1,
// hysteresis 1/4 rung: every step a rung dtMax 2^(-n/8), never above the
// dt Eq. (7.14) asked for and at most 2^(1.25/8) below it; a growth by
// exactly 2 is 8 rungs; a dt at a rung boundary +-1e-9 (round-off of w_K
// far above a parallel sum's) gives one step from the rung below it; a
// restart whose rung falls below dtMin fails.
TEST(stepControl, ladderRungsBoundsAndHysteresis)
{
    emp::StepControlCoeffs c = coeffs();
    c.ladder = 8;
    const double r = std::exp2(1.0/8);
    const emp::StepVerdict accept{emp::StepDecision::accept, 0.5, 1, 0};

    // Sweep the asked dt over four factors of 2, from every rung below it
    for (int current = 1; current < 40; ++current)
    {
        for (double asked = 0.05; asked < 0.8; asked *= 1.0137)
        {
            emp::StepVerdict v = accept;
            v.dt = asked;
            int rung = current;
            v = emp::onLadder(c, v, rung);
            EXPECT_EQ(v.dt, emp::ladderValue(c, rung));
            EXPECT_EQ(v.dt, c.dtMax*std::exp2(-rung/8.0));
            EXPECT_LE(v.dt, asked);
            EXPECT_GT(v.dt*std::pow(r, 1.25)*(1 + 1e-12), asked)
                << "asked " << asked << " from rung " << current;
            if (asked < emp::ladderValue(c, current))
            {
                EXPECT_GT(v.dt*r, asked) << "a shrink goes to the rung below";
            }
        }
    }

    // Growth by exactly 2 from a rung: 8 rungs
    {
        int rung = 20;
        emp::StepVerdict v = accept;
        v.dt = 2*emp::ladderValue(c, 20);
        v = emp::onLadder(c, v, rung);
        EXPECT_EQ(rung, 12);
        EXPECT_EQ(v.dt, emp::ladderValue(c, 12));
    }

    // A dt hovering at rung 9 (round-off +-1e-9): from rung 10 it stays at
    // 10 either way (the hysteresis); from rung 9 it stays or shrinks to
    // 10, and from 10 it does not come back
    for (const double e : {-1e-9, 1e-9})
    {
        const double asked = emp::ladderValue(c, 9)*(1 + e);
        int rung = 10;
        emp::StepVerdict v = accept;
        v.dt = asked;
        emp::onLadder(c, v, rung);
        EXPECT_EQ(rung, 10) << e;
    }
    {
        int rung = 9;
        emp::StepVerdict v = accept;
        v.dt = emp::ladderValue(c, 9)*(1 - 1e-6);
        emp::onLadder(c, v, rung);
        EXPECT_EQ(rung, 10);
        v.dt = emp::ladderValue(c, 9)*std::pow(r, 0.3);
        emp::onLadder(c, v, rung);
        EXPECT_EQ(rung, 9) << "clears the rung above by 0.3 rungs: grows";
    }

    // dtMax itself is rung 0, and nothing grows above it; a dt clipped to
    // dtMax reaches rung 0 from rung 1 (the hysteresis stops at the top)
    for (const int from : {1, 3})
    {
        int rung = from;
        emp::StepVerdict v = accept;
        v.dt = c.dtMax;
        v = emp::onLadder(c, v, rung);
        EXPECT_EQ(rung, 0) << "from rung " << from;
        EXPECT_EQ(v.dt, c.dtMax);
    }
    {
        int rung = 3;
        emp::StepVerdict v = accept;
        v.dt = c.dtMax;
        v = emp::onLadder(c, v, rung);
        EXPECT_EQ(rung, 0);
        EXPECT_EQ(v.dt, c.dtMax);
    }

    // Restarts: strictly smaller; below the floor: fail, rung unchanged
    {
        int rung = 5;
        emp::StepVerdict v{emp::StepDecision::restart, 2, 0.9, 0};
        v.dt = 0.9*emp::ladderValue(c, 5);
        v = emp::onLadder(c, v, rung);
        EXPECT_EQ(v.decision, emp::StepDecision::restart);
        EXPECT_EQ(rung, 7);
        emp::StepControlCoeffs floor = c;
        floor.dtMin = 0.52;     // 0.53 passes it, its rung 0.5 does not
        rung = 7;
        v.dt = 0.53;
        v = emp::onLadder(floor, v, rung);
        EXPECT_EQ(v.decision, emp::StepDecision::fail);
        EXPECT_EQ(rung, 7);
    }

    // ladder 0: the verdict as Eq. (7.14) gives it
    {
        emp::StepControlCoeffs off = c;
        off.ladder = 0;
        int rung = 4;
        emp::StepVerdict v = accept;
        v.dt = 0.123456789;
        v = emp::onLadder(off, v, rung);
        EXPECT_EQ(v.dt, 0.123456789);
        EXPECT_EQ(rung, 4);
    }
}


// ************************************************************************* //
