/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    The stress on a wall, the fluid's and the particles' parts: OpenFOAM's
    forces function object in a plane Couette cell run by the solver (the
    fluid's traction mu U/h, with constant/transportProperties registered
    by incompressibleFluid), and the cloud's wallForces function object
    (wallForcesFunctionObject.H) for particles resting on a floor, in
    serial and on 2 ranks.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace emptest;

namespace
{

//- The numeric rows of a postProcessing file (comments and the header
//  skipped; '(', ')' and ',' read as blanks)
std::vector<std::vector<double>> rows(const Foam::fileName& path)
{
    std::vector<std::vector<double>> out;
    std::ifstream is(path);
    std::string line;
    while (std::getline(is, line))
    {
        if (line.empty() || line[0] == '#' || std::isalpha(line[0]))
        {
            continue;
        }
        std::replace_if
        (
            line.begin(), line.end(),
            [](const char c) { return c == '(' || c == ')' || c == ','; },
            ' '
        );
        std::istringstream ls(line);
        std::vector<double> row;
        double x;
        while (ls >> x)
        {
            row.push_back(x);
        }
        if (!row.empty())
        {
            out.push_back(row);
        }
    }
    return out;
}

//- A plane Couette cell: 1 x 1 (x1, x2 cyclic) x h, nz cells across the
//  gap, a fixed bottom wall and a top wall moving at (U 0 0)
std::map<std::string, std::pair<std::string, std::string>> couetteFiles
(
    const int nz,
    const double U,
    const std::string& nu
)
{
    std::ostringstream Us;
    Us.precision(17);
    Us << U;
    return
    {
        {"system/blockMeshDict", {"dictionary",
            "scale 1;\n"
            "vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0)"
            " (0 0 1) (1 0 1) (1 1 1) (0 1 1));\n"
            "blocks (hex (0 1 2 3 4 5 6 7) (2 2 " + std::to_string(nz)
          + ") simpleGrading (1 1 1));\n"
            "boundary (\n"
            " left { type cyclic; neighbourPatch right; faces ((0 4 7 3)); }\n"
            " right { type cyclic; neighbourPatch left; faces ((1 2 6 5)); }\n"
            " front { type cyclic; neighbourPatch back; faces ((0 1 5 4)); }\n"
            " back { type cyclic; neighbourPatch front; faces ((3 7 6 2)); }\n"
            " bottom { type wall; faces ((0 3 2 1)); }\n"
            " top { type wall; faces ((4 5 6 7)); }\n"
            ");\n"}},
        {"constant/transportProperties", {"dictionary",
            "nu " + nu + "; rho 1000;\n"}},
        {"0/U", {"volVectorField",
            "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (0 0 0);\n"
            "boundaryField { \"(left|right|front|back)\" { type cyclic; }"
            " bottom { type noSlip; } top { type fixedValue;"
            " value uniform (" + Us.str() + " 0 0); } }"}},
        {"0/p", {"volScalarField",
            "dimensions [0 2 -2 0 0 0 0];\ninternalField uniform 0;\n"
            "boundaryField { \"(left|right|front|back)\" { type cyclic; }"
            " \"(bottom|top)\" { type zeroGradient; } }"}},
        {"constant/emCloudProperties", {"dictionary",
            cloudProperties
            (
                "tracer", "", "\"(bottom|top)\" { type rebound; e 1; }"
            )}}
    };
}

} // End anonymous namespace


// OpenFOAM's forces function object in the solver's controlDict: it looks
// up the viscosity in the registered transportProperties (v1912's
// forces::devRhoReff: a dictionary 'transportProperties' with nu), which
// incompressibleFluid keeps on the mesh. A Couette cell (gap 1 m, 8
// cells, top wall at 0.5 m/s, nu 1 m^2/s, rho 1000 kg/m^3, PISO with the
// momentum predictor) started at rest reaches the linear profile within
// a few H^2/nu (3 s, 60 implicit steps: the slowest mode's factor after
// them is below 1e-10); the viscous force
// on the top wall is then -mu U/h A along x1 = -500 N. The finite-volume
// wall gradient is exact for the linear profile, so the mesh error is the
// solver's tolerance: within 1e-6 of it. Along x2 and x3 it is zero
// (to 1e-9 of it), and so is the pressure force along x1. Before the
// fluid is steady (the first step) the traction is larger (the profile
// is steeper at the wall): the rows follow the flow.
TEST(wallStress, forcesFunctionObjectGivesTheCouetteTraction)
{
    auto files = couetteFiles(8, 0.5, "1");
    files["system/fvSolution"] =
    {
        "dictionary",
        "solvers { p { solver PCG; preconditioner DIC; tolerance 1e-12;"
        " relTol 0; } pFinal { $p; } U { solver smoothSolver; smoother"
        " symGaussSeidel; tolerance 1e-12; relTol 0; } }\n"
        "PISO { momentumPredictor yes; nCorrectors 2;"
        " nNonOrthogonalCorrectors 0; pRefCell 0; pRefValue 0; }\n"
    };
    files["system/controlDict"] =
    {
        "dictionary",
        controlDictFile("3", "0.05").second
      + "functions { wallShear { type forces; libs (\"libforces.so\");"
        " patches (top); rho rhoInf; rhoInf 1000; CofR (0 0 0);"
        " writeControl timeStep; writeInterval 1; } }\n"
    };
    testCase tc("couetteForces", files);
    ASSERT_EQ(runInCase(tc.dir(), "emParticleFoam"), 0)
        << fileText(tc.dir()/"log.test");
    const auto f = rows(tc.dir()/"postProcessing/wallShear/0/force.dat");
    ASSERT_EQ(f.size(), 60u) << fileText(tc.dir()/"log.test");
    ASSERT_EQ(f.back().size(), 10u);
    const double mu = 1000*1.0, U = 0.5, h = 1, A = 1;
    const double exact = -mu*U/h*A;
    const std::vector<double>& last = f.back();
    std::cout << "    Couette, forces on the top wall: viscous ("
        << last[7] << ' ' << last[8] << ' ' << last[9] << ") N, pressure "
        << last[4] << " N, exact " << exact << " N; first step "
        << f.front()[7] << " N\n";
    EXPECT_NEAR(last[7], exact, 1e-6*std::abs(exact));
    EXPECT_NEAR(last[8], 0, 1e-9*std::abs(exact));
    EXPECT_NEAR(last[9], 0, 1e-9*std::abs(exact));
    EXPECT_NEAR(last[4], 0, 1e-9*std::abs(exact));
    EXPECT_NEAR(last[1], last[7], 1e-9*std::abs(exact));
    EXPECT_LT(f.front()[7], 2*exact);
}


