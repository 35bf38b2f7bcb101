/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Fluid-particle coupling end to end (the emParticleFoam binary on small
    cases): momentum conservation of two-way coupling in a fully periodic
    box, the terminal velocity of a particle released in still fluid, and
    the staggered iteration's floor on dt.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include "emParticleCloud.H"
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>
#include <map>

using namespace emptest;

namespace
{

typedef std::pair<std::string, std::string> foamFile;

const double pi = 3.14159265358979323846;

//- Columns of timeSeries.dat (0-based): fluid and particle momentum
const int fluidMomentum = 18, particleMomentum = 21;

//- Case files for a given deltaT
typedef std::map<std::string, foamFile> caseFiles;

//- Three particles in the periodic box, one larger than a cell (its drag
//  spread over 7 cells): the end of an initialParticles dictionary
const char* const threeParticles =
    " particles (\n"
    "  { position (0.5 0.5 0.5); U (0.4 0.1 -0.2); radius 0.25; }\n"
    "  { position (1.3 0.2 0.7); U (-0.1 0.3 0.2); radius 0.05; }\n"
    "  { position (1.7 0.8 0.3); U (0.2 0 0.1); radius 0.03; }\n"
    " ); }\n";

//- Run A at deltaT 0.2 (which must restart its first step) and B started
//  with the dt A finally accepted; the largest relative difference of their
//  time series rows, the restart count excluded (HUGE_VAL if a run failed)
double restartAgainstAcceptedStart
(
    const std::string& name,
    caseFiles (*files)(const std::string& deltaT)
)
{
    testCase a(name + "A", files("0.2"));
    EXPECT_EQ(runInCase(a.dir(), "emParticleFoam"), 0)
        << fileText(a.dir()/"log.test");
    const auto rowsA = timeSeries(a.dir());
    if (rowsA.size() <= 2u || rowsA[0][4] < 1)
    {
        ADD_FAILURE() << "run A did not run, or did not restart its first step";
        return HUGE_VAL;
    }

    std::ostringstream dt;
    dt.precision(17);
    dt << rowsA[0][1];
    testCase b(name + "B", files(dt.str()));
    EXPECT_EQ(runInCase(b.dir(), "emParticleFoam"), 0)
        << fileText(b.dir()/"log.test");
    const auto rowsB = timeSeries(b.dir());
    if (rowsB.size() != rowsA.size())
    {
        ADD_FAILURE() << "A has " << rowsA.size() << " rows, B " << rowsB.size();
        return HUGE_VAL;
    }
    EXPECT_EQ(rowsB[0][4], 0);

    double worst = 0;
    for (std::size_t r = 0; r < rowsA.size(); ++r)
    {
        for (std::size_t c = 0; c < rowsA[r].size(); ++c)
        {
            if (c == 4 || c == 27)
            {
                continue;       // the restart count, the solves with them
            }
            const double scale = std::max(1e-30, std::abs(rowsA[r][c]));
            worst = std::max(worst, std::abs(rowsA[r][c] - rowsB[r][c])/scale);
        }
    }
    std::cout << "    restarts in A's first step: " << rowsA[0][4]
        << ", first dt " << rowsA[0][1] << ", largest relative difference"
        << " A - B " << worst << " over " << rowsA.size() << " steps\n";
    return worst;
}

} // End anonymous namespace


