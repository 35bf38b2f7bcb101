/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Landing positions in a plane channel against their closed form
    (doc/verification.md, 'Channel landing'): plane Poiseuille flow
    u(y) = 6 Ubar y (H - y)/H^2 along x, particles under Stokes drag and a
    uniform drift across it at v_d, gravity's settling (v_s,
    gravityParticleForce.H) or the drift of a charge in a uniform E
    against drag (v_d = tau (q/m) E, lorentzParticleForce.H), land on the
    floor at

        x_L = x0 + 1/v_d int_0^y0 u dy + tau u(y0)
            + tau^2 v_d (u'(y0) - u'(0)),

    the integral 6 Ubar/(v_d H^2) (H y0^2/2 - y0^3/3) (the issue's
    x(y0) = int u/v_d dy) and the terms in tau = m/(6 pi mu R) the
    particle's lag behind the flow, exact for a particle released at the
    lagging velocity u + tau v_d u' + tau^2 v_d^2 u'' (then the linear
    ODE has no transient). The flow is prescribed at the cell centres and
    faces; the particles see it through cellPoint interpolation. Three
    scenes: gravity with the exponential step, gravity with the
    phi-scheme (phi 0.5), the uniform E with the exponential step.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include "emParticleCloud.H"
#include <cmath>
#include <map>
#include <sstream>

using namespace emptest;

namespace
{

typedef std::pair<std::string, std::string> foamFile;

const double rhoF = 1000, rhoP = 2000, x0 = 0.1;
const std::vector<double> heights{0.2, 0.4, 0.6, 0.8};

//- A channel scene: the flow, the particle, the drift and the integrator
struct landingScene
{
    std::string name;
    double Ubar;
    double nu;
    double R;
    //- The drift's acceleration [m/s^2]: gravity's g, or (q/m) E
    double a;
    //- gravity, or a uniform E (specific charge 1e-3 C/kg)
    bool electric;
    //- the integration dictionary's entries
    std::string integration;

    double mu() const { return nu*rhoF; }
    double tau() const { return 2.0/9.0*rhoP*R*R/mu(); }

    //- v_d: gravity's (rho_p - rho_f) g R^2 2/(9 mu), E's tau (q/m) E
    double vd() const
    {
        return electric ? tau()*a : 2.0/9.0*(rhoP - rhoF)*a*R*R/mu();
    }

    double u(const double y) const { return 6*Ubar*y*(1 - y); }
    double dudy(const double y) const { return 6*Ubar*(1 - 2*y); }
    double d2udy2() const { return -12*Ubar; }

    //- The closed form of the landing position of a particle released
    //  at y0
    double landingX(const double y0) const
    {
        const double t = tau(), v = vd();
        return
            x0 + 6*Ubar/v*(y0*y0/2 - y0*y0*y0/3) + t*u(y0)
          + t*t*v*(dudy(y0) - dudy(0));
    }
};

// Ubar = 1 cm/s, R = 0.1 mm, rho_p = 2000, mu = 2e-3 Pa s: tau = 2.2 ms,
// v_d = 1.09 cm/s (gravity: g = 9.81 less buoyancy's half; E: (q/m) E =
// 4.905 m/s^2, q/m = 1e-3 C/kg, E = 4905 V/m down y)
const landingScene gravityExponential
{
    "gravityExponential", 0.01, 2e-6, 1e-4, 9.81, false,
    "scheme exponential; tolerance 1e-13; maxIterations 50;"
};
const landingScene electricExponential
{
    "electricExponential", 0.01, 2e-6, 1e-4, 4.905, true,
    "scheme exponential; tolerance 1e-13; maxIterations 50;"
};
// The phi-scheme's error in dt shows where tau is the step's order:
// mu = 2.22e-6 Pa s, g = 0.01 m/s^2: tau = 2 s, v_d = 1 cm/s
const landingScene gravityPhi
{
    "gravityPhi", 0.01, 2.0/9.0*1e-8, 1e-4, 0.01, false,
    "scheme phi; phi 0.5; tolerance 1e-13; maxIterations 50;"
};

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

std::string particles(const landingScene& sc)
{
    std::ostringstream os;
    os.precision(17);
    const double t = sc.tau(), v = sc.vd();
    for (const double y0 : heights)
    {
        const double vx0 =
            sc.u(y0) + t*v*sc.dudy(y0) + t*t*v*v*sc.d2udy2();
        os  << "  { position (" << x0 << ' ' << y0 << " 0.125); U (" << vx0
            << ' ' << -v << " 0); }\n";
    }
    return os.str();
}

//- Write the prescribed U: u(y) at the cell centres and on every
//  non-coupled face
void writeChannelFlow(const landingScene& sc, const Foam::fileName& dir)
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
        U[celli] = Foam::vector(sc.u(c.mesh.C()[celli].y()), 0, 0);
    }
    forAll(U.boundaryField(), patchi)
    {
        const Foam::fvPatch& patch = c.mesh.boundary()[patchi];
        if (!patch.coupled())
        {
            Foam::fvPatchVectorField& pf = U.boundaryFieldRef()[patchi];
            forAll(pf, facei)
            {
                pf[facei] = Foam::vector(sc.u(patch.Cf()[facei].y()), 0, 0);
            }
        }
    }
    ASSERT_TRUE(U.write());
}

