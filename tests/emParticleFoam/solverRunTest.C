/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    The emParticleFoam executable on whole cases: a restart from a written
    time reproduces the continuous run; bad input stops the run before any
    time folder is written.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include <sys/wait.h>
#include "emParticleCloud.H"
#include <map>
#include <fstream>
#include <iterator>

using namespace emptest;

namespace
{

std::pair<std::string, std::string> controlDict(const std::string& endTime)
{
    return
    {
        "dictionary",
        "application emParticleFoam; startFrom latestTime; startTime 0;\n"
        "stopAt endTime; endTime " + endTime + "; deltaT 0.05;\n"
        "writeControl timeStep; writeInterval 5; writeFormat ascii;\n"
        "writePrecision 17; timeFormat general; timePrecision 6;\n"
        "runTimeModifiable false;"
    };
}

// A decaying channel flow (no-slip walls) carrying tracers: both the fluid
// and the particles carry state across the restart
std::map<std::string, std::pair<std::string, std::string>> restartFiles
(
    const std::string& endTime
)
{
    return
    {
        {"system/controlDict", controlDict(endTime)},
        {"0/U", {"volVectorField",
            "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (0.3 0 0);\n"
            "boundaryField { left { type cyclic; } right { type cyclic; }"
            " walls { type noSlip; } }"}},
        {"constant/emCloudProperties", {"dictionary", cloudProperties
            ("tracer",
             "{ position (0.1 0.5 0.5); U (0 0 0); }\n"
             "{ position (1.5 0.15 0.3); U (0 0 0); }\n"
             "{ position (1.9 0.8 0.9); U (0 0 0); }")}}
    };
}

//- The particles of the case's latest time by id: position, velocity
std::map<Foam::label, std::pair<Foam::vector, Foam::vector>> particlesById
(
    const Foam::fileName& dir
)
{
    foamCase c(dir);
    Foam::emParticleCloud cloud(c.fluid);
    std::map<Foam::label, std::pair<Foam::vector, Foam::vector>> x;
    for (const Foam::emParticle& p : cloud)
    {
        x[p.id()] = {p.r(), p.U()};
    }
    return x;
}

} // End anonymous namespace


// Stopping at t = 0.5 and restarting to t = 1 must give what one run to
// t = 1 gives: written with 17 digits, the state round-trips exactly, so
// only round-off of the position lookup remains (1e-12). The particles
// are inertial (Stokes drag, tau_p = 0.28 s, started across the flow), so
// that their velocities are state a restart must carry: the positions
// and velocities at t = 1 agree to 1e-12, and the velocities written at
// t = 0.75, in the middle of the restarted part, are the same text.
TEST(solverRun, restartReproducesContinuousRun)
{
    const auto files = [](const std::string& endTime)
    {
        auto f = restartFiles(endTime);
        f["constant/emCloudProperties"] = {"dictionary", cloudProperties
            ("dynamic",
             "{ position (0.1 0.5 0.5); U (0 0.4 0); }\n"
             "{ position (1.5 0.15 0.3); U (0 0 0.3); }\n"
             "{ position (1.9 0.8 0.9); U (-0.2 -0.3 0); }",
             "walls { type rebound; e 1; }",
             "radius 0.05; density 2000; charge 0; gamma 0; species 1;")
          + "integration { phi 0.5; tolerance 1e-13; maxIterations 50; }\n"
            "forces { drag { law Stokes; } }\n"};
        return f;
    };
    testCase continuous("continuous", files("1"));
    ASSERT_EQ(runInCase(continuous.dir(), "emParticleFoam"), 0)
        << fileText(continuous.dir()/"log.test");

    testCase restarted("restarted", files("0.5"));
    ASSERT_EQ(runInCase(restarted.dir(), "emParticleFoam"), 0);
    ASSERT_TRUE(Foam::isDir(restarted.dir()/"0.5"/"lagrangian"/"emCloud"));
    ASSERT_FALSE(Foam::isDir(restarted.dir()/"1"));
    writeFoamFile
    (
        restarted.dir()/"system"/"controlDict",
        "dictionary",
        controlDict("1").second
    );
    ASSERT_EQ(runInCase(restarted.dir(), "emParticleFoam"), 0);

    const auto a = particlesById(continuous.dir());
    const auto b = particlesById(restarted.dir());
    ASSERT_EQ(a.size(), 3u);
    ASSERT_EQ(b.size(), 3u);
    for (const auto& ia : a)
    {
        const auto& pb = b.at(ia.first);
        EXPECT_LT(Foam::mag(ia.second.first - pb.first), 1e-12)
            << "particle " << ia.first << ": " << ia.second.first << " vs "
            << pb.first;
        EXPECT_LT(Foam::mag(ia.second.second - pb.second), 1e-12)
            << "particle " << ia.first << ": U " << ia.second.second
            << " vs " << pb.second;
    }
    const Foam::fileName mid("0.75/lagrangian/emCloud/U");
    EXPECT_FALSE(fileText(continuous.dir()/mid).empty());
    EXPECT_EQ(fileText(continuous.dir()/mid), fileText(restarted.dir()/mid));

    // The particles did move (the test is not vacuous)
    EXPECT_GT
    (
        Foam::mag(a.at(0).first - Foam::vector(0.1, 0.5, 0.5)), 0.05
    );
}


