/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Hard cases of the step control, through the real solver: a stiff
    contact that the particle iteration cannot converge at the fluid's step
    must reject the step and shrink dt, in a prescribed flow (where w_K
    says nothing) with and without the staggered iteration, and dt must
    grow back once the contact is over; the run summary (runSummary) and
    the warnings of a likely inaccurate run. doc/numerics.md Sec. 5.3.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

using namespace emptest;

namespace
{

typedef std::pair<std::string, std::string> foamFile;

//- Columns of timeSeries.dat (0-based)
const int colDt = 1, colUmin = 8, colUmax = 11, colP = 21;

//- The "key value;" entries of postProcessing/emParticleFoam/0/runSummary
//  (sub-dictionary entries as "dict.key")
std::map<std::string, double> runSummary(const Foam::fileName& dir)
{
    std::map<std::string, double> entries;
    std::istringstream text
    (
        fileText(dir/"postProcessing/emParticleFoam/0/runSummary")
    );
    const std::regex entry("^\\s*(\\w+)\\s+([-+0-9.eE]+);");
    std::string line, prefix;
    std::smatch m;
    std::string previous;
    while (std::getline(text, line))
    {
        if (line == "{")
        {
            prefix = previous + ".";
        }
        else if (line == "}")
        {
            prefix.clear();
        }
        else if (std::regex_search(line, m, entry))
        {
            entries[prefix + m[1].str()] = std::stod(m[2].str());
        }
        previous = line;
    }
    return entries;
}

//- How often 'what' occurs in the file
int count(const Foam::fileName& path, const std::string& what)
{
    const std::string text = fileText(path);
    int n = 0;
    for (auto at = text.find(what); at != std::string::npos;
         at = text.find(what, at + 1))
    {
        ++n;
    }
    return n;
}

const foamFile stillFluid
{
    "dictionary", "nu 1e-6; rho 1000; flow prescribed;\n"
};

const foamFile zeroU
{
    "volVectorField",
    "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (0 0 0);\n"
    "boundaryField { left { type cyclic; } right { type cyclic; }"
    " walls { type slip; } }"
};


//- What the head-on collision gave
struct collision
{
    int status;
    bool finite;
    double e;               // (v_b - v_a)_after/(v_a - v_b)_before
    double momentum;        // largest |P|: zero by symmetry
    double dtMin;           // smallest accepted step before t = 0.4
    double dtAfter;         // the largest step after the smallest
    std::map<std::string, double> summary;
};


//- Two particles (radius 1 mm, 5000 kg/m^3) head on at +-0.05 m/s, 1 mm
//  apart, with the overlap law's Kp 1e4: at the fluid's dt 0.05 and 5
//  sub-steps the particles would cross the whole contact in two sub-steps
//  (relative speed 0.1 m/s, h 0.01 s), far beyond what the per-particle
//  fixed point can converge on
collision headOn
(
    const std::string& name,
    const std::string& staggered,
    const int subSteps = 5
)
{
    testCase tc
    (
        name,
        {
            {"system/controlDict", controlDictFile("0.5", "0.05")},
            {"system/fvSolution", fvSolutionFile(staggered)},
            {"constant/transportProperties", stillFluid},
            {"0/U", zeroU},
            {"constant/emCloudProperties", {"dictionary",
                cloudProperties
                (
                    "dynamic",
                    "{ position (0.9985 0.5 0.5); U (0.05 0 0); }\n"
                    "{ position (1.0015 0.5 0.5); U (-0.05 0 0); }"
                )
              + "integration { phi 0.5; tolerance 1e-10; maxIterations 50;"
                " subSteps " + std::to_string(subSteps) + "; }\n"
                "forces {}\n"
                "pairInteractions { contact { model overlap; Kp 1e4;"
                " pp 2; } }\n"}}
        }
    );
    collision c{runInCase(tc.dir(), "emParticleFoam"), true, 0, 0, 1, 0, {}};
    const auto rows = timeSeries(tc.dir());
    std::size_t smallest = 0;
    for (std::size_t r = 0; r < rows.size(); ++r)
    {
        for (const double x : rows[r])
        {
            c.finite = c.finite && std::isfinite(x);
        }
        c.momentum = std::max(c.momentum, std::abs(rows[r][colP]));
        // (the last steps land on endTime in two halves)
        if (rows[r][0] < 0.4 && rows[r][colDt] < c.dtMin)
        {
            c.dtMin = rows[r][colDt];
            smallest = r;
        }
    }
    for (std::size_t r = smallest; r < rows.size(); ++r)
    {
        c.dtAfter = std::max(c.dtAfter, rows[r][colDt]);
    }
    if (!rows.empty())
    {
        c.e = (rows.back()[colUmax] - rows.back()[colUmin])/0.1;
    }
    c.summary = runSummary(tc.dir());
    return c;
}


void expectStableCollision(const collision& c)
{
    ASSERT_EQ(c.status, 0);
    EXPECT_TRUE(c.finite);

    // The overlap law is elastic: the restitution is 1 to the method's
    // error, never the gain of an unconverged step (29 before the particle
    // iteration could reject a step). The contact is over within the two
    // steps whose iteration first hears it, about ten sub-steps in all:
    // measured 0.955 (the trapezoidal rule's error at that resolution;
    // 50 sub-steps give 1 - 4e-7, below)
    EXPECT_LE(c.e, 1 + 1e-3);
    EXPECT_GE(c.e, 0.9);

    // Symmetric: the total momentum stays zero to round-off
    EXPECT_LE(c.momentum, 1e-15);

    // The particles rejected steps and shrank dt, which grew back to the
    // full 0.05 once the contact was over
    EXPECT_GE(c.summary.at("particleRejects"), 1);
    EXPECT_LT(c.dtMin, 0.05/4);
    EXPECT_DOUBLE_EQ(c.dtAfter, 0.05);
    EXPECT_EQ(c.summary.at("dtMax"), 0.05);
    EXPECT_NEAR(c.summary.at("dtMin"), c.dtMin, 1e-8*c.dtMin);
}

//- A particle of Q/m = 1 C/kg at 0.01 m/s across a uniform B along z in
//  still fluid, Lorentz force only, run to endTime; returns the case folder
Foam::fileName gyrate
(
    const std::string& name,
    const std::string& endTime,
    const std::string& deltaT,
    const std::string& B,
    const std::string& integration,
    const std::string& particles = "{ position (1 0.5 0.5); U (0.01 0 0); }"
)
{
    testCase tc
    (
        name,
        {
            {"system/controlDict", controlDictFile(endTime, deltaT)},
            {"system/fvSolution", fvSolutionFile("")},
            {"constant/transportProperties", stillFluid},
            {"0/U", zeroU},
            {"constant/emCloudProperties", {"dictionary",
                cloudProperties
                (
                    "dynamic",
                    particles,
                    "walls { type rebound; e 1; }",
                    "radius 1e-3; density 5000; specificCharge 1; gamma 0;"
                    " species 1;"
                )
              + "integration { " + integration + " }\n"
                "forces { lorentz {} }\n"
                "magneticField { type uniform; value constant (0 0 " + B
              + "); }\n"}}
        }
    );
    EXPECT_EQ(runInCase(tc.dir(), "emParticleFoam"), 0)
        << fileText(tc.dir()/"log.test");
    return tc.dir();
}

} // End anonymous namespace


