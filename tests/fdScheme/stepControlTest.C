/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md)
-------------------------------------------------------------------------------
Description
    The adaptive staggered iteration of the standalone scheme (fdScheme.H
    with stepControl.H, Eq. 7.14): restarts with a smaller step when the
    tolerance is not met within K_d iterates, and a clear failure below the
    dt floor.

\*---------------------------------------------------------------------------*/

#include "fdScheme.H"
#include "testInput.H"

#include <gtest/gtest.h>
#include <string>

using namespace emp::fd;
using emp::fd::test::TestInput;

namespace
{

//- Particles relaxing in moving fluid by Chow drag (a nonlinear law, so
//  the Picard iteration has an error), a first step dt = 1 s of about ten
//  relaxation times, a small tolerance and K_d = 2. Here w_K scales as
//  about dt^2, less than the dt^(p K_d) that Eq. (7.14) assumes, so with
//  p = 2 the restarts would approach Z = 1 from above in many small
//  shrinks; p = 0.5 lets each restart overshoot to below TOL.
TestInput stiffInput()
{
    TestInput in;
    in.withParticles("4")
      .set("particleVelocity", "0.1 0 0")
      .set("fluidVelocity", "0.5 0 0")
      .set("boundaryVelocity", "0.5 0 0")
      .set("mu", "0.05")
      .set("dragLaw", "Chow")
      .set("rhoParticle", "2")
      .set("tol", "1e-6")
      .set("Kd", "2")
      .set("p", "0.5")
      .set("dt", "1")
      .set("dtMax", "1")
      .set("endTime", "100");
    return in;
}

} // End anonymous namespace


// Z_K > 1 at K = K_d: the step restarts from t with Lambda dt < dt until
// the tolerance is met; the accepted step then has Z <= 1, K <= K_d and
// dt below the first one.
TEST(fdStepControl, restartsAndShrinksWhenForced)
{
    const FDSettings s = stiffInput().settings();
    FDScheme scheme(s, randomParticles(s));
    const StepReport r = scheme.step();

    EXPECT_GE(r.restarts, 1);
    EXPECT_LE(r.restarts, 20);
    EXPECT_LT(r.dt, s.dt);
    EXPECT_LE(r.Z, 1);
    EXPECT_LE(r.K, 2);
    EXPECT_DOUBLE_EQ(scheme.time(), r.dt);
}


// The same with the floor dtMin = 0.5 s: the first restart would go below
// it, and the step fails with a message naming dtMin and what to do.
TEST(fdStepControl, failsClearlyBelowTheFloor)
{
    const FDSettings s = stiffInput().set("dtMin", "0.5").settings();
    FDScheme scheme(s, randomParticles(s));
    try
    {
        scheme.step();
        FAIL() << "no StepFailure";
    }
    catch (const StepFailure& e)
    {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("below dtMin"), std::string::npos) << msg;
        EXPECT_NE(msg.find("dtMin = 0.5"), std::string::npos) << msg;
        EXPECT_NE(msg.find("tol = 1e-06"), std::string::npos) << msg;
    }
    EXPECT_EQ(scheme.time(), 0);
}


// ************************************************************************* //
