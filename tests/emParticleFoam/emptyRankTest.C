/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Ranks without particles: every collective operation (the fluid's
    solve, the particles' exchanges, the pair halo, the reductions of the
    step control) is entered by all ranks or by none, whatever each rank
    holds. One particle in the test box, decomposed on 2 ranks at x1 = 1,
    starts on processor 0 (processor 1 holds no particle, ever) and
    escapes through the wall y = 0 after about 0.25 s (both ranks empty
    for the rest of the run). Every coupling mode: a prescribed fluid, a
    solved fluid one-way and two-way, each sequential and with the
    staggered iteration, all with a contact law (the pair halo with
    nothing to send). Each parallel run must end within its time limit (a
    rank that skips a collective the other enters hangs: reported as a
    HANG by runInCase) and equal the serial run.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include "seriesDifference.H"
#include "IFstream.H"
#include <cmath>
#include <map>
#include <string>
#include <vector>

using namespace emptest;

namespace
{

struct couplingMode
{
    std::string name;
    std::string flow;       // transportProperties' flow
    std::string coupling;   // the cloud's coupling
    bool staggered;
};


std::map<std::string, std::pair<std::string, std::string>>
emptyRankCase(const couplingMode& m)
{
    auto files = withStillFluid
    ({
        {"system/controlDict", controlDictFile("0.4", "0.01")},
        {"system/fvSolution", fvSolutionFile
        (
            m.staggered
          ? "staggered { tolerance 1e-8; Kd 10; maxDeltaT 0.01; }\n"
          : ""
        )},
        {"system/decomposeParDict", {"dictionary",
            "numberOfSubdomains 2; method simple;\n"
            "simpleCoeffs { n (2 1 1); delta 0.001; }\n"}},
        {"constant/emCloudProperties", {"dictionary",
            "motion dynamic; coupling " + m.coupling + ";\n"
            "integration { phi 0.5; tolerance 1e-13; maxIterations 50; }\n"
            "forces { drag { law Chow; } }\n"
            "pairInteractions { contact { model springDashpot; kn 500;"
            " e 0.8; } }\n"
            "initialParticles { radius 0.05; density 5000; charge 0;"
            " gamma 0; species 1;\n"
            " particles ( { position (0.6 0.25 0.5); U (0.3 -1 0.1); } );"
            " }\n"
            "patchInteraction { walls { type escape; } }\n"}}
    });
    files["constant/transportProperties"] =
        {"dictionary", "nu 1e-3; rho 1000; flow " + m.flow + ";"};
    return files;
}


//- The particle count a processor's cloud marker gives at a time
int markerCount(const Foam::fileName& dir, const std::string& time)
{
    Foam::IFstream is(dir/time/"uniform/lagrangian/emCloud/cloudState");
    if (!is.good())
    {
        return -1;
    }
    const Foam::dictionary d(is);
    return d.get<Foam::label>("nParticles");
}

} // End anonymous namespace


TEST(emptyRank, everyCouplingModeEndsAndEqualsSerial)
{
    const couplingMode modes[] =
    {
        {"Prescribed", "prescribed", "oneWay", false},
        {"PrescribedStaggered", "prescribed", "oneWay", true},
        {"OneWay", "solved", "oneWay", false},
        {"OneWayStaggered", "solved", "oneWay", true},
        {"TwoWay", "solved", "twoWay", false},
        {"TwoWayStaggered", "solved", "twoWay", true}
    };
    for (const couplingMode& m : modes)
    {
        SCOPED_TRACE(m.name);
        testCase serial("emptyRank" + m.name, emptyRankCase(m));
        testCase parallel("emptyRank" + m.name + "Ranks", emptyRankCase(m));
        ASSERT_EQ(runInCase(serial.dir(), "emParticleFoam"), 0)
            << fileText(serial.dir()/"log.test");
        ASSERT_EQ(runParallel(parallel.dir(), 2, 60), 0)
            << fileText(parallel.dir()/"log.test");

        // The particle starts on processor 0 (processor 1 empty) and
        // escapes through the wall y = 0 (both empty for the rest)
        EXPECT_EQ(markerCount(parallel.dir()/"processor0", "0.4"), 0);
        EXPECT_EQ(markerCount(parallel.dir()/"processor1", "0.4"), 0);

        const auto a = timeSeries(serial.dir());
        const auto b = timeSeries(parallel.dir());
        ASSERT_EQ(a.size(), b.size());
        ASSERT_GT(a.size(), 30u);
        EXPECT_EQ(a.front()[17], 1);
        EXPECT_EQ(a.back()[17], 0) << "the particle did not escape";
        // not w_K (column 3): at convergence a round-off residual; the
        // bound of the next w_K (column 30) takes the other side's
        // coefficients across processor faces, as serial takes the
        // interior face's (doc/numerics.md Sec. 15), and is compared
        // with the skip decisions (column 28)
        const double worst = seriesDifference(a, b, {3});
        std::cout << "    " << m.name << ": serial vs 2 ranks, largest"
            << " difference " << worst << " of the column's largest over "
            << a.size() << " steps\n";
        EXPECT_LT(worst, 1e-9);
    }
}


// ************************************************************************* //
