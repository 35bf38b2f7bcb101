/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Particles fed through a patch during the run (patchInjector.H): the
    counts follow the Function1 of the rate with exact integer bookkeeping
    (injected + refused + carry = the rate's integral), new particles never
    overlap, a 2-rank run and a restarted run inject exactly the serial
    continuous run's particles (read from disk), and bad input stops
    naming the file and the key before anything is written.

    The case: the test box as a duct, inlet at x = 0 and outlet at x = 2
    (plain patches), walls around; a prescribed fluid, tracer particles.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include "emParticleCloud.H"
#include "IFstream.H"
#include <algorithm>
#include <cmath>
#include <sstream>
#include <map>
#include <string>
#include <vector>

using namespace emptest;

namespace
{

const char* ductBlockMesh =
    "scale 1;\n"
    "vertices ((0 0 0) (2 0 0) (2 1 0) (0 1 0)"
    " (0 0 1) (2 0 1) (2 1 1) (0 1 1));\n"
    "blocks (hex (0 1 2 3 4 5 6 7) (10 5 5) simpleGrading (1 1 1));\n"
    "boundary (\n"
    " inlet { type patch; faces ((0 4 7 3)); }\n"
    " outlet { type patch; faces ((1 2 6 5)); }\n"
    " walls { type wall; faces ((0 1 5 4) (3 7 6 2) (0 3 2 1)"
    " (4 5 6 7)); }\n"
    ");\n";

//- The duct's files: mesh, a prescribed uniform flow U0 along x, the cloud
//  (tracers, no initial particle) with the given injectors
std::map<std::string, std::pair<std::string, std::string>> ductFiles
(
    const std::string& injectors,
    const std::string& endTime,
    const std::string& writeInterval,
    const std::string& walls = "rebound; e 1",
    const std::string& extra = ""
)
{
    return
    {
        {"system/blockMeshDict", {"dictionary", ductBlockMesh}},
        {"constant/transportProperties", {"dictionary",
            "nu 1e-2; rho 1000; flow prescribed;\n"}},
        {"0/U", {"volVectorField",
            "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (0.3 0 0);\n"
            "boundaryField { inlet { type fixedValue; value uniform"
            " (0.3 0 0); } outlet { type zeroGradient; }"
            " walls { type slip; } }"}},
        {"0/p", {"volScalarField",
            "dimensions [0 2 -2 0 0 0 0];\ninternalField uniform 0;\n"
            "boundaryField { inlet { type zeroGradient; } outlet"
            " { type fixedValue; value uniform 0; }"
            " walls { type zeroGradient; } }"}},
        {"system/controlDict", {"dictionary",
            "application emParticleFoam; startFrom latestTime; startTime 0;\n"
            "stopAt endTime; endTime " + endTime + "; deltaT 0.01;\n"
            "writeControl timeStep; writeInterval " + writeInterval + ";\n"
            "writeFormat ascii; writePrecision 17; timeFormat general;\n"
            "timePrecision 10; runTimeModifiable false;\n"}},
        {"system/decomposeParDict", {"dictionary",
            "numberOfSubdomains 2; method simple;\n"
            "simpleCoeffs { n (1 2 1); delta 0.001; }\n"}},
        {"constant/emCloudProperties", {"dictionary",
            "motion tracer;\n"
            "initialParticles { radius 0.02; density 1000; charge 0;"
            " gamma 0; species 1; particles (); }\n"
            "patchInteraction { walls { type " + walls + "; }"
            " inlet { type escape; } outlet { type escape; } }\n"
            "trajectories { interval 1; }\n" + extra + "\n"
            "injectors\n{\n" + injectors + "\n}\n"}}
    };
}

//- A patch injector on the inlet: the given rate and size entries
std::string inletInjector
(
    const std::string& name,
    const std::string& rate,
    const std::string& sizes,
    const std::string& extra = ""
)
{
    return
        name + " { type patch; patch inlet; " + rate + "; U fluid;\n"
        " sizeDistribution { " + sizes + " }\n"
        " seed 7; density 1000; charge 0; gamma 0; species 1; "
      + extra + " }\n";
}

const std::string fixedSize(const std::string& d)
{
    return "type fixedValue; fixedValueDistribution { value " + d + "; }";
}

//- The injection state a time wrote (processor folder optional)
Foam::dictionary injectionState(const Foam::fileName& timeDir)
{
    Foam::IFstream is(timeDir/"uniform/lagrangian/emCloud/injection");
    return Foam::dictionary(is);
}

//- The ids of the particles a time wrote (an ascii labelField: N(...),
//  N{v} or N on a line and the values in parentheses)
std::vector<long> particleIds(const Foam::fileName& timeDir)
{
    std::vector<long> ids;
    std::string text(fileText(timeDir/"lagrangian/emCloud/id"));
    if (text.empty())
    {
        return ids;
    }
    text = text.substr(text.find('}', text.find("FoamFile")) + 1);
    std::size_t at = text.find_first_of("0123456789", text.find("*/") + 1);
    std::size_t end = 0;
    const long n = std::stol(text.substr(at), &end);
    at += end;
    const std::size_t open = text.find_first_of("({", at);
    std::istringstream is(text.substr(open + 1));
    if (text[open] == '{')
    {
        long v;
        is >> v;
        ids.assign(n, v);
        return ids;
    }
    for (long i = 0, v; i < n && is >> v; ++i)
    {
        ids.push_back(v);
    }
    return ids;
}

} // End anonymous namespace


// Two injectors on one patch: numberRate linear in time (3000 t particles
// per second: 1500 t^2 by time t) and a constant massFlowRate of 3 kg/s in
// particles of mass 1000 pi 0.04^3/6. At every step the particles drawn
// (injected + refused) are exactly floor(integral) (resp. of integral/m),
// the carry written is the rest (in [0, 1), resp. [0, m), to round-off),
// and the cloud holds one particle per id introduced.
TEST(injection, countsFollowTheRate)
{
    const double mp = 1000*M_PI/6*std::pow(0.04, 3);
    testCase tc
    (
        "injectionRates",
        ductFiles
        (
            inletInjector
            (
                "byNumber", "numberRate table ((0 0) (1 3000))",
                "type normal; normalDistribution { expectation 0.03;"
                " variance 0.01; minValue 0.02; maxValue 0.04; }"
            )
          + inletInjector
            (
                "byMass", "massFlowRate constant 3", fixedSize("0.04")
            ),
            "0.2", "1"
        )
    );
    ASSERT_EQ(runInCase(tc.dir(), "emParticleFoam"), 0)
        << fileText(tc.dir()/"log.test");

    long steps = 0;
    for (int i = 1; i <= 20; ++i)
    {
        const double t = 0.01*i;
        const Foam::fileName dir(tc.dir()/Foam::name(t));
        ASSERT_TRUE(Foam::isDir(dir)) << dir;
        const Foam::dictionary s(injectionState(dir));
        const Foam::dictionary& n = s.subDict("injectors").subDict("byNumber");
        const Foam::dictionary& m = s.subDict("injectors").subDict("byMass");

        const double drawn =
            n.get<Foam::label>("nInjected") + n.get<Foam::label>("nRefused");
        const double carry = n.get<Foam::scalar>("carry");
        EXPECT_NEAR(drawn + carry, 1500*t*t, 1e-9) << "t = " << t;
        EXPECT_EQ(drawn, std::floor(1500*t*t*(1 + 1e-12))) << "t = " << t;
        EXPECT_GE(carry, -1e-9);
        EXPECT_LT(carry, 1);

        const double mDrawn =
            (m.get<Foam::label>("nInjected") + m.get<Foam::label>("nRefused"))
           *mp;
        const double mCarry = m.get<Foam::scalar>("carry");
        EXPECT_NEAR(mDrawn + mCarry, 3*t, 1e-12) << "t = " << t;
        EXPECT_EQ
        (
            m.get<Foam::label>("nInjected") + m.get<Foam::label>("nRefused"),
            std::floor(3*t*(1 + 1e-12)/mp)
        ) << "t = " << t;
        EXPECT_GE(mCarry, -1e-9);
        EXPECT_LT(mCarry, mp);

        // Nothing leaves in 0.2 s at 0.3 m/s: one particle per id
        const long introduced = s.get<Foam::label>("nIntroduced");
        EXPECT_EQ
        (
            introduced,
            n.get<Foam::label>("nInjected") + m.get<Foam::label>("nInjected")
        );
        std::vector<long> ids(particleIds(dir));
        std::sort(ids.begin(), ids.end());
        ASSERT_EQ(long(ids.size()), introduced) << "t = " << t;
        for (std::size_t k = 0; k < ids.size(); ++k)
        {
            ASSERT_EQ(ids[k], long(k));
        }
        ++steps;
    }
    EXPECT_EQ(steps, 20);
    // The integral at the end: 60 by number, 17.9 particles by mass
    const Foam::dictionary s(injectionState(tc.dir()/"0.2"));
    EXPECT_GE(s.get<Foam::label>("nIntroduced"), 59 + 17);
}


// Particles of diameter 0.3 fed at 1000/s through the 1 x 1 inlet of a
// uniform flow: a step's ten cannot all find room, some are refused. No two
// particles ever overlap (a rigid translation keeps the distances), the
// refused are counted in the bookkeeping, and the log reports them.
TEST(injection, newParticlesNeverOverlap)
{
    testCase tc
    (
        "injectionOverlaps",
        ductFiles
        (
            inletInjector
            (
                "crowded", "numberRate constant 1000", fixedSize("0.3"),
                "maxAttempts 5;"
            ),
            "0.1", "10"
        )
    );
    ASSERT_EQ(runInCase(tc.dir(), "emParticleFoam"), 0)
        << fileText(tc.dir()/"log.test");

    const auto rows = trajectories(tc.dir(), 0.01);
    std::map<long, std::vector<std::vector<double>>> byStep;
    for (const auto& r : rows)
    {
        byStep[r.first.first].push_back(r.second);
    }
    long pairs = 0;
    double closest = 1e300;
    for (const auto& s : byStep)
    {
        const auto& x = s.second;
        for (std::size_t i = 0; i < x.size(); ++i)
        {
            for (std::size_t j = 0; j < i; ++j)
            {
                const double d = std::sqrt
                (
                    std::pow(x[i][0] - x[j][0], 2)
                  + std::pow(x[i][1] - x[j][1], 2)
                  + std::pow(x[i][2] - x[j][2], 2)
                );
                closest = std::min(closest, d);
                ++pairs;
            }
        }
    }
    std::cout << "    " << pairs << " pairs, closest centres " << closest
        << " (contact at 0.3)\n";
    EXPECT_GT(pairs, 100);
    EXPECT_GE(closest, 0.3 - 1e-12);

    const Foam::dictionary s(injectionState(tc.dir()/"0.1"));
    const Foam::dictionary& c = s.subDict("injectors").subDict("crowded");
    const Foam::label injected = c.get<Foam::label>("nInjected");
    const Foam::label refused = c.get<Foam::label>("nRefused");
    std::cout << "    injected " << injected << ", refused " << refused
        << '\n';
    EXPECT_GT(refused, 0);
    EXPECT_GE(injected, 5);
    // 1000/s over 0.1 s: every one of the 100 drawn is injected or refused
    EXPECT_EQ(injected + refused, 100);
    EXPECT_NEAR(c.get<Foam::scalar>("carry"), 0, 1e-9);
    const std::string log = fileText(tc.dir()/"log.test");
    EXPECT_NE
    (
        log.find(Foam::name(refused) + " refused"), std::string::npos
    ) << log.substr(log.size() > 2000 ? log.size() - 2000 : 0);
}


// Serial and continuous (A), 2 ranks (y split: the inlet on both) and
// restarted at 0.1 (B), serial restarted at 0.1 (C): the same particles,
// the same trajectories to 1e-12, the same injection state at the end, and
// at every step the balance introduced = in flight + deposited + escaped
// with the serial run's counts (the deposition function object).
TEST(injection, parallelAndRestartedRunsInjectTheSerialParticles)
{
    const auto files = ductFiles
    (
        inletInjector
        (
            "feed", "numberRate constant 500",
            "type normal; normalDistribution { expectation 0.06;"
            " variance 0.02; minValue 0.04; maxValue 0.1; }"
        )
      + inletInjector
        (
            "pulse", "numberRate table ((0 0) (0.05 0) (0.0501 800)"
            " (0.15 800) (0.1501 0) (1 0))", fixedSize("0.05")
        ),
        "0.2", "10", "stick", "deposition { interval 1; landings no; }"
    );
    testCase a("injectionSerial", files);
    testCase b("injectionParallelRestart", files);
    testCase c("injectionSerialRestart", files);

    // A shear flow, across the duct too: the fluid velocity each particle
    // starts with depends on where it is drawn; particles deposit on the
    // bottom wall (stick) and, from 0.17 s on, escape through the outlet
    for (const testCase* tc : {&a, &b, &c})
    {
        writeLinearField
        (
            tc->dir(), "U", "0", Foam::dimVelocity,
            Foam::vector(12, -2, 0), Foam::vector::zero,
            Foam::tensor(0, 0.4, 0.1, 0, 0, 0, 0, 0, 0)
        );
    }
    const auto halfway = [](const testCase& tc)
    {
        auto f = ductFiles("", "0.1", "10").at("system/controlDict");
        writeFoamFile(tc.dir()/"system/controlDict", f.first, f.second);
    };
    const auto full = [](const testCase& tc)
    {
        auto f = ductFiles("", "0.2", "10").at("system/controlDict");
        writeFoamFile(tc.dir()/"system/controlDict", f.first, f.second);
    };

    ASSERT_EQ(runInCase(a.dir(), "emParticleFoam"), 0)
        << fileText(a.dir()/"log.test");

    halfway(b);
    ASSERT_EQ(runParallel(b.dir(), 2), 0) << fileText(b.dir()/"log.test");
    full(b);
    ASSERT_EQ
    (
        runInCase
        (
            b.dir(),
            "mpirun --allow-run-as-root --oversubscribe -np 2"
            " emParticleFoam -parallel"
        ),
        0
    ) << fileText(b.dir()/"log.test");

    halfway(c);
    ASSERT_EQ(runInCase(c.dir(), "emParticleFoam"), 0)
        << fileText(c.dir()/"log.test");
    full(c);
    ASSERT_EQ(runInCase(c.dir(), "emParticleFoam"), 0)
        << fileText(c.dir()/"log.test");

    auto rowsA = trajectories(a.dir(), 0.01);
    for (const testCase* tc : {&b, &c})
    {
        auto rows = trajectories(tc->dir(), 0.01);
        const auto later = trajectories(tc->dir(), 0.01, "0.1");
        ASSERT_GT(later.size(), 10u) << tc->dir();
        for (const auto& r : later)
        {
            rows[r.first] = r.second;
        }
        ASSERT_EQ(rows.size(), rowsA.size()) << tc->dir();
        double worst = 0;
        for (const auto& r : rowsA)
        {
            const auto it = rows.find(r.first);
            ASSERT_TRUE(it != rows.end())
                << "step " << r.first.first << " id " << r.first.second;
            for (std::size_t k = 0; k < 6; ++k)
            {
                worst = std::max(worst, std::abs(it->second[k] - r.second[k]));
            }
        }
        std::cout << "    " << tc->dir().name() << ": " << rows.size()
            << " particle-steps, largest difference " << worst << '\n';
        EXPECT_LT(worst, 1e-12);
    }

    // The balance: introduced = in flight + deposited + escaped at every
    // step of each run (deposition.csv's 'lost' is 0), parallel and
    // restarted alike, and the same counts as the serial run's
    const auto balance = [](const Foam::fileName& file)
    {
        std::vector<std::vector<double>> rows;
        std::istringstream is(fileText(file));
        std::string line;
        std::getline(is, line);
        while (std::getline(is, line))
        {
            std::replace(line.begin(), line.end(), ',', ' ');
            std::istringstream ls(line);
            std::vector<double> r;
            double v;
            while (ls >> v)
            {
                r.push_back(v);
            }
            rows.push_back(r);
        }
        return rows;
    };
    const Foam::fileName csv("postProcessing/emCloud/0/deposition.csv");
    const auto ra = balance(a.dir()/csv);
    ASSERT_GT(ra.size(), 15u);
    EXPECT_GT(ra.back()[3], 5) << "deposited";
    EXPECT_GT(ra.back()[4], 5) << "escaped";
    for (const testCase* tc : {&a, &b, &c})
    {
        auto rows = balance(tc->dir()/csv);
        if (tc != &a)
        {
            const auto later = balance
            (
                tc->dir()/"postProcessing/emCloud/0.1/deposition.csv"
            );
            ASSERT_FALSE(later.empty()) << tc->dir();
            rows.insert(rows.end(), later.begin() + 1, later.end());
        }
        ASSERT_EQ(rows.size(), ra.size()) << tc->dir();
        for (std::size_t r = 0; r < rows.size(); ++r)
        {
            EXPECT_EQ(rows[r][5], 0) << tc->dir() << " row " << r;
            EXPECT_EQ(rows[r][1], rows[r][2] + rows[r][3] + rows[r][4]);
            for (const int k : {1, 2, 3, 4})
            {
                EXPECT_EQ(rows[r][k], ra[r][k])
                    << tc->dir() << " row " << r << " column " << k;
            }
        }
    }

    const Foam::dictionary sa(injectionState(a.dir()/"0.2"));
    EXPECT_GT(sa.get<Foam::label>("nIntroduced"), 150);
    for
    (
        const Foam::fileName& d
      : {
            b.dir()/"processor0/0.2", b.dir()/"processor1/0.2",
            c.dir()/"0.2"
        }
    )
    {
        const Foam::dictionary s(injectionState(d));
        EXPECT_EQ
        (
            s.get<Foam::label>("nIntroduced"),
            sa.get<Foam::label>("nIntroduced")
        ) << d;
        for (const Foam::word inj : {"feed", "pulse"})
        {
            const Foam::dictionary& x = s.subDict("injectors").subDict(inj);
            const Foam::dictionary& y = sa.subDict("injectors").subDict(inj);
            EXPECT_EQ(x.get<Foam::label>("nInjected"),
                y.get<Foam::label>("nInjected")) << d << ' ' << inj;
            EXPECT_NEAR(x.get<Foam::scalar>("carry"),
                y.get<Foam::scalar>("carry"), 1e-12) << d << ' ' << inj;
        }
    }
}


namespace
{

//- The message the cloud of the duct stops with ("" if none), and whether
//  the case then holds only its 0 folder
std::string injectorError(const std::string& name, const std::string& inj)
{
    testCase tc(name, ductFiles(inj, "0.2", "1"));
    foamCase c(tc.dir());
    const std::string msg = cloudError(c);
    EXPECT_FALSE(Foam::isDir(tc.dir()/"0.01")) << name;
    return msg;
}

} // End anonymous namespace


// Bad input: the message names the file and the key
TEST(injection, badInputIsRefused)
{
    struct badCase
    {
        std::string name;
        std::string injector;
        std::string key;
    };
    const std::vector<badCase> cases
    ({
        {"unknownPatch",
            "a { type patch; patch nowhere; numberRate constant 1; U fluid;"
            " sizeDistribution { " + fixedSize("0.05") + " } seed 1;"
            " density 1000; charge 0; gamma 0; species 1; }", "'patch'"},
        {"negativeRate", inletInjector
            ("a", "numberRate table ((0 10) (0.1 -1))", fixedSize("0.05")),
            "'numberRate'"},
        {"infiniteRate", inletInjector
            ("a", "massFlowRate table ((0 1) (0.1 1e300))", fixedSize("0.05")),
            "'massFlowRate'"},
        {"zeroSize", inletInjector
            ("a", "numberRate constant 1",
             "type uniform; uniformDistribution { minValue 0;"
             " maxValue 0.05; }"), "'sizeDistribution'"},
        {"negativeSize", inletInjector
            ("a", "numberRate constant 1",
             "type normal; normalDistribution { expectation 0.05;"
             " variance 0.01; minValue -0.01; maxValue 0.05; }"),
            "'sizeDistribution'"},
        {"largerThanDuct", inletInjector
            ("a", "numberRate constant 1", fixedSize("1.5")),
            "'sizeDistribution'"},
        {"bothRates", inletInjector
            ("a", "numberRate constant 1; massFlowRate constant 1",
             fixedSize("0.05")), "'massFlowRate'"},
        {"unknownVelocity", "a { type patch; patch inlet; numberRate"
            " constant 1; U wind; sizeDistribution { " + fixedSize("0.05")
          + " } seed 1; density 1000; charge 0; gamma 0; species 1; }",
            "'U'"},
        {"unknownKey", inletInjector
            ("a", "numberRate constant 1", fixedSize("0.05"), "rate 2;"),
            "rate"},
        {"unknownType", "a { type nozzle; }", "nozzle"}
    });
    for (const badCase& b : cases)
    {
        const std::string msg = injectorError("bad_" + b.name, b.injector);
        EXPECT_NE(msg.find(b.key), std::string::npos) << b.name << ": " << msg;
        // (OpenFOAM's own look-up error names the file apart)
        if (b.name != "unknownType")
        {
            EXPECT_NE(msg.find("emCloudProperties"), std::string::npos)
                << b.name << ": " << msg;
        }
    }
}


// ************************************************************************* //