//- The scene's files but the flow, on ny cells across at step dt
std::map<std::string, foamFile> channelFiles
(
    const landingScene& sc,
    const int ny,
    const std::string& dt
)
{
    std::ostringstream nu, fields, g;
    nu.precision(17);
    nu  << "nu " << sc.nu << "; rho 1000; flow prescribed;\n";
    fields.precision(17);
    g.precision(17);
    std::string forces = "drag { law Stokes; } gravity {}";
    std::string charge = "charge 0;";
    if (sc.electric)
    {
        forces = "drag { law Stokes; } lorentz {}";
        charge = "specificCharge 1e-3;";
        fields
            << "electricField { type uniform; value constant (0 "
            << -sc.a/1e-3 << " 0); }\n";
    }
    std::ostringstream R;
    R.precision(17);
    R << "radius " << sc.R << "; density 2000; " << charge
      << " gamma 0; species 1;";
    std::map<std::string, foamFile> files
    {
        {"system/blockMeshDict", {"dictionary", channelMesh(ny)}},
        {"system/controlDict", controlDictFile("100", dt)},
        {"constant/transportProperties", {"dictionary", nu.str()}},
        {"0/p", {"volScalarField",
            "dimensions [0 2 -2 0 0 0 0];\ninternalField uniform 0;\n"
            "boundaryField { left { type cyclic; } right { type cyclic; }"
            " \"(floor|top|sides)\" { type zeroGradient; } }"}},
        {"constant/emCloudProperties", {"dictionary",
            cloudProperties
            (
                "dynamic", particles(sc),
                "floor { type stick; } \"(top|sides)\""
                " { type rebound; e 1; }",
                R.str()
            )
          + "integration { " + sc.integration + " }\n"
            "forces { " + forces + " }\n" + fields.str()
          + "fluidVelocity { interpolation cellPoint; }\n"}}
    };
    if (!sc.electric)
    {
        g << "dimensions [0 1 -2 0 0 0 0];\nvalue (0 " << -sc.a << " 0);\n";
        files["constant/g"] = {"uniformDimensionedVectorField", g.str()};
    }
    return files;
}


//- The landing x of each release height, on ny cells across at step dt
std::vector<double> landings
(
    const landingScene& sc,
    const int ny,
    const std::string& dt
)
{
    testCase tc
    (
        "channelLanding" + sc.name + std::to_string(ny) + "_" + dt,
        channelFiles(sc, ny, dt)
    );
    writeChannelFlow(sc, tc.dir());
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);
    cloud.patchInteraction().recordLandings();
    std::vector<double> x(heights.size(), -1);
    const double vd = sc.vd();
    while (c.runTime.loop() && cloud.size())
    {
        c.fluid.solve();
        cloud.evolve();
        for (const auto& l : cloud.patchInteraction().takeLandings())
        {
            x[l.id] = l.x.x();
            EXPECT_NEAR(l.t, heights[l.id]/vd, 1e-9*l.t);
        }
    }
    EXPECT_EQ(cloud.size(), 0);
    return x;
}


double largestError(const landingScene& sc, const std::vector<double>& x)
{
    double e = 0;
    for (std::size_t k = 0; k < heights.size(); ++k)
    {
        e = std::max(e, std::abs(x[k] - sc.landingX(heights[k])));
    }
    return e;
}


//- The mesh order over 8, 16, 32 cells across at step dt: 0.5
//  log2(e8/e32) of the largest landing errors; the error on 32 cells
//  into finest
double meshOrder
(
    const landingScene& sc,
    const std::string& dt,
    double& finest
)
{
    std::vector<double> errors;
    for (const int ny : {8, 16, 32})
    {
        errors.push_back(largestError(sc, landings(sc, ny, dt)));
        std::cout << "    " << sc.name << ": " << ny << " cells across, dt "
            << dt << " s: largest landing error " << errors.back()
            << " m\n";
    }
    finest = errors[2];
    return 0.5*std::log2(errors[0]/errors[2]);
}