// Two-way coupling in a fully periodic box (no wall, no field): the drag
// the particles feel is given to the fluid (Eq. 6.6), so fluid plus
// particle momentum stays at its initial value. Three particles, one larger
// than a cell (its drag is spread over 7 cells), start moving in fluid at
// rest; over 0.5 s they hand over a tenth of it (more than 10 N s). The
// staggered iteration runs with TOL 1e-8. Tolerance: 1e-9 of the initial
// momentum (the pressure solver's 1e-12 and the iteration's TOL bound the
// departure; measured: a few 1e-13). Both steps: the phi-scheme (its
// phi-weighted end forces) and the exponential step (the exact integral
// of the drag along its trajectory).
TEST(coupling, twoWayConservesMomentumInPeriodicBox)
{
    const std::pair<const char*, const char*> schemes[] =
    {
        {"phi", "phi 0.5;"}, {"exponential", "scheme exponential;"}
    };
    for (const auto& choice : schemes)
    {
        const char* scheme = choice.first;
        const char* integration = choice.second;
        testCase tc
        (
            "momentum" + std::string(scheme),
            {
                {"system/blockMeshDict", {"dictionary", periodicBlockMesh}},
                {"system/controlDict", controlDictFile("0.5", "0.01")},
                {"system/fvSolution", fvSolutionFile
                (
                    "staggered { tolerance 1e-8; Kd 10; maxDeltaT 0.02; }\n"
                )},
                {"0/U", periodicField("volVectorField", "[0 1 -1 0 0 0 0]",
                    "(0 0 0)")},
                {"0/p", periodicField("volScalarField", "[0 2 -2 0 0 0 0]",
                    "0")},
                {"constant/transportProperties", {"dictionary",
                    "nu 1e-2; rho 1000;"}},
                {"constant/emCloudProperties", {"dictionary",
                    "motion dynamic; coupling twoWay;\n"
                    "integration { " + std::string(integration)
                  + " tolerance 1e-13; maxIterations 50; }\n"
                    "forces { drag { law Chow; } }\n"
                    "initialParticles { density 5000; charge 0; gamma 0;"
                    " species 1;\n"
                  + std::string(threeParticles) +
                    "patchInteraction {}\n"}}
            }
        );
        ASSERT_EQ(runInCase(tc.dir(), "emParticleFoam"), 0)
            << fileText(tc.dir()/"log.test");

        const auto rows = timeSeries(tc.dir());
        ASSERT_GT(rows.size(), 10u);
        const double m1 = 5000*4.0/3.0*pi*std::pow(0.25, 3);
        const double m2 = 5000*4.0/3.0*pi*std::pow(0.05, 3);
        const double m3 = 5000*4.0/3.0*pi*std::pow(0.03, 3);
        const double P0[3] =
        {
            m1*0.4 - m2*0.1 + m3*0.2,
            m1*0.1 + m2*0.3,
            -m1*0.2 + m2*0.2 + m3*0.1
        };
        const double P0mag =
            std::sqrt(P0[0]*P0[0] + P0[1]*P0[1] + P0[2]*P0[2]);

        double worst = 0;
        for (const auto& row : rows)
        {
            for (int d = 0; d < 3; ++d)
            {
                const double P =
                    row[fluidMomentum + d] + row[particleMomentum + d];
                worst = std::max(worst, std::abs(P - P0[d]));
            }
        }
        EXPECT_LT(worst, 1e-9*P0mag)
            << scheme << ": worst departure " << worst;

        std::cout << "    " << scheme << ": worst departure " << worst/P0mag
            << " of the initial momentum over " << rows.size() << " steps\n";

        // The exchange is not vacuous: the fluid took up a tenth of the x1
        // momentum (the large particle relaxes over m/(6 pi mu R) ~ 7 s)
        const auto& last = rows.back();
        EXPECT_GT(std::abs(last[fluidMomentum]), 0.1*std::abs(P0[0]))
            << scheme;
    }
}


