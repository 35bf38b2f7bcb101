/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Tracking through the mesh: uniform flow, the cyclic pair in x1, and the
    patch interactions (rebound, stick, escape) on the walls y, z = 0 and 1.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include "incompressibleFluid.H"
#include "emParticleCloud.H"
#include <cmath>

using namespace emptest;

namespace
{

//- Fluid velocity file: uniform U0 inside, slip walls
std::pair<std::string, std::string> uniformU(const std::string& U0)
{
    return
    {
        "volVectorField",
        "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform " + U0 + ";\n"
        "boundaryField { left { type cyclic; } right { type cyclic; }"
        " walls { type slip; } }"
    };
}

//- Run the solver's time loop (fluid, then particles) to endTime
void runLoop(foamCase& c, Foam::emParticleCloud& cloud)
{
    while (c.runTime.loop())
    {
        c.fluid.solve();
        cloud.evolve();
    }
}

//- Position and velocity of free flight between walls at 0 and 1 with
//  elastic reflection: the unfolded coordinate folded back (a triangle wave)
std::pair<double, double> reflected(double x0, double v, double t)
{
    const double s = x0 + v*t;
    const double k = std::floor(s);
    const bool even = (static_cast<long>(k) % 2 == 0);
    return { even ? s - k : k + 1 - s, even ? v : -v };
}

const Foam::emParticle& onlyParticle(const Foam::emParticleCloud& cloud)
{
    EXPECT_EQ(cloud.size(), 1);
    return *cloud.begin();
}

} // End anonymous namespace


// A massless tracer in a uniform flow moves with it: x(t) = x0 + U t, here
// across the cyclic pair (1.9 + 0.2*1 = 2.1 -> 0.1). The fluid stays uniform
// to the linear solvers' tolerance (1e-8), so 1e-6 bounds the position.
TEST(cloudTracking, tracerInUniformFlowLandsOnClosedForm)
{
    testCase tc
    (
        "tracerUniform",
        {
            {"0/U", uniformU("(0.2 0 0)")},
            {"constant/emCloudProperties", {"dictionary", cloudProperties
                ("tracer", "{ position (1.9 0.3 0.6); U (0 0 0); }")}}
        }
    );
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);
    runLoop(c, cloud);

    const Foam::emParticle& p = onlyParticle(cloud);
    EXPECT_NEAR(p.r().x(), 0.1, 1e-6);
    EXPECT_NEAR(p.r().y(), 0.3, 1e-6);
    EXPECT_NEAR(p.r().z(), 0.6, 1e-6);
    EXPECT_NEAR(p.U().x(), 0.2, 1e-6);
}


// A particle that crosses the cyclic pair is translated by the period and
// keeps its velocity exactly (a translation does not rotate vectors).
TEST(cloudTracking, periodicCrossingKeepsVelocity)
{
    const Foam::vector U0(0.7, 0.1, -0.05);
    testCase tc
    (
        "periodic",
        {
            {"0/U", uniformU("(0 0 0)")},
            {"constant/emCloudProperties", {"dictionary", cloudProperties
                ("ballistic", "{ position (1.8 0.5 0.5); U (0.7 0.1 -0.05); }")}}
        }
    );
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);
    runLoop(c, cloud);

    const Foam::emParticle& p = onlyParticle(cloud);
    EXPECT_EQ(p.U(), U0);
    // 1.8 + 0.7 = 2.5 -> 0.5 after one crossing; round-off of tracking
    EXPECT_NEAR(p.r().x(), 0.5, 1e-12);
    EXPECT_NEAR(p.r().y(), 0.6, 1e-12);
    EXPECT_NEAR(p.r().z(), 0.45, 1e-12);
}


// Elastic rebound, many times per step (|v2| = 23.7: 24 wall hits in 1 s,
// up to two per 0.05 s step), lands where the folded straight line says.
// A broken wall treatment would loop forever here (Alltest times out).
TEST(cloudTracking, wallHitsReboundAndDoNotHang)
{
    const double v2 = 23.7, v3 = -1.7;
    testCase tc
    (
        "rebound",
        {
            {"0/U", uniformU("(0 0 0)")},
            {"constant/emCloudProperties", {"dictionary", cloudProperties
                ("ballistic", "{ position (1 0.5 0.5); U (0.3 23.7 -1.7); }")}}
        }
    );
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);
    runLoop(c, cloud);

    const Foam::emParticle& p = onlyParticle(cloud);
    const auto y = reflected(0.5, v2, 1.0);
    const auto z = reflected(0.5, v3, 1.0);
    // Round-off accumulates over 26 reflections: 1e-9 is ample
    EXPECT_NEAR(p.r().x(), 1.3, 1e-9);
    EXPECT_NEAR(p.r().y(), y.first, 1e-9);
    EXPECT_NEAR(p.r().z(), z.first, 1e-9);
    EXPECT_NEAR(p.U().y(), y.second, 1e-12);
    EXPECT_NEAR(p.U().z(), z.second, 1e-12);
}


