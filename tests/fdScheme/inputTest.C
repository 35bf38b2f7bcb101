/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md)
-------------------------------------------------------------------------------
Description
    Input of the standalone scheme (inputFile.H, fdSettings.H, fdRun.H):
    every bad input stops with a message naming the file, the key and the
    valid range, before any output is written; the example inputs of the
    paper's Sec. 8 read and run.

\*---------------------------------------------------------------------------*/

#include "fdRun.H"
#include "fdScheme.H"
#include "testInput.H"

#include <gtest/gtest.h>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace emp::fd;
using emp::fd::test::TestInput;

namespace
{

//- The message of the InputError that reading in throws ("" if none)
std::string inputError(const TestInput& in)
{
    try
    {
        in.settings();
    }
    catch (const InputError& e)
    {
        return e.what();
    }
    return "";
}


//- Whether msg contains every one of parts
::testing::AssertionResult mentions
(
    const std::string& msg,
    const std::vector<std::string>& parts
)
{
    for (const std::string& p : parts)
    {
        if (msg.find(p) == std::string::npos)
        {
            return ::testing::AssertionFailure()
                << "'" << msg << "' does not mention '" << p << "'";
        }
    }
    return ::testing::AssertionSuccess();
}


bool fileExists(const std::string& name)
{
    return std::ifstream(name).good();
}

} // End anonymous namespace


TEST(fdInput, validInputReads)
{
    EXPECT_EQ(inputError(TestInput()), "");
    EXPECT_EQ(inputError(TestInput().withParticles("3")), "");
}


TEST(fdInput, missingKeyNamesFileKeyAndRange)
{
    EXPECT_TRUE
    (
        mentions
        (
            inputError(TestInput().erase("mu")),
            {"test.input", "missing key 'mu'", "(0, inf)"}
        )
    );
    EXPECT_TRUE
    (
        mentions
        (
            inputError(TestInput().withParticles("2").erase("radius")),
            {"test.input", "'radius'", "(0, inf)"}
        )
    );
}


TEST(fdInput, valueOutOfRangeNamesKeyValueAndRange)
{
    EXPECT_TRUE
    (
        mentions
        (
            inputError(TestInput().set("phi", "1.5")),
            {"test.input:", "'phi'", "1.5", "[0, 1]"}
        )
    );
    EXPECT_TRUE
    (
        mentions
        (
            inputError(TestInput().set("cells", "8 1 8")),
            {"'cells'", "[2, 4096]"}
        )
    );
    EXPECT_TRUE
    (
        mentions
        (
            inputError(TestInput().set("dtMax", "1e-4")),
            {"'dtMax'", "1e-4", "[0.001, inf)"}
        )
    );
}


TEST(fdInput, malformedValues)
{
    EXPECT_TRUE
    (
        mentions
        (
            inputError(TestInput().set("mu", "abc")),
            {"'mu'", "'abc' is not a finite number", "(0, inf)"}
        )
    );
    EXPECT_TRUE
    (
        mentions
        (
            inputError(TestInput().set("mu", "nan")),
            {"'mu'", "not a finite number"}
        )
    );
    EXPECT_TRUE
    (
        mentions
        (
            inputError(TestInput().set("boxLength", "1 1")),
            {"'boxLength'", "expected 3 numbers, found 2"}
        )
    );
    EXPECT_TRUE
    (
        mentions
        (
            inputError(TestInput().set("Kd", "2.5")),
            {"'Kd'", "not an integer", "[1, 1000]"}
        )
    );
    EXPECT_TRUE
    (
        mentions
        (
            inputError
            (
                TestInput().withParticles("1").set("dragLaw", "Newton")
            ),
            {"'dragLaw'", "'Newton'", "constant Chow Stokes"}
        )
    );
}


TEST(fdInput, unknownOrUnusedKeys)
{
    EXPECT_TRUE
    (
        mentions(inputError(TestInput().set("mU", "1")), {"'mU'", "not used"})
    );
    // Kp without a contact model is not read
    EXPECT_TRUE
    (
        mentions
        (
            inputError(TestInput().withParticles("1").set("Kp", "1")),
            {"'Kp'", "not used"}
        )
    );
}