// In a prescribed flow w_K is zero from the second iterate on: only the
// particles' own iteration can tell the step control that dt is too large
TEST(stepControlHardCase, stiffContactStaggeredPrescribedFlow)
{
    const collision c = headOn
    (
        "stiffContactStaggered",
        "staggered { tolerance 1e-3; Kd 10; maxDeltaT 0.05;"
        " minDeltaT 1e-7; }\n"
    );
    expectStableCollision(c);
}


// Without the staggered iteration the fixed deltaT is shortened only for
// the steps the particles cannot converge, and restored after
TEST(stepControlHardCase, stiffContactSequential)
{
    const collision c = headOn("stiffContactSequential", "");
    expectStableCollision(c);
}


// The rve's particle sub-steps (50 per fluid step): the iteration
// converges at every step (at most 11 iterates, measured), the step control
// halves dt once for the contact, and the restitution is the converged
// trapezoidal rule's, 1 - 4e-7
TEST(stepControlHardCase, stiffContactResolved)
{
    const collision c = headOn
    (
        "stiffContactResolved",
        "staggered { tolerance 1e-3; Kd 10; maxDeltaT 0.05;"
        " minDeltaT 1e-7; }\n",
        50
    );
    ASSERT_EQ(c.status, 0);
    EXPECT_TRUE(c.finite);
    EXPECT_NEAR(c.e, 1, 1e-6);
    EXPECT_LE(c.e, 1 + 1e-9);
    EXPECT_EQ(c.summary.at("particleRejects"), 0);
    EXPECT_LT(c.dtMin, 0.05);
    EXPECT_DOUBLE_EQ(c.dtAfter, 0.05);
}