// Two-way coupling of stiff light particles with the exponential step:
// rho_p/rho_f = 0.01 (rho_p = 10, R = 0.05 m and 0.03 m, mu = 10 Pa s,
// Stokes drag) with dt/tau_p = 18 and 50 at dt = 0.01 s, in the periodic
// box of fluid at rest. Physics: each particle gives the fluid its slip
// momentum within a fraction of a step and then moves with the fluid, no
// ringing. Checked: fluid plus particle momentum stays at its initial
// value to 1e-9 of it (as twoWayConservesMomentumInPeriodicBox), and
// after the first step the particles keep less than 1e-3 of their x1
// momentum (their slip falls by exp(-18) = 1.5e-8; they then move with
// the fluid of their cell, 8 kg against m_p = 5.2e-3 kg, which took up the
// rest), and it never changes sign (the phi-scheme would reverse it, by
// the factor -0.8 a step).
TEST(coupling, twoWayStiffLightParticlesConserveMomentum)
{
    testCase tc
    (
        "momentumStiff",
        {
            {"system/blockMeshDict", {"dictionary", periodicBlockMesh}},
            {"system/controlDict", controlDictFile("0.1", "0.01")},
            {"system/fvSolution", fvSolutionFile
            (
                "staggered { tolerance 1e-8; Kd 10; maxDeltaT 0.01; }\n"
            )},
            {"0/U", periodicField("volVectorField", "[0 1 -1 0 0 0 0]",
                "(0 0 0)")},
            {"0/p", periodicField("volScalarField", "[0 2 -2 0 0 0 0]",
                "0")},
            {"constant/transportProperties", {"dictionary",
                "nu 1e-2; rho 1000;"}},
            {"constant/emCloudProperties", {"dictionary",
                "motion dynamic; coupling twoWay;\n"
                "integration { scheme exponential; tolerance 1e-13;"
                " maxIterations 50; }\n"
                "forces { drag { law Stokes; } }\n"
                "initialParticles { density 10; charge 0; gamma 0;"
                " species 1;\n"
                " particles (\n"
                "  { position (0.5 0.5 0.5); U (0.4 0.1 -0.2);"
                " radius 0.05; }\n"
                "  { position (1.3 0.2 0.7); U (0.3 0.3 0.2);"
                " radius 0.03; }\n"
                " ); }\n"
                "patchInteraction {}\n"}}
        }
    );
    ASSERT_EQ(runInCase(tc.dir(), "emParticleFoam"), 0)
        << fileText(tc.dir()/"log.test");

    const auto rows = timeSeries(tc.dir());
    ASSERT_GE(rows.size(), 10u);
    const double m1 = 10*4.0/3.0*pi*std::pow(0.05, 3);
    const double m2 = 10*4.0/3.0*pi*std::pow(0.03, 3);
    const double tau2 = m2/(6*pi*10*0.03);
    ASSERT_NEAR(0.01/tau2, 50, 0.5);
    const double P0[3] =
        {m1*0.4 + m2*0.3, m1*0.1 + m2*0.3, -m1*0.2 + m2*0.2};
    const double P0mag =
        std::sqrt(P0[0]*P0[0] + P0[1]*P0[1] + P0[2]*P0[2]);

    double worst = 0;
    for (const auto& row : rows)
    {
        for (int d = 0; d < 3; ++d)
        {
            const double P =
                row[fluidMomentum + d] + row[particleMomentum + d];
            worst = std::max(worst, std::abs(P - P0[d]));
        }
        EXPECT_GE(row[particleMomentum], 0) << "t = " << row[0];
    }
    EXPECT_LT(worst, 1e-9*P0mag) << "worst departure " << worst;
    std::cout << "    worst departure " << worst/P0mag
        << " of the initial momentum over " << rows.size() << " steps,"
        << " particle momentum after the first step "
        << rows[0][particleMomentum]/P0[0] << " of the initial (x1)\n";
    EXPECT_LT(std::abs(rows[0][particleMomentum]), 1e-3*P0[0]);
}


// A particle released in still fluid under a constant force F = m s E
// reaches the drag law's terminal velocity: Stokes, v_t = F/(6 pi mu R);
// constant C_D, v_t = sqrt(2 F/(rho_f C_D pi R^2)). Fluid frozen at rest
// (flow prescribed), force along the cyclic x1. Tolerance 1e-6 relative
// (the approach is exponential / tanh: at the end time within 1e-8 / 4e-7).
TEST(coupling, terminalVelocityInStillFluid)
{
    struct lawCase { std::string law; double s, endTime, dt; };
    const double R = 0.01, rhoP = 5000, rhoF = 1000, mu = 1000*1e-2;
    const double m = rhoP*4.0/3.0*pi*R*R*R;
    for (const lawCase& lc :
        {lawCase{"Stokes", 1e-3, 0.2, 0.005}, lawCase{"constant", 0.01, 40, 0.1}})
    {
        testCase tc
        (
            "terminal" + lc.law,
            withStillFluid
            ({
                {"system/controlDict", controlDictFile
                    (std::to_string(lc.endTime), std::to_string(lc.dt))},
                {"constant/emCloudProperties", {"dictionary",
                    "motion dynamic;\n"
                    "integration { phi 0.5; tolerance 1e-13; maxIterations 50; }\n"
                    "forces { lorentz {} drag { law " + lc.law
                  + (lc.law == "constant" ? "; Cd 0.5; } }\n" : "; } }\n")
                  + "electricField { type uniform; value constant (1 0 0); }\n"
                    "initialParticles { radius 0.01; density 5000;"
                    " specificCharge " + std::to_string(lc.s) + "; gamma 0;"
                    " species 1;\n"
                    " particles ( { position (1 0.5 0.5); U (0 0 0); } ); }\n"
                    "patchInteraction { walls { type rebound; e 1; } }\n"}}
            })
        );
        foamCase c(tc.dir());
        Foam::emParticleCloud cloud(c.fluid);
        while (c.runTime.loop())
        {
            c.fluid.solve();
            cloud.evolve();
        }
        const double F = m*lc.s*1;
        const double vt = lc.law == "Stokes"
            ? F/(6*pi*mu*R)
            : std::sqrt(2*F/(rhoF*0.5*pi*R*R));
        ASSERT_EQ(cloud.size(), 1);
        const Foam::emParticle& p = *cloud.begin();
        EXPECT_NEAR(p.U().x(), vt, 1e-6*vt) << lc.law;
        EXPECT_NEAR(p.U().y(), 0, 1e-12*vt) << lc.law;
    }
}