// The particles' contact force on a wall: four particles (R 0.05 m,
// rho_p 2000 kg/m^3) under gravity g = 10 m/s^2 (-x3), in a still fluid
// of rho 1000 (F_g = m (1 - rho_f/rho_p) g = 5.236 N each, no drag),
// released just above the floor of the 2 x 1 x 1 box (spring-dashpot
// walls, e 0.3, frictionless) sliding along x1 at 0.1 m/s, two on each
// side of the processor boundary x1 = 1 (they cross it and the cyclic
// pair). After 3 s their bounces have died out (the dashpot: the normal
// oscillation decays as exp(-35 t)) and they slide on the floor:
// wallForces.csv's force on 'walls' is (0 0 -4 F_g) to 1e-6 of it, the
// four in contact, no force along the frictionless floor; the first row
// (at the start, before contact) is zero. On 2 ranks the rows equal the
// serial ones to 1e-9 of 4 F_g (the sum over processors).
TEST(wallStress, wallForcesOfParticlesRestingOnTheFloor)
{
    const double R = 0.05, Fg = 2000*4.0/3.0*M_PI*R*R*R*(1 - 0.5)*10;
    auto files = withStillFluid
    ({
        {"system/controlDict", controlDictFile("3", "0.01")},
        {"system/decomposeParDict", {"dictionary",
            "numberOfSubdomains 2; method simple;\n"
            "simpleCoeffs { n (2 1 1); delta 0.001; }\n"}},
        {"constant/g", {"uniformDimensionedVectorField",
            "dimensions [0 1 -2 0 0 0 0]; value (0 0 -10);"}},
        {"constant/emCloudProperties", {"dictionary",
            cloudProperties
            (
                "dynamic",
                "{ position (0.5 0.5 0.06); U (0.1 0 0); }\n"
                "{ position (0.8 0.3 0.055); U (0.1 0 0); }\n"
                "{ position (1.2 0.6 0.06); U (0.1 0 0); }\n"
                "{ position (1.6 0.5 0.052); U (0.1 0 0); }",
                "walls { type contact; law { model springDashpot; kn 1e4;"
                " e 0.3; } }",
                "radius 0.05; density 2000; charge 0; gamma 0; species 1;"
            )
          + "integration { phi 0.5; tolerance 1e-12; maxIterations 50;"
            " subSteps 10; }\n"
            "forces { gravity {} }\n"
            "wallForces { interval 10; }\n"}}
    });
    files["constant/transportProperties"] =
        {"dictionary", "nu 1e-2; rho 1000; flow prescribed;\n"};
    testCase serial("wallForcesSerial", files);
    testCase parallel("wallForcesRanks", files);
    ASSERT_EQ(runInCase(serial.dir(), "emParticleFoam"), 0)
        << fileText(serial.dir()/"log.test");
    ASSERT_EQ(runParallel(parallel.dir(), 2), 0)
        << fileText(parallel.dir()/"log.test");
    const auto a = rows(serial.dir()/"postProcessing/emCloud/0/wallForces.csv");
    const auto b =
        rows(parallel.dir()/"postProcessing/emCloud/0/wallForces.csv");
    ASSERT_EQ(a.size(), 31u) << fileText(serial.dir()/"log.test");
    ASSERT_EQ(a.size(), b.size());
    ASSERT_EQ(a.back().size(), 5u);
    const std::vector<double>& last = a.back();
    std::cout << "    4 particles on the floor: wall force (" << last[1]
        << ' ' << last[2] << ' ' << last[3] << ") N, " << last[4]
        << " contacts; expected -4 F_g = " << -4*Fg << " N\n";
    EXPECT_NEAR(last[3], -4*Fg, 1e-6*4*Fg);
    EXPECT_NEAR(last[1], 0, 1e-9*4*Fg);
    EXPECT_NEAR(last[2], 0, 1e-9*4*Fg);
    EXPECT_EQ(last[4], 4);
    EXPECT_EQ(a.front()[3], 0);
    double worst = 0;
    for (std::size_t r = 0; r < a.size(); ++r)
    {
        ASSERT_EQ(a[r].size(), b[r].size());
        for (std::size_t c = 0; c < a[r].size(); ++c)
        {
            worst = std::max(worst, std::abs(a[r][c] - b[r][c]));
        }
    }
    std::cout << "    serial vs 2 ranks: largest difference " << worst
        << " N\n";
    EXPECT_LT(worst, 1e-9*4*Fg);
}


// ************************************************************************* //