// The run summary and the warning of a run that is likely inaccurate: a
// charged particle in B = 100 T with Q/m = 1 C/kg at h = 0.05 turns by
// omega h = 5 per step, far beyond what the phi-scheme resolves
TEST(stepControlHardCase, summaryAndOmegaHWarning)
{
    const Foam::fileName dir = gyrate
    (
        "omegaHWarning", "1", "0.05", "100",
        "phi 0.5; tolerance 1e-12; maxIterations 20;"
    );
    const Foam::fileName log = dir/"log.test";
    EXPECT_EQ(count(log, "Warning: omega h = 5"), 1) << fileText(log);

    const auto s = runSummary(dir);
    EXPECT_EQ(s.at("steps"), 20);
    EXPECT_EQ(s.at("startTime"), 0);
    EXPECT_EQ(s.at("time"), 1);
    EXPECT_NEAR(s.at("maxOmegaH"), 5, 5e-8);
    EXPECT_EQ(s.at("restarts"), 0);
    EXPECT_EQ(s.at("particleRejects"), 0);
    EXPECT_EQ(s.at("dtMin"), 0.05);
    EXPECT_EQ(s.at("dtMax"), 0.05);
    EXPECT_GE(s.at("maxParticleIterations"), 2);
    EXPECT_LE(s.at("maxParticleIterations"), 20);

    // The wall-time shares add up to the total
    const double parts =
        s.at("wallTime.fluid") + s.at("wallTime.particles")
      + s.at("wallTime.pairs") + s.at("wallTime.output")
      + s.at("wallTime.other");
    EXPECT_NEAR(parts, s.at("wallTime.total"), 1e-6 + 1e-6*parts);

    // The processor time of the same span (one thread: at most its wall
    // time, plus one 10 ms tick)
    ASSERT_EQ(s.count("cpuTime"), 1u);
    EXPECT_GE(s.at("cpuTime"), 0);
    EXPECT_LE(s.at("cpuTime"), s.at("wallTime.total") + 0.011);
}


// The summary's processor time is the time loop's, not the process's: 20000
// particles read from the dictionary (about 0.5 s of processor time before
// the first step, measured) and two short steps
TEST(stepControlHardCase, summaryCpuTimeLeavesOutTheStartUp)
{
    std::string particles;
    for (int i = 0; i < 20000; ++i)
    {
        particles +=
            "{ position (1 " + std::to_string(0.1 + 0.008*(i % 100))
          + " " + std::to_string(0.1 + 0.004*(i/100)) + "); U (0 0 0); }\n";
    }
    const Foam::fileName dir =
        gyrate
        (
            "cpuTime", "0.1", "0.05", "0",
            "phi 0.5; tolerance 1e-12; maxIterations 20;", particles
        );
    const auto s = runSummary(dir);
    ASSERT_EQ(s.count("cpuTime"), 1u);

    // The process's own figure, the last line OpenFOAM prints
    const std::regex executionTime("ExecutionTime = ([-+0-9.eE]+) s");
    const std::string log = fileText(dir/"log.test");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(log, m, executionTime)) << log;
    const double process = std::stod(m[1].str());
    EXPECT_GE(process - s.at("cpuTime"), 0.1)
        << "process " << process << " s, time loop " << s.at("cpuTime") << " s";
    EXPECT_LE(s.at("cpuTime"), s.at("wallTime.total") + 0.011);
}