// F(t) held from the step before (phiSchemeMotion.H): with Stokes drag and
// the Lorentz force in constant uniform fields the linearization depends
// on neither the iterate's position nor its velocity, so a particle that
// sees at t the fluid velocity it saw at the previous t + dt takes that
// step's end force. Two-way coupled in the periodic box with the fluid
// solved by the staggered iteration (the fluid velocity changes every
// step), one particle larger than a cell (the mean over 7 cells). The
// debug switch emParticleCloud makes every held force be compared with
// its linearization, bit for bit, and stop the run on a difference: the
// run must end, with forces held. With a field that changes in time
// (a table) nothing may be held: a held force would be that of the
// previous time, which the same check stops.
TEST(coupling, heldStartForcesAreTheLinearization)
{
    const std::string fields[] =
    {
        "value constant (0 0.5 0);",
        "value table ((0 (0 0 0)) (1 (0 1 0)));"
    };
    for (const std::string& E : fields)
    {
        const bool steady = E.find("table") == std::string::npos;
        caseFiles files
        {
            {"system/blockMeshDict", {"dictionary", periodicBlockMesh}},
            {"system/controlDict", controlDictFile("0.2", "0.01")},
            {"system/fvSolution", fvSolutionFile
            (
                "staggered { tolerance 1e-8; Kd 10; maxDeltaT 0.02; }\n"
            )},
            {"0/U", periodicField("volVectorField", "[0 1 -1 0 0 0 0]",
                "(0.1 0 0)")},
            {"0/p", periodicField("volScalarField", "[0 2 -2 0 0 0 0]", "0")},
            {"constant/transportProperties", {"dictionary",
                "nu 1e-2; rho 1000;"}},
            {"constant/emCloudProperties", {"dictionary",
                "motion dynamic; coupling twoWay;\n"
                "integration { phi 0.5; tolerance 1e-12; maxIterations 50; }\n"
                "forces { drag { law Stokes; } lorentz {} }\n"
                "fluidVelocity { interpolation cell; }\n"
                "electricField { type uniform; " + E + " }\n"
                "magneticField { type uniform; value constant (0 0 2); }\n"
                "initialParticles { density 5000; specificCharge 0.01;"
                " gamma 0; species 1;\n"
              + threeParticles +
                "patchInteraction {}\n"}}
        };
        files["system/controlDict"].second +=
            "DebugSwitches { emParticleCloud 1; }\n";
        testCase tc(steady ? "heldSteady" : "heldInTime", files);
        ASSERT_EQ(runInCase(tc.dir(), "emParticleFoam"), 0)
            << fileText(tc.dir()/"log.test");
        const std::string log = fileText(tc.dir()/"log.test");
        const std::pair<long, long> held = heldStartForces(log);
        if (steady)
        {
            // Every particle-step after the first can hold its force
            EXPECT_GT(held.first, 0) << log;
            EXPECT_LE(held.first, held.second - 3) << log;
            EXPECT_NE(log.find("held from the step before (checked)"),
                std::string::npos) << log;
        }
        else
        {
            EXPECT_EQ(held.first, -1) << log;
        }
        std::cout << "    E " << E << ": F(t) held for " << held.first
            << " of " << held.second << " particle-steps\n";
    }
}


