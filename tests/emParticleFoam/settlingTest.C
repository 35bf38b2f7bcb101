/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Gravity and buoyancy (gravityParticleForce.H) through the cloud: a
    sphere released at rest in a fluid at rest under Stokes drag settles
    as v(t) = v_s (1 - exp(-t/tau_p)), v_s = 2/9 (rho_p - rho_f) g R^2/mu
    (doc/physics.md Sec. 9), for both integrators; constant/g as
    OpenFOAM's solvers read it, its absence an error naming the file.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include "emParticleCloud.H"
#include "gravityParticleForce.H"
#include <cmath>

using namespace emptest;

namespace
{

typedef std::pair<std::string, std::string> foamFile;

const double pi = 3.14159265358979323846;

foamFile gravityFile(const std::string& g)
{
    return
    {
        "uniformDimensionedVectorField",
        "dimensions [0 1 -2 0 0 0 0];\nvalue " + g + ";\n"
    };
}

//- One particle at rest in the box's centre, Stokes drag and gravity,
//  the given integration scheme
foamFile settlingCloud(const std::string& scheme)
{
    return
    {
        "dictionary",
        cloudProperties
        (
            "dynamic", "{ position (1 0.5 0.5); U (0 0 0); }",
            "walls { type rebound; e 1; }",
            "radius 1e-3; density 5000; charge 0; gamma 0; species 1;"
        )
      + "integration { scheme " + scheme
      + (scheme == "phi" ? "; phi 0.5" : "")
      + "; tolerance 1e-14; maxIterations 50; }\n"
        "forces { drag { law Stokes; } gravity {} }\n"
    };
}

//- The particle's velocity and position after endTime at step dt
std::pair<Foam::vector, Foam::vector> settle
(
    const std::string& scheme,
    const std::string& dt
)
{
    auto files = stillFluidFiles("1e-3");
    files["system/controlDict"] = controlDictFile("3e-3", dt);
    files["constant/g"] = gravityFile("(0 -9.81 0)");
    files["constant/emCloudProperties"] = settlingCloud(scheme);
    testCase tc("settling" + scheme + dt, files);
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);
    while (c.runTime.loop())
    {
        c.fluid.solve();
        cloud.evolve();
    }
    EXPECT_EQ(cloud.size(), 1);
    return {cloud.begin()->U(), cloud.begin()->position()};
}

} // End anonymous namespace


// R = 1 mm, rho_p = 5000, rho_f = 1000, mu = 1 Pa s, g = 9.81 m/s^2 down
// y: tau_p = 2/9 rho_p R^2/mu = 1.11 ms, v_s = 2/9 (rho_p - rho_f) g R^2/mu
// = 8.72 mm/s (buoyancy takes a fifth of the weight). Over t = 3 ms:
// v(t) = -v_s (1 - exp(-t/tau)), y(t) = y0 - v_s (t - tau (1 - exp(-t/tau))).
// The exponential step is exact for a constant force and linear drag: to
// round-off (1e-12 relative) at any dt. The trapezoidal phi-scheme
// (phi 0.5) multiplies the slip by (1 - h/2tau)/(1 + h/2tau) per step:
// second order, its error at dt = 1e-4 s (h/tau = 0.09) below 1e-3 of
// v_s and a quarter (within 10 %) of the error at 2e-4 s.
TEST(settling, stokesSettlingVelocityAndItsApproach)
{
    const double R = 1e-3, rhoP = 5000, rhoF = 1000, mu = 1000*1e-3;
    const double g = 9.81, t = 3e-3;
    const double tau = 2.0/9.0*rhoP*R*R/mu;
    const double vs = 2.0/9.0*(rhoP - rhoF)*g*R*R/mu;
    const double vExact = -vs*(1 - std::exp(-t/tau));
    const double yExact = 0.5 - vs*(t - tau*(1 - std::exp(-t/tau)));

    for (const std::string dt : {"1e-4", "3e-4"})
    {
        const auto s = settle("exponential", dt);
        EXPECT_NEAR(s.first.y(), vExact, 1e-12*vs) << "dt " << dt;
        EXPECT_NEAR(s.second.y(), yExact, 1e-14) << "dt " << dt;
        EXPECT_EQ(s.first.x(), 0);
        EXPECT_EQ(s.first.z(), 0);
    }

    const auto fine = settle("phi", "1e-4");
    const auto coarse = settle("phi", "2e-4");
    const double errFine = std::abs(fine.first.y() - vExact);
    const double errCoarse = std::abs(coarse.first.y() - vExact);
    std::cout << "    phi 0.5: velocity error " << errCoarse << " at dt 2e-4,"
        << " " << errFine << " at 1e-4 (ratio " << errCoarse/errFine
        << ", v_s " << vs << " m/s)\n";
    EXPECT_LT(errFine, 1e-3*vs);
    EXPECT_NEAR(errCoarse/errFine, 4, 0.4);
    EXPECT_NEAR(fine.second.y(), yExact, 1e-3*vs*t);
}


// The force's g is constant/g's value; without the file the run stops
// naming it
TEST(settling, gravityIsReadFromConstantG)
{
    auto files = stillFluidFiles("1e-3");
    files["system/controlDict"] = controlDictFile("1e-4", "1e-4");
    files["constant/g"] = gravityFile("(1 -2 3)");
    files["constant/emCloudProperties"] = settlingCloud("phi");
    {
        testCase tc("gravityRead", files);
        foamCase c(tc.dir());
        Foam::emParticleCloud cloud(c.fluid);
        const auto* f = dynamic_cast<const Foam::gravityParticleForce*>
        (
            cloud.forcePtr("gravity")
        );
        ASSERT_TRUE(f);
        EXPECT_EQ(f->g(), Foam::vector(1, -2, 3));
    }

    files.erase("constant/g");
    testCase tc("gravityMissing", files);
    foamCase c(tc.dir());
    Foam::FatalError.throwExceptions();
    const std::string msg = cloudError(c);
    EXPECT_NE(msg.find("constant/g"), std::string::npos)
        << "no error naming constant/g: '" << msg << "'";
}


// ************************************************************************* //