// The wall-time split against the work it splits: the same solved fluid
// (the test box, nu 1e-2, at rest) and the same charged particle, once
// with 1 particle step per fluid step and once with 200000 (the particle
// phase made 2e5 times the work, the fluid's unchanged). The time the
// second run takes in addition must appear in its particle part and in
// no other: that the parts add up to the total says nothing of this,
// since 'other' is defined as the rest. Tolerances for a loaded machine
// (where a part of 0.01 s can take 0.15 s): at least 60 % of the added
// time in the particle part, each other part within 25 % of it (+ 0.05
// s); and the total within the run's time measured around the process.
// Measured (loaded machine): 1.4 s added, 99.7 % of it in the particle
// part
TEST(stepControlHardCase, wallTimeSplitFollowsTheWork)
{
    std::map<std::string, double> s[2];
    double measured[2];
    const int subSteps[2] = {1, 200000};
    for (int k = 0; k < 2; ++k)
    {
        testCase tc
        (
            "wallTimeSplit" + std::to_string(subSteps[k]),
            {
                {"system/controlDict", controlDictFile("1", "0.05")},
                {"system/fvSolution", fvSolutionFile("")},
                {"constant/emCloudProperties", {"dictionary",
                    cloudProperties
                    (
                        "dynamic",
                        "{ position (1 0.5 0.5); U (0.01 0 0); }",
                        "walls { type rebound; e 1; }",
                        "radius 1e-3; density 5000; specificCharge 1;"
                        " gamma 0; species 1;"
                    )
                  + "integration { phi 0.5; tolerance 1e-12;"
                    " maxIterations 20; subSteps "
                  + std::to_string(subSteps[k]) + "; }\n"
                    "forces { lorentz {} }\n"
                    "magneticField { type uniform; value constant"
                    " (0 0 1); }\n"}}
            }
        );
        const auto start = std::chrono::steady_clock::now();
        ASSERT_EQ(runInCase(tc.dir(), "emParticleFoam"), 0)
            << fileText(tc.dir()/"log.test");
        measured[k] = std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - start
        ).count();
        s[k] = runSummary(tc.dir());
        EXPECT_EQ(s[k].at("steps"), 20);
        EXPECT_LE(s[k].at("wallTime.total"), measured[k]);
    }
    const auto added = [&](const std::string& part)
    {
        return s[1].at("wallTime." + part) - s[0].at("wallTime." + part);
    };
    const double total = added("total");
    std::cout
        << "    added wall time " << total << " s: particles "
        << added("particles") << ", fluid " << added("fluid") << ", pairs "
        << added("pairs") << ", output " << added("output") << ", other "
        << added("other") << " (runs of " << measured[0] << " s and "
        << measured[1] << " s)\n";

    // The added work is large enough to be told from the noise (about
    // 0.7 s of processor time)
    ASSERT_GT(total, 0.3);
    EXPECT_GE(added("particles"), 0.6*total);
    for (const char* part : {"fluid", "pairs", "output", "other"})
    {
        EXPECT_LE(std::abs(added(part)), 0.25*total + 0.05) << part;
    }
}


// The a-posteriori error estimate (step doubling on sampled particles,
// doc/numerics.md Sec. 5.4) against the closed form: in uniform B the
// phi = 0.5 step turns v by 2 atan(omega h/2) instead of omega h, so one
// step's velocity error is |v| 2 sin(delta/2), delta = omega h -
// 2 atan(omega h/2) = 8.33e-5 at omega h = 0.1. Richardson's estimate is
// right to O(h) relative: 1 % here
TEST(stepControlHardCase, errorEstimateMatchesGyrationClosedForm)
{
    const Foam::fileName dir = gyrate
    (
        "errorEstimate", "2", "0.1", "1",
        "phi 0.5; tolerance 1e-14; maxIterations 20; errorInterval 5;"
    );
    const auto s = runSummary(dir);
    EXPECT_EQ(s.at("errorEstimates"), 4);
    const double delta = 0.1 - 2*std::atan(0.05);
    const double dv = 0.01*2*std::sin(delta/2);
    EXPECT_NEAR(s.at("maxVelocityError"), dv, 0.01*dv);

    // The position lags on the gyration circle (radius |v|/omega =
    // 0.01 m) by the same angle: R delta = dv/omega, omega = 1 rad/s
    EXPECT_NEAR(s.at("maxPositionError"), dv/1.0, 0.02*dv);

    // Summed over the 20 steps (each of the 4 samples stands for 5): the
    // phase lags of a gyration add, so the sum is the error at t = 2,
    // |v| 2 sin(20 delta/2) in velocity and R 20 delta in position
    const double dv20 = 0.01*2*std::sin(20*delta/2);
    EXPECT_NEAR(s.at("sumVelocityError"), dv20, 0.01*dv20);
    EXPECT_NEAR(s.at("sumPositionError"), 20*dv/1.0, 0.02*20*dv);
}


// ************************************************************************* //