// A restart restores the step's start exactly: run A starts with a dt too
// large for TOL and restarts its first step (fluid U, p, phi, the particle
// force and the particles go back to t = 0); run B starts directly with the
// dt A finally accepted. From then on the two must be the same run: every
// row of the time series equal to 1e-12 relative (a state not restored
// would differ at the size of one step's change, ~1e-2).
TEST(coupling, restartRestoresTheStepExactly)
{
    const auto files = [](const std::string& deltaT)
    {
        return caseFiles
        {
            {"system/controlDict", controlDictFile("1", deltaT)},
            {"system/fvSolution", fvSolutionFile
            (
                "staggered { tolerance 1e-5; Kd 3; maxDeltaT 0.2;"
                " minDeltaT 1e-6; }\n"
            )},
            {"constant/emCloudProperties", {"dictionary",
                "motion dynamic; coupling twoWay;\n"
                "integration { phi 0.5; tolerance 1e-13; maxIterations 50; }\n"
                "forces { drag { law Chow; } }\n"
                "initialParticles { density 3000; charge 0; gamma 0;"
                " species 1;\n"
                " particles (\n"
                "  { position (0.7 0.5 0.5); U (0.3 0.1 0); radius 0.15; }\n"
                "  { position (1.5 0.4 0.6); U (-0.2 0 0.1); radius 0.04; }\n"
                " ); }\n"
                "patchInteraction { walls { type rebound; e 1; } }\n"}}
        };
    };

    EXPECT_LT(restartAgainstAcceptedStart("restart", files), 1e-12);
}


// The same with the tangential spring's contact history: two more
// particles start 1e-5 m apart and approach, so every attempt of the
// first step has them in contact; a history not restored at a restart (or
// one committed per attempt) would carry the rejected attempt's
// displacement into the accepted one. A (restarting) and B (starting with
// A's accepted dt) agree to 1e-12 in every row.
TEST(coupling, restartRestoresTheContactHistory)
{
    const auto files = [](const std::string& deltaT)
    {
        return caseFiles
        {
            {"system/controlDict", controlDictFile("0.6", deltaT)},
            {"system/fvSolution", fvSolutionFile
            (
                "staggered { tolerance 1e-5; Kd 3; maxDeltaT 0.2;"
                " minDeltaT 1e-6; }\n"
            )},
            {"constant/emCloudProperties", {"dictionary",
                "motion dynamic; coupling twoWay;\n"
                "integration { phi 0.5; tolerance 1e-13; maxIterations 50;"
                " subSteps 20; }\n"
                "forces { drag { law Chow; } }\n"
                "pairInteractions { contact { model springDashpot; kn 500;"
                " e 0.8; } friction { model tangentialSpring; kt 300;"
                " muS 0.4; muD 0.3; } }\n"
                "initialParticles { density 3000; charge 0; gamma 0;"
                " species 1;\n"
                " particles (\n"
                "  { position (0.7 0.5 0.5); U (0.3 0.1 0); radius 0.15; }\n"
                "  { position (1.5 0.4 0.6); U (-0.2 0 0.1); radius 0.04; }\n"
                "  { position (1.2 0.5 0.2); U (0.1 0.1 0); radius 0.05; }\n"
                "  { position (1.30001 0.5 0.2); U (-0.1 -0.1 0);"
                " radius 0.05; }\n"
                " ); }\n"
                "patchInteraction { walls { type rebound; e 1; } }\n"}}
        };
    };

    EXPECT_LT(restartAgainstAcceptedStart("restartSpring", files), 1e-12);
}


// A tolerance the iteration cannot reach shrinks dt by restarts until the
// floor: the run stops with an error naming minDeltaT, before any time
// folder is written.
TEST(coupling, unreachableToleranceStopsAtDtFloor)
{
    testCase tc
    (
        "dtFloor",
        {
            {"system/controlDict", controlDictFile("1", "0.05")},
            {"system/fvSolution", fvSolutionFile
            (
                "staggered { tolerance 1e-30; Kd 3; minDeltaT 1e-3; }\n"
            )},
            {"constant/emCloudProperties", {"dictionary",
                "motion dynamic; coupling twoWay;\n"
                "integration { phi 0.5; tolerance 1e-13; maxIterations 50; }\n"
                "forces { drag { law Stokes; } }\n"
                "initialParticles { radius 0.15; density 2000; charge 0;"
                " gamma 0; species 1;\n"
                " particles ( { position (1 0.5 0.5); U (0 0.3 0); } ); }\n"
                "patchInteraction { walls { type rebound; e 1; } }\n"}}
        }
    );
    EXPECT_NE(runInCase(tc.dir(), "emParticleFoam"), 0);
    const std::string log = fileText(tc.dir()/"log.test");
    EXPECT_NE(log.find("below minDeltaT"), std::string::npos) << log;
    EXPECT_FALSE(Foam::isDir(tc.dir()/"1"));
}


// ************************************************************************* //


