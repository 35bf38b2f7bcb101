/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Landing positions in a plane channel against their closed form
    (doc/verification.md, 'Channel landing'): plane Poiseuille flow
    u(y) = 6 Ubar y (H - y)/H^2 along x, particles under Stokes drag and
    gravity across it settle at v_s (gravityParticleForce.H) and land on
    the floor at

        x_L = x0 + 1/v_s int_0^y0 u dy + tau u(y0)
            + tau^2 v_s (u'(y0) - u'(0)),

    the integral 6 Ubar/(v_s H^2) (H y0^2/2 - y0^3/3) (the issue's
    x(y0) = int u/v_d dy) and the terms in tau = m/(6 pi mu R) the
    particle's lag behind the flow, exact for a particle released at the
    lagging velocity u + tau v_s u' + tau^2 v_s^2 u'' (then the linear
    ODE has no transient). The flow is prescribed at the cell centres and
    faces; the particles see it through cellPoint interpolation.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include "emParticleCloud.H"
#include <cmath>
#include <sstream>

using namespace emptest;

namespace
{

typedef std::pair<std::string, std::string> foamFile;

const double pi = 3.14159265358979323846;
const double Ubar = 0.01, nu = 2e-6, rhoF = 1000, rhoP = 2000, R = 1e-4;
const double g = 9.81, x0 = 0.1;
const double mu = nu*rhoF;
const double vs = 2.0/9.0*(rhoP - rhoF)*g*R*R/mu;
const double tau = 2.0/9.0*rhoP*R*R/mu;
const std::vector<double> heights{0.2, 0.4, 0.6, 0.8};

double u(const double y) { return 6*Ubar*y*(1 - y); }
double dudy(const double y) { return 6*Ubar*(1 - 2*y); }
const double d2udy2 = -12*Ubar;

//- The closed form of the landing position of a particle released at y0
double landingX(const double y0)
{
    return
        x0 + 6*Ubar/vs*(y0*y0/2 - y0*y0*y0/3) + tau*u(y0)
      + tau*tau*vs*(dudy(y0) - dudy(0));
}

//- The channel x in [0, 2] (cyclic), y in [0, 1] (floor, top), z in
//  [0, 0.25] (sides, one cell), ny cells across
std::string channelMesh(const int ny)
{
    return
        "scale 1;\n"
        "vertices ((0 0 0) (2 0 0) (2 1 0) (0 1 0)"
        " (0 0 0.25) (2 0 0.25) (2 1 0.25) (0 1 0.25));\n"
        "blocks (hex (0 1 2 3 4 5 6 7) (" + std::to_string(2*ny) + " "
      + std::to_string(ny) + " 1) simpleGrading (1 1 1));\n"
        "boundary (\n"
        " left { type cyclic; neighbourPatch right; faces ((0 4 7 3)); }\n"
        " right { type cyclic; neighbourPatch left; faces ((1 2 6 5)); }\n"
        " floor { type wall; faces ((0 1 5 4)); }\n"
        " top { type wall; faces ((3 7 6 2)); }\n"
        " sides { type wall; faces ((0 3 2 1) (4 5 6 7)); }\n"
        ");\n";
}

std::string particles()
{
    std::ostringstream os;
    os.precision(17);
    for (const double y0 : heights)
    {
        const double vx0 = u(y0) + tau*vs*dudy(y0) + tau*tau*vs*vs*d2udy2;
        os  << "  { position (" << x0 << ' ' << y0 << " 0.125); U (" << vx0
            << ' ' << -vs << " 0); }\n";
    }
    return os.str();
}

//- Write the prescribed U: u(y) at the cell centres and on every
//  non-coupled face
void writeChannelFlow(const Foam::fileName& dir)
{
    const meshCase c(dir);
    Foam::wordList types(c.mesh.boundary().size(), "fixedValue");
    forAll(c.mesh.boundary(), patchi)
    {
        if (c.mesh.boundary()[patchi].coupled())
        {
            types[patchi] = c.mesh.boundary()[patchi].type();
        }
    }
    Foam::volVectorField U
    (
        Foam::IOobject
        (
            "U", "0", c.mesh, Foam::IOobject::NO_READ,
            Foam::IOobject::NO_WRITE, false
        ),
        c.mesh,
        Foam::dimensionedVector(Foam::dimVelocity, Foam::Zero),
        types
    );
    forAll(U, celli)
    {
        U[celli] = Foam::vector(u(c.mesh.C()[celli].y()), 0, 0);
    }
    forAll(U.boundaryField(), patchi)
    {
        const Foam::fvPatch& patch = c.mesh.boundary()[patchi];
        if (!patch.coupled())
        {
            Foam::fvPatchVectorField& pf = U.boundaryFieldRef()[patchi];
            forAll(pf, facei)
            {
                pf[facei] = Foam::vector(u(patch.Cf()[facei].y()), 0, 0);
            }
        }
    }
    ASSERT_TRUE(U.write());
}

//- The landing x of each release height, on ny cells across at step dt
std::vector<double> landings(const int ny, const std::string& dt)
{
    testCase tc
    (
        "channelLanding" + std::to_string(ny) + "_" + dt,
        {
            {"system/blockMeshDict", {"dictionary", channelMesh(ny)}},
            {"system/controlDict", controlDictFile("100", dt)},
            {"constant/transportProperties", {"dictionary",
                "nu 2e-6; rho 1000; flow prescribed;\n"}},
            {"0/p", {"volScalarField",
                "dimensions [0 2 -2 0 0 0 0];\ninternalField uniform 0;\n"
                "boundaryField { left { type cyclic; } right { type cyclic; }"
                " \"(floor|top|sides)\" { type zeroGradient; } }"}},
            {"constant/g", {"uniformDimensionedVectorField",
                "dimensions [0 1 -2 0 0 0 0];\nvalue (0 -9.81 0);\n"}},
            {"constant/emCloudProperties", {"dictionary",
                cloudProperties
                (
                    "dynamic", particles(),
                    "floor { type stick; } \"(top|sides)\""
                    " { type rebound; e 1; }",
                    "radius 1e-4; density 2000; charge 0; gamma 0;"
                    " species 1;"
                )
              + "integration { scheme exponential; tolerance 1e-13;"
                " maxIterations 50; }\n"
                "forces { drag { law Stokes; } gravity {} }\n"
                "fluidVelocity { interpolation cellPoint; }\n"}}
        }
    );
    writeChannelFlow(tc.dir());
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);
    cloud.patchInteraction().recordLandings();
    std::vector<double> x(heights.size(), -1);
    while (c.runTime.loop() && cloud.size())
    {
        c.fluid.solve();
        cloud.evolve();
        for (const auto& l : cloud.patchInteraction().takeLandings())
        {
            x[l.id] = l.x.x();
            EXPECT_NEAR(l.t, heights[l.id]/vs, 1e-9*l.t);
        }
    }
    EXPECT_EQ(cloud.size(), 0);
    return x;
}