// Restitution e = 0.5 halves the normal velocity at the hit: from y = 0.5
// with v2 = 1 the wall y = 1 is reached at t = 0.5, then v2 = -0.5 and at
// t = 1 the particle is at y = 0.75.
TEST(cloudTracking, inelasticReboundScalesNormalVelocity)
{
    testCase tc
    (
        "inelastic",
        {
            {"0/U", uniformU("(0 0 0)")},
            {"constant/emCloudProperties", {"dictionary", cloudProperties
                ("ballistic", "{ position (1 0.5 0.5); U (0.2 1 0); }",
                 "walls { type rebound; e 0.5; }")}}
        }
    );
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);
    runLoop(c, cloud);

    const Foam::emParticle& p = onlyParticle(cloud);
    EXPECT_NEAR(p.r().y(), 0.75, 1e-12);
    EXPECT_NEAR(p.U().y(), -0.5, 1e-14);
    EXPECT_NEAR(p.U().x(), 0.2, 1e-14);
}


// A sticking wall removes the particle and records one particle and its
// mass rho 4/3 pi R^3 on the face it hit (and nowhere else).
TEST(cloudTracking, stickRemovesAndRecordsDeposition)
{
    testCase tc
    (
        "stick",
        {
            {"0/U", uniformU("(0 0 0)")},
            {"constant/emCloudProperties", {"dictionary", cloudProperties
                ("ballistic", "{ position (1.02 0.5 0.5); U (0 0 -1); }",
                 "walls { type stick; }")}}
        }
    );
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);
    runLoop(c, cloud);

    EXPECT_EQ(cloud.nTotal(), 0);
    EXPECT_EQ(cloud.patchInteraction().nDeposited(), 1);

    const auto& number =
        c.mesh.lookupObject<Foam::volScalarField>("depositedNumber");
    const auto& mass =
        c.mesh.lookupObject<Foam::volScalarField>("depositedMass");
    const Foam::label patchi = c.mesh.boundaryMesh().findPatchID("walls");
    const Foam::fvPatch& patch = c.mesh.boundary()[patchi];

    // The face hit is the z = 0 face containing (1.02, 0.5)
    Foam::label hit = -1;
    forAll(patch, facei)
    {
        if (number.boundaryField()[patchi][facei] > 0)
        {
            EXPECT_EQ(hit, -1) << "deposit on more than one face";
            hit = facei;
        }
    }
    ASSERT_GE(hit, 0);
    const Foam::vector cf = patch.Cf()[hit];
    EXPECT_NEAR(cf.z(), 0, 1e-12);
    EXPECT_NEAR(cf.x(), 1.1, 1e-12);    // cells 0.2 wide: face centre 1.1
    EXPECT_NEAR(cf.y(), 0.5, 1e-12);
    const double m = 5000*4.0/3.0*M_PI*1e-9;
    EXPECT_NEAR(mass.boundaryField()[patchi][hit], m, 1e-12*m);
}


// An escaping patch removes the particle and counts it.
TEST(cloudTracking, escapeRemovesParticle)
{
    testCase tc
    (
        "escape",
        {
            {"0/U", uniformU("(0 0 0)")},
            {"constant/emCloudProperties", {"dictionary", cloudProperties
                ("ballistic",
                 "{ position (1 0.5 0.5); U (0 1 0); }\n"
                 "{ position (1 0.5 0.2); U (0.1 0 0); }",
                 "walls { type escape; }")}}
        }
    );
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);
    runLoop(c, cloud);

    EXPECT_EQ(cloud.nTotal(), 1);
    EXPECT_EQ(cloud.patchInteraction().nEscaped(), 1);
    EXPECT_EQ(cloud.begin()->id(), 1);
}


// ************************************************************************* //