namespace
{

//- Columns of timeSeries.dat (0-based): K, w, fluid solves, skipped,
//  why iterated (1: the bound was above TOL), the bound of w
const int colK = 2, colW = 3, colSolves = 27, colSkipped = 28, colWhy = 29,
    colBound = 30;

//- The periodic box with the given particles and fluid density, to 0.3 s
//  at dt 0.02, TOL 1e-3; skip: the staggered dictionary's
//  skipConfirmingSolve; staggered: more of its keys
caseFiles confirmingSolveFiles
(
    const std::string& rhoFluid,
    const std::string& particles,
    const std::string& skip,
    const std::string& staggered = ""
)
{
    return
    {
        {"system/blockMeshDict", {"dictionary", periodicBlockMesh}},
        {"system/controlDict", controlDictFile("0.3", "0.02")},
        {"system/fvSolution", fvSolutionFile
        (
            "staggered { tolerance 1e-3; Kd 10; maxDeltaT 0.02;"
            " skipConfirmingSolve " + skip + "; " + staggered + "}\n"
        )},
        {"0/U", periodicField("volVectorField", "[0 1 -1 0 0 0 0]",
            "(0 0 0)")},
        {"0/p", periodicField("volScalarField", "[0 2 -2 0 0 0 0]", "0")},
        {"constant/transportProperties", {"dictionary",
            "nu 1e-2; rho " + rhoFluid + ";"}},
        {"constant/emCloudProperties", {"dictionary",
            "motion dynamic; coupling twoWay;\n"
            "integration { phi 0.5; tolerance 1e-12; maxIterations 50; }\n"
            "forces { drag { law Chow; } }\n"
            "initialParticles { density 5000; charge 0; gamma 0;"
            " species 1;\n" + particles + "patchInteraction {}\n"}}
    };
}

//- Run the box with the confirming solve skipped where the bound allows
//  and with the full iteration; their time series (a: skip, b: full)
void runSkipAndFull
(
    const std::string& name,
    const std::string& rhoFluid,
    const std::string& particles,
    std::vector<std::vector<double>>& a,
    std::vector<std::vector<double>>& b,
    const std::string& staggered = ""
)
{
    testCase ta
    (
        name + "Skip",
        confirmingSolveFiles(rhoFluid, particles, "yes", staggered)
    );
    ASSERT_EQ(runInCase(ta.dir(), "emParticleFoam"), 0)
        << fileText(ta.dir()/"log.test");
    testCase tb
    (
        name + "Full",
        confirmingSolveFiles(rhoFluid, particles, "no", staggered)
    );
    ASSERT_EQ(runInCase(tb.dir(), "emParticleFoam"), 0)
        << fileText(tb.dir()/"log.test");
    a = timeSeries(ta.dir());
    b = timeSeries(tb.dir());
    ASSERT_EQ(a.size(), b.size());
    ASSERT_GT(a.size(), 10u);
}

//- The largest difference of the particle and fluid momentum (columns
//  18-23) between two runs, relative to the largest momentum of either
double momentumDifference
(
    const std::vector<std::vector<double>>& a,
    const std::vector<std::vector<double>>& b
)
{
    double worst = 0, scale = 0;
    for (std::size_t r = 0; r < a.size(); ++r)
    {
        for (int c = fluidMomentum; c < particleMomentum + 3; ++c)
        {
            worst = std::max(worst, std::abs(a[r][c] - b[r][c]));
            scale = std::max(scale, std::abs(a[r][c]));
        }
    }
    return worst/std::max(scale, 1e-300);
}

//- The bound of w against what the solves found (a: skipping, b: the
//  full iteration): every iterate solved after a bound was computed has
//  its w_K below it, and at the first step that skipped (the runs
//  identical until then) the full iteration's w_(K+1) is below the bound
//  of the iterate skipped. Returns the number of comparisons
int expectBoundHolds
(
    const std::vector<std::vector<double>>& a,
    const std::vector<std::vector<double>>& b
)
{
    int checked = 0;
    bool skippedBefore = false;
    for (std::size_t r = 0; r < a.size(); ++r)
    {
        const auto& row = a[r];
        if (row[colWhy] == 1 && !row[colSkipped])
        {
            EXPECT_LE(row[colW], row[colBound]) << "t = " << row[0];
            ++checked;
        }
        if (row[colSkipped] && !skippedBefore)
        {
            skippedBefore = true;
            EXPECT_EQ(b[r][colK], row[colK] + 1) << "t = " << row[0];
            EXPECT_LE(b[r][colW], row[colBound]) << "t = " << row[0];
            std::cout << "    first skip at t = " << row[0] << ": bound "
                << row[colBound] << ", the full iteration's w_K+1 "
                << b[r][colW] << "\n";
            ++checked;
        }
    }
    return checked;
}

//- Ten small particles (R = 0.01 m, 0.02 kg each) started at 0.3 m/s
std::string tenParticles()
{
    std::string particles = " particles (\n";
    for (int i = 0; i < 10; ++i)
    {
        std::ostringstream p;
        p   << "  { position (" << 0.1 + 0.18*i << ' ' << 0.15 + 0.07*i
            << ' ' << 0.85 - 0.07*i << "); U (0.3 " << 0.01*i
            << " -0.1); radius 0.01; }\n";
        particles += p.str();
    }
    return particles + " ); }\n";
}

} // End anonymous namespace