double largestError(const std::vector<double>& x)
{
    double e = 0;
    for (std::size_t k = 0; k < heights.size(); ++k)
    {
        e = std::max(e, std::abs(x[k] - landingX(heights[k])));
    }
    return e;
}

} // End anonymous namespace


// Ubar = 1 cm/s in a channel of H = 1 m; R = 0.1 mm, rho_p = 2000,
// mu = 2e-3 Pa s: v_s = 1.09 cm/s, tau = 2.2 ms (h/tau = 56 to 450: the
// exponential step). Landings from y0 = 0.2 .. 0.8 m lie 0.18 .. 0.76 m
// downstream. Mesh: the interpolation of the parabola errs by O(dy^2);
// over 8, 16, 32 cells across (dt 0.5 s, whose own error is 2e-5 m) the
// largest landing error falls at an order 0.5 log2(e8/e32) in
// [1.7, 2.3]. Time: the fluid velocity taken linear in time over a step
// is second order; on 16 cells the largest change of a landing between
// dt and dt/2 (1, 0.5, 0.25, 0.125 s) falls at an order in [1.7, 2.3]
// (single halvings scatter, 3.6 to 3.7, as steps fall differently on
// the cells' faces, where the interpolated velocity's gradient jumps).
TEST(channelLanding, landingPositionsConvergeToClosedForm)
{
    std::vector<double> meshErrors;
    for (const int ny : {8, 16, 32})
    {
        meshErrors.push_back(largestError(landings(ny, "0.5")));
        std::cout << "    " << ny << " cells across, dt 0.5 s: largest"
            << " landing error " << meshErrors.back() << " m\n";
    }
    const double meshOrder = 0.5*std::log2(meshErrors[0]/meshErrors[2]);
    EXPECT_GT(meshOrder, 1.7);
    EXPECT_LT(meshOrder, 2.3);
    EXPECT_LT(meshErrors[2], 1e-3);

    std::vector<std::vector<double>> byDt;
    for (const std::string dt : {"1", "0.5", "0.25", "0.125"})
    {
        byDt.push_back(landings(16, dt));
    }
    double change[3] = {0, 0, 0};
    for (int i = 0; i < 3; ++i)
    {
        for (std::size_t k = 0; k < heights.size(); ++k)
        {
            change[i] =
                std::max(change[i], std::abs(byDt[i][k] - byDt[i + 1][k]));
        }
    }
    const double timeOrder = 0.5*std::log2(change[0]/change[2]);
    std::cout << "    16 cells: largest landing change " << change[0]
        << ", " << change[1] << ", " << change[2] << " m (dt 1 -> 0.5 ->"
        << " 0.25 -> 0.125 s): order " << timeOrder << "; mesh order "
        << meshOrder << "\n";
    EXPECT_GT(timeOrder, 1.7);
    EXPECT_LT(timeOrder, 2.3);
}


// ************************************************************************* //