TEST(fdInput, ambiguousOrDuplicateInput)
{
    EXPECT_TRUE
    (
        mentions
        (
            inputError(TestInput().withParticles("1").set("case", "3")),
            {"'case'", "either case (1..6) or E and B"}
        )
    );
    EXPECT_TRUE
    (
        mentions
        (
            inputError
            (
                TestInput().withParticles("1").set("chargeDensity", "1")
            ),
            {"exactly one of charge"}
        )
    );
    EXPECT_TRUE
    (
        mentions
        (
            inputError(TestInput().withParticles("1").set("friction", "on")),
            {"'friction'", "needs contactModel"}
        )
    );
    try
    {
        InputFile("mu 1\nrhoFluid 2\nmu 3\n", "dup.input");
        FAIL() << "no InputError";
    }
    catch (const InputError& e)
    {
        EXPECT_TRUE
        (
            mentions(e.what(), {"dup.input:3", "'mu' given twice", "line 1"})
        );
    }
}


// Particles too large for the periodic box (placement, neighbour search)
TEST(fdInput, particlesMustFitThePeriodicBox)
{
    EXPECT_TRUE
    (
        mentions
        (
            inputError(TestInput().withParticles("1").set("radius", "0.3")),
            {"test.input:", "'radius'", "2 (2 radius + minGap) = 1.2"}
        )
    );
    EXPECT_TRUE
    (
        mentions
        (
            inputError
            (
                TestInput().withParticles("1")
               .set("contactModel", "Hertz").set("Estar", "1e6")
               .set("radius", "0.2")
            ),
            {"'radius'", "3 (2 radius + neighbourSkin) = 1.5"}
        )
    );
}


// The paper's cases set E and B (doc/physics.md Sec. 7)
TEST(fdInput, rveCases)
{
    Eigen::Vector3d E, B;
    rveCaseFields(1, E, B);
    EXPECT_EQ(E, Eigen::Vector3d::Zero());
    EXPECT_EQ(B, Eigen::Vector3d::Zero());
    rveCaseFields(5, E, B);
    EXPECT_EQ(E, Eigen::Vector3d(0, 0, 1));
    EXPECT_EQ(B, Eigen::Vector3d(0, 0, 100));
    EXPECT_THROW(rveCaseFields(7, E, B), std::invalid_argument);
}


// runCase() checks the whole input before it creates the output file
TEST(fdInput, badInputWritesNoOutput)
{
    const std::string input = ::testing::TempDir() + "fdInputTest_bad.input";
    const std::string output = ::testing::TempDir() + "fdInputTest_bad.dat";
    std::remove(output.c_str());
    {
        std::ofstream os(input);
        os << TestInput().set("phi", "-1").text();
    }
    std::ostringstream log;
    EXPECT_THROW(runCase(input, output, log), InputError);
    EXPECT_FALSE(fileExists(output));
    EXPECT_EQ(log.str(), "");
    std::remove(input.c_str());

    EXPECT_THROW(runCase("noSuchFile.input", output, log), InputError);
    EXPECT_FALSE(fileExists(output));
}


// Both example inputs of the paper's Sec. 8 RVE read; the reduced one runs
// a few steps with every particle inside the box and finite values
TEST(fdInput, exampleInputsReadAndRun)
{
    const FDSettings full = readSettings(FD_SCHEME_DIR "/rve.input");
    EXPECT_EQ(full.cells, (std::array<int, 3>{{80, 40, 40}}));
    EXPECT_EQ(full.nParticles, 1000);
    EXPECT_EQ(full.B, Eigen::Vector3d(0, 0, 1000));

    FDSettings s = readSettings(FD_SCHEME_DIR "/rveReduced.input");
    s.endTime = 2e-3;
    FDScheme scheme(s, randomParticles(s));
    std::ostringstream os;
    const RunSummary summary = scheme.run(os);
    EXPECT_GT(summary.steps, 3);
    EXPECT_EQ(scheme.time(), 2e-3);
    for (const Eigen::Vector3d& r : scheme.particles().r)
    {
        EXPECT_TRUE(r.allFinite());
        EXPECT_TRUE((r.array() >= 0).all());
        EXPECT_TRUE((r.array() <= s.boxLength.array()).all());
    }
    EXPECT_EQ(os.str().find("nan"), std::string::npos);
    EXPECT_EQ(os.str().compare(0, 5, "# t d"), 0);
}


// ************************************************************************* //