// A strongly coupled scene (doc/numerics.md Sec. 13): the three particles
// of twoWayConservesMomentumInPeriodicBox (327 kg, 2.6 kg and 0.57 kg) in a
// fluid of density 1 (2 kg in the box), so that the second fluid solve of
// a step changes the fluid by more than TOL. With the confirming solve
// skipped where the bound allows, the scene still iterates (K >= 2 at
// every step after the first, the bound of w_2 above TOL), every iterate
// solved after a bound has its w_K below it, and the full iteration's w
// of the first iterate skipped is below its bound (expectBoundHolds).
// The momenta agree with the full iteration's within s TOL N_p of the
// largest, s the steps accepted without their confirming solve: each
// such step moves sum_p |v_p| and sum_f |U_f| by at most TOL of
// themselves (Sec. 13), which moves a momentum by at most TOL N_p of the
// largest (N_p = 3 particles; the fluid's one velocity per cell, its sum
// by TOL of itself), the drag damping what follows.
TEST(coupling, skipConfirmingSolveBoundHolds)
{
    std::vector<std::vector<double>> a, b;
    runSkipAndFull("strongCoupling", "1", threeParticles, a, b);
    int skipped = 0;
    for (std::size_t r = 1; r < a.size(); ++r)
    {
        EXPECT_GE(a[r][colK], 2) << "t = " << a[r][0];
        EXPECT_EQ(a[r][colWhy], 1) << "t = " << a[r][0];
        EXPECT_EQ(b[r][colWhy], 2) << "t = " << b[r][0];
        skipped += a[r][colSkipped];
    }
    EXPECT_GE(expectBoundHolds(a, b), 4);
    const double d = momentumDifference(a, b);
    EXPECT_LE(d, skipped*1e-3*3);
    std::cout << "    " << a.size() << " steps, " << skipped << " without"
        << " their confirming solve, momentum difference " << d
        << " of the largest\n";
}


// A weakly coupled scene (the rve's regime): ten small particles (R = 0.01
// m, 0.02 kg each) started at 0.3 m/s in fluid of density 1000 (2000 kg).
// After the first steps, in which the fluid starts from rest (its change
// relative to itself is large), the particles' own change makes w_1 >
// TOL while the fluid hardly moves: the bound of w_2 is below TOL and a
// step takes one fluid solve, against two of the full iteration. The
// bound holds (expectBoundHolds) and the momenta agree as in
// skipConfirmingSolveBoundHolds (N_p = 10).
TEST(coupling, skipConfirmingSolveInWeakCoupling)
{
    std::vector<std::vector<double>> a, b;
    runSkipAndFull("weakCoupling", "1000", tenParticles(), a, b);
    double solvesA = 0, solvesB = 0;
    int skipped = 0;
    const std::size_t half = a.size()/2;
    for (std::size_t r = 0; r < a.size(); ++r)
    {
        skipped += a[r][colSkipped];
        if (r >= half)
        {
            solvesA += a[r][colSolves];
            solvesB += b[r][colSolves];
        }
    }
    const double n = a.size() - half;
    EXPECT_LE(solvesA/n, 1.1);
    EXPECT_GE(solvesB/n, 1.9);
    EXPECT_GE(expectBoundHolds(a, b), 2);
    const double d = momentumDifference(a, b);
    EXPECT_LE(d, skipped*1e-3*10);
    std::cout << "    second half: fluid solves per step " << solvesA/n
        << " (full " << solvesB/n << "), " << skipped << " steps without"
        << " their confirming solve, momentum difference " << d
        << " of the largest\n";
}