//- The time order on 16 cells over the steps dts (each half the one
//  before): log2(c_0/c_last)/(number of changes - 1) of the largest
//  changes c of a landing between one step and the next
double timeOrder(const landingScene& sc, const std::vector<std::string>& dts)
{
    std::vector<std::vector<double>> byDt;
    for (const std::string& dt : dts)
    {
        byDt.push_back(landings(sc, 16, dt));
    }
    std::vector<double> change(dts.size() - 1, 0);
    std::ostringstream changes;
    for (std::size_t i = 0; i < change.size(); ++i)
    {
        for (std::size_t k = 0; k < heights.size(); ++k)
        {
            change[i] =
                std::max(change[i], std::abs(byDt[i][k] - byDt[i + 1][k]));
        }
        changes << (i ? ", " : "") << change[i];
    }
    const double order =
        std::log2(change.front()/change.back())/(change.size() - 1);
    std::cout << "    " << sc.name << ", 16 cells: largest landing change "
        << changes.str() << " m (dt " << dts.front() << " to "
        << dts.back() << " s): order " << order << "\n";
    return order;
}

//- An exponential-step scene: the mesh order over 8 to 32 cells (dt
//  0.5 s) and the time order over dt 1 to 0.125 s (16 cells) in
//  [1.7, 2.3], the error on 32 cells below 1 mm
void expectSecondOrderWithTheExponentialStep(const landingScene& sc)
{
    double finest = 0;
    const double mesh = meshOrder(sc, "0.5", finest);
    EXPECT_GT(mesh, 1.7);
    EXPECT_LT(mesh, 2.3);
    EXPECT_LT(finest, 1e-3);

    const double time = timeOrder(sc, {"1", "0.5", "0.25", "0.125"});
    EXPECT_GT(time, 1.7);
    EXPECT_LT(time, 2.3);
}

} // End anonymous namespace


// Gravity, the exponential step: Ubar = 1 cm/s in a channel of H = 1 m;
// R = 0.1 mm, rho_p = 2000, mu = 2e-3 Pa s: v_s = 1.09 cm/s, tau = 2.2 ms
// (h/tau = 56 to 450: the exponential step). Landings from y0 = 0.2 ..
// 0.8 m lie 0.18 .. 0.76 m downstream. Mesh: the interpolation of the
// parabola errs by O(dy^2); over 8, 16, 32 cells across (dt 0.5 s, whose
// own error is 2e-5 m) the largest landing error falls at an order 0.5
// log2(e8/e32) in [1.7, 2.3]. Time: the fluid velocity taken linear in
// time over a step is second order; on 16 cells the largest change of a
// landing between dt and dt/2 (1, 0.5, 0.25, 0.125 s) falls at an order
// in [1.7, 2.3] (single halvings scatter, 3.6 to 3.7, as steps fall
// differently on the cells' faces, where the interpolated velocity's
// gradient jumps).
TEST(channelLanding, landingPositionsConvergeToClosedForm)
{
    expectSecondOrderWithTheExponentialStep(gravityExponential);
}


// Gravity, the phi-scheme at phi = 0.5 (the trapezoidal rule: second
// order, numerics Sec. 1): tau = 2 s, v_s = 1 cm/s (g = 0.01 m/s^2,
// mu = 2.2e-6 Pa s), landings 20 to 80 s after release. Steps of 0.8,
// 0.4 and 0.2 s (h/tau = 0.4 to 0.1): the largest change of a landing
// between dt and dt/2 falls at an order in [1.7, 2.3] (2.02; from 1.6 s,
// h/tau = 0.8, the halving is not yet asymptotic: 1.46; below 0.2 s the
// changes, 1e-6 m, 2e-6 of the landing, reach the scatter of the steps'
// falls on the cells' faces: 2.7); on 32 cells at dt
// 0.1 s the largest landing error, the interpolation's, is below 1.5 mm
// (0.93 mm: the lag tau u(y) = 3 cm carries the interpolated profile's
// error further than the exponential scenes' 2 ms). The mesh's order is
// the exponential scenes'; it is not the integrator's.
TEST(channelLanding, phiSchemeLandingsConvergeAtSecondOrder)
{
    const double time =
        timeOrder(gravityPhi, {"0.8", "0.4", "0.2"});
    EXPECT_GT(time, 1.7);
    EXPECT_LT(time, 2.3);

    const double finest =
        largestError(gravityPhi, landings(gravityPhi, 32, "0.1"));
    std::cout << "    gravityPhi: 32 cells across, dt 0.1 s: largest landing"
        << " error " << finest << " m\n";
    EXPECT_LT(finest, 1.5e-3);
}


// A uniform E across the channel instead of gravity (no constant/g, no
// gravity force): a charge of q/m = 1e-3 C/kg in E = 4905 V/m drifts at
// v_d = tau (q/m) E = 1.09 cm/s against Stokes drag, gravity's v_s above:
// the same closed form with v_d, the same orders (mesh at dt 0.5 s, time
// over 1 to 0.125 s) in [1.7, 2.3], the error on 32 cells below 1 mm.
TEST(channelLanding, uniformElectricDriftLandsAtTheClosedForm)
{
    EXPECT_NEAR(electricExponential.vd(), gravityExponential.vd(),
        1e-12*gravityExponential.vd());
    expectSecondOrderWithTheExponentialStep(electricExponential);
}


// ************************************************************************* //