// A negative radius stops the solver with the key in the log and nothing
// written beyond the initial time
TEST(solverRun, badInputStopsBeforeWriting)
{
    auto files = restartFiles("1");
    files["constant/emCloudProperties"] = {"dictionary", cloudProperties
        ("tracer", "{ position (0.1 0.5 0.5); U (0 0 0); radius -1; }")};
    testCase bad("badInput", files);

    EXPECT_NE(runInCase(bad.dir(), "emParticleFoam"), 0);
    EXPECT_FALSE(Foam::isDir(bad.dir()/"0.25"));
    EXPECT_FALSE(Foam::isDir(bad.dir()/"1"));

    std::ifstream log((bad.dir()/"log.test").c_str());
    const std::string text
    (
        (std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>()
    );
    EXPECT_NE(text.find("'radius'"), std::string::npos) << text;
}


// timeSeriesInterval 3 in controlDict: a row every third step, and at the
// write times (every 5 steps) and the last: of the 20 steps to t = 1 the
// rows are steps 3, 5, 6, 9, 10, 12, 15, 18, 20 (t = 0.15, 0.25, ...).
TEST(solverRun, timeSeriesInterval)
{
    std::map<std::string, std::pair<std::string, std::string>> f
    (
        restartFiles("1")
    );
    f["system/controlDict"].second += "\ntimeSeriesInterval 3;";
    testCase tc("timeSeriesInterval", f);
    ASSERT_EQ(runInCase(tc.dir(), "emParticleFoam"), 0)
        << fileText(tc.dir()/"log.test");
    const auto rows = timeSeries(tc.dir());
    const std::vector<double> expected
        {0.15, 0.25, 0.3, 0.45, 0.5, 0.6, 0.75, 0.9, 1};
    ASSERT_EQ(rows.size(), expected.size());
    for (std::size_t r = 0; r < rows.size(); ++r)
    {
        EXPECT_NEAR(rows[r][0], expected[r], 1e-9) << "row " << r;
    }
}


// The utilities on a fresh case (only 0/, constant/ and system/): the
// parity report of the initial particles, not a search for fields in
// constant/; and emFDScheme --help prints its usage and exits 0.
TEST(solverRun, utilitiesOnFreshCase)
{
    testCase tc("utilitiesFresh", restartFiles("1"));
    ASSERT_EQ(runInCase(tc.dir(), "emParityRatio"), 0)
        << fileText(tc.dir()/"log.test");
    EXPECT_NE(fileText(tc.dir()/"log.test").find("Parity ratio"),
        std::string::npos) << fileText(tc.dir()/"log.test");
    EXPECT_EQ(runInCase(tc.dir(), "emFDScheme --help"), 0);
    EXPECT_NE(fileText(tc.dir()/"log.test").find("Usage: emFDScheme"),
        std::string::npos);
    // Without an input file: the usage on stderr and status 1; with an
    // input file that is not there: an error naming it
    const int status = runInCase(tc.dir(), "emFDScheme");
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << status;
    EXPECT_NE(fileText(tc.dir()/"log.test").find("Usage: emFDScheme"),
        std::string::npos) << fileText(tc.dir()/"log.test");
    EXPECT_NE(runInCase(tc.dir(), "emFDScheme noSuchInput"), 0);
    const std::string log = fileText(tc.dir()/"log.test");
    EXPECT_NE(log.find("emFDScheme: error:"), std::string::npos) << log;
    EXPECT_NE(log.find("noSuchInput"), std::string::npos) << log;
}


// ************************************************************************* //