// The particle part of the bound decides (doc/numerics.md Sec. 13): the
// scene of skipConfirmingSolveInWeakCoupling with wf 0, so that w_K is
// the particles' change alone and the bound of w_(K+1) its particle part
// alone, sqrt(N_p m) times the drag's response times the fluid's change
// bound over sum_p |v_p|. The fluid's change still moves the particles
// by more than TOL in the first steps (the fluid starts from rest): those
// must iterate (the bound above TOL), every iterate solved after a bound
// has its w_K below it, and the full iteration's w of the first iterate
// skipped is below its bound (expectBoundHolds). A particle part taken
// too small (0.01 of itself: measured, it then lies below the w it
// bounds) fails these.
TEST(coupling, skipConfirmingSolveParticlePartOfTheBound)
{
    std::vector<std::vector<double>> a, b;
    runSkipAndFull
    (
        "particlePartOfBound", "1000", tenParticles(), a, b, "wf 0; "
    );
    int iteratedByBound = 0, skipped = 0;
    double tightest = 0;
    for (std::size_t r = 0; r < a.size(); ++r)
    {
        skipped += a[r][colSkipped];
        if (a[r][colWhy] == 1 && !a[r][colSkipped])
        {
            ++iteratedByBound;
            tightest = std::max(tightest, a[r][colW]/a[r][colBound]);
        }
    }
    EXPECT_GE(iteratedByBound, 2);
    EXPECT_GE(skipped, 2);
    EXPECT_GE(expectBoundHolds(a, b), 3);
    std::cout << "    " << iteratedByBound << " steps iterated by the"
        << " bound (the largest w_K over its bound " << tightest << "), "
        << skipped << " skipped\n";
}


// Inexact inner fluid solves in the strongly coupled scene of
// skipConfirmingSolveBoundHolds (doc/numerics.md Sec. 15): with the full
// iteration (skipConfirmingSolve no), once with inexactInnerSolves (the
// iterates before the one the last step was accepted at solve the
// pressure to relTol 0.1 min(w_(K-1), 1)) and once without. The last
// iterate of every step is solved to the case's tolerances (its inexact
// solves fewer than its fluid solves), the steps iterate, the run takes
// at most 10 % more fluid solves than the exact one, and the momenta
// agree with the exact run's within 2 s TOL N_p of the largest, s the
// steps with an inexact iterate: an accepted iterate is the exact map of
// the one before, so either run's is within q/(1 - q) TOL of the step's
// fixed point (q <= 1/2 the iteration's contraction), whatever path led
// there; the drag damps what follows.
TEST(coupling, inexactInnerSolvesConvergeToTheFullIteration)
{
    testCase ta
    (
        "inexactStrong",
        confirmingSolveFiles
        (
            "1", threeParticles, "no", "inexactInnerSolves yes; "
        )
    );
    ASSERT_EQ(runInCase(ta.dir(), "emParticleFoam"), 0)
        << fileText(ta.dir()/"log.test");
    testCase tb
    (
        "inexactStrongExact",
        confirmingSolveFiles("1", threeParticles, "no")
    );
    ASSERT_EQ(runInCase(tb.dir(), "emParticleFoam"), 0)
        << fileText(tb.dir()/"log.test");
    const auto a = timeSeries(ta.dir()), b = timeSeries(tb.dir());
    ASSERT_GT(a.size(), 10u);
    ASSERT_EQ(a.size(), b.size());
    const int colInexact = 31;
    int steps = 0, solvesA = 0, solvesB = 0;
    for (std::size_t r = 0; r < a.size(); ++r)
    {
        EXPECT_LT(a[r][colInexact], a[r][colSolves]) << "t = " << a[r][0];
        EXPECT_TRUE(r == 0 || a[r][colK] >= 2) << "t = " << a[r][0];
        steps += a[r][colInexact] > 0;
        solvesA += a[r][colSolves];
        solvesB += b[r][colSolves];
    }
    EXPECT_GE(steps, 5) << "too few inexact iterates: a weak test";
    // and they cost no iterate of their own (measured: the same solves)
    EXPECT_LE(solvesA, 1.1*solvesB);
    const double d = momentumDifference(a, b);
    EXPECT_LE(d, 2*steps*1e-3*3);
    std::cout << "    " << a.size() << " steps, " << steps << " with an"
        << " inexact iterate; fluid solves " << solvesA << " (exact "
        << solvesB << "); momentum difference " << d << " of the largest\n";
}
