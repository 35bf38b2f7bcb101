/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    A parallel run equals the serial one: two particles collide head-on
    across the processor boundary of a 2-way decomposition (x1 = 1), then
    cross the cyclic pair; the solver's time series (reduced particle
    velocity range and momentum, every step) must match to 1e-12.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>
#include <map>
#include <string>
#include <utility>

using namespace emptest;




// Induced dipoles across processors: eight particles in B = (0.01 0 0) T
// (dipoleChainCloud), pairs of them across the processor boundary x1 = 1
// and across the cyclic pair, attract head to tail and collide. Each
// processor evaluates the moments of its universe's particles at their
// positions and the pairs of its own ones (pairHalo.H, the halo's cut
// the dipole cut-off 4 x 2R): the trajectories (every 10 steps, by id)
// equal the serial run's to 1e-9, and the pairs across the boundary did
// move (particle 0 moves by more than 3 mm: 4.7 mm, its partner across
// the boundary of its own contrast 0.3, the law's 0.6 for particle 0).
// Particles 1 and 2 carry their own contrasts across the processor and
// the cyclic boundaries: the halo sends each slot's contrast.
TEST(parallel, dipolePairsAcrossProcessorsEqualSerial)
{
    const auto files = withStillFluid
    ({
        {"system/controlDict", controlDictFile("0.3", "0.01")},
        {"system/decomposeParDict", {"dictionary",
            "numberOfSubdomains 2; method simple;\n"
            "simpleCoeffs { n (2 1 1); delta 0.001; }\n"}},
        {"constant/emCloudProperties", {"dictionary", dipoleChainCloud(10)}}
    });
    testCase serial("dipoleSerial", files);
    testCase parallel("dipoleRanks", files);
    ASSERT_EQ(runInCase(serial.dir(), "emParticleFoam"), 0)
        << fileText(serial.dir()/"log.test");
    ASSERT_EQ(runParallel(parallel.dir(), 2), 0)
        << fileText(parallel.dir()/"log.test");
    const auto a = trajectories(serial.dir(), 0.01);
    const auto b = trajectories(parallel.dir(), 0.01);
    ASSERT_EQ(a.size(), 8u*4u);
    ASSERT_EQ(a.size(), b.size());
    double worst = 0;
    for (const auto& row : a)
    {
        const auto it = b.find(row.first);
        ASSERT_TRUE(it != b.end()) << "step " << row.first.first << " id "
            << row.first.second;
        for (int c = 0; c < 6; ++c)
        {
            worst = std::max(worst, std::abs(row.second[c] - it->second[c]));
        }
    }
    std::cout << "    dipoles, serial vs 2 ranks: largest difference "
        << worst << '\n';
    EXPECT_LT(worst, 1e-9);
    const auto first = a.find({0, 0});
    const auto last = a.find({30, 0});
    ASSERT_TRUE(first != a.end() && last != a.end());
    EXPECT_GT(std::abs(last->second[0] - first->second[0]), 3e-3);
}


TEST(parallel, pairContactAcrossProcessorsEqualsSerial)
{
    const auto files = withStillFluid
    ({
        {"system/controlDict", {"dictionary",
            "application emParticleFoam; startFrom startTime; startTime 0;\n"
            "stopAt endTime; endTime 1.5; deltaT 1e-3;\n"
            "writeControl runTime; writeInterval 1.5; writeFormat ascii;\n"
            "writePrecision 17; timeFormat general; timePrecision 10;\n"
            "runTimeModifiable false; logInterval 500;\n"}},
        {"system/decomposeParDict", {"dictionary",
            "numberOfSubdomains 2; method simple;\n"
            "simpleCoeffs { n (2 1 1); delta 0.001; }\n"}},
        {"constant/emCloudProperties", {"dictionary",
            cloudProperties
            (
                "dynamic",
                "{ position (0.9 0.5 0.5); U (0.1 0 0); }\n"
                "{ position (1.1 0.52 0.5); U (-0.1 0 0); }\n"
                "{ position (1.8 0.3 0.3); U (0.3 0 0); }",
                "walls { type rebound; e 1; }",
                "radius 0.05; density 1000; charge 0; gamma 0; species 1;"
            )
          // 2e-14: at 1e-14, within 3 x the update's round-off floor (16
          // eps), the iteration of one contact step can stall at
          // round-off (seen on 2 ranks with lazy tracking, whose
          // positions differ from the barycentric ones by 1e-16)
          + "integration { phi 0.5; tolerance 2e-14; maxIterations 100; }\n"
            "forces {}\n"
            "pairInteractions { contact { model overlap; Kp 1e6; pp 1; }"
            " friction { Kf 10; muS 0.3; muD 0.2; } }\n"}}
    });
    testCase serial("parallelSerial", files);
    testCase parallel("parallelRanks", files);

    ASSERT_EQ(runInCase(serial.dir(), "emParticleFoam"), 0)
        << fileText(serial.dir()/"log.test");
    ASSERT_EQ
    (
        runParallel(parallel.dir(), 2),
        0
    ) << fileText(parallel.dir()/"log.test");

    const std::string log = fileText(parallel.dir()/"log.test");
    ASSERT_NE(log.find("nProcs : 2"), std::string::npos) << log;
    ASSERT_TRUE(Foam::isDir(parallel.dir()/"processor1"));

    const auto a = timeSeries(serial.dir());
    const auto b = timeSeries(parallel.dir());
    ASSERT_EQ(a.size(), b.size());
    ASSERT_GT(a.size(), 1000u);
    double worst = 0;
    for (std::size_t r = 0; r < a.size(); ++r)
    {
        ASSERT_EQ(a[r].size(), b[r].size());
        // velocity range (columns 9-14) and particle momentum (22-24)
        for (const int c : {8, 9, 10, 11, 12, 13, 21, 22, 23})
        {
            worst = std::max(worst, std::abs(a[r][c] - b[r][c]));
        }
        ASSERT_EQ(a[r][17], 3) << "particle count at row " << r;
        ASSERT_EQ(b[r][17], 3) << "particle count at row " << r;
    }
    std::cout << "    serial vs 2 ranks: largest difference " << worst
        << " over " << a.size() << " steps\n";
    EXPECT_LT(worst, 1e-12);

    // The pair did collide: particle 0 moves backwards at the end
    EXPECT_LT(a.back()[8], -0.05);
}


// The tangential spring's contact history in parallel: an oblique
// collision across the processor boundary (x1 = 1) and one across the
// cyclic pair (x1 = 0 / 2, on the two processors), both in contact at
// the write times 0.03 and 0.06 (contact from 0.01 s to about 0.075 s). Each
// processor keeps the contacts of its own particles (pairHalo.H), and
// both contacts span the two processors: each processor's written history
// equals the serial one to 1e-12 of its largest value, and the time series
// match to 1e-12 as above.
TEST(parallel, tangentialSpringHistoryEqualsSerial)
{
    const auto files = withStillFluid
    ({
        {"system/controlDict", {"dictionary",
            "application emParticleFoam; startFrom startTime; startTime 0;\n"
            "stopAt endTime; endTime 0.12; deltaT 1e-3;\n"
            "writeControl runTime; writeInterval 0.03; writeFormat ascii;\n"
            "writePrecision 17; timeFormat general; timePrecision 10;\n"
            "runTimeModifiable false; logInterval 500;\n"}},
        {"system/decomposeParDict", {"dictionary",
            "numberOfSubdomains 2; method simple;\n"
            "simpleCoeffs { n (2 1 1); delta 0.001; }\n"}},
        {"constant/emCloudProperties", {"dictionary",
            cloudProperties
            (
                "dynamic",
                "{ position (0.949 0.5 0.5); U (0.1 0.15 0); }\n"
                "{ position (1.051 0.5 0.5); U (-0.1 -0.15 0.02); }\n"
                "{ position (0.051 0.3 0.3); U (-0.1 0 0.15); }\n"
                "{ position (1.949 0.3 0.3); U (0.1 0.02 -0.15); }",
                "walls { type rebound; e 1; }",
                "radius 0.05; density 1000; charge 0; gamma 0; species 1;"
            )
          + "integration { phi 0.5; tolerance 1e-14; maxIterations 100;"
            " subSteps 2; }\n"
            "forces {}\n"
            "pairInteractions { contact { model springDashpot; kn 500;"
            " e 0.8; } friction { model tangentialSpring; kt 300;"
            " etat 0.5; muS 0.4; muD 0.3; } }\n"}}
    });
    testCase serial("parallelSpringSerial", files);
    testCase parallel("parallelSpringRanks", files);
    ASSERT_EQ(runInCase(serial.dir(), "emParticleFoam"), 0)
        << fileText(serial.dir()/"log.test");
    ASSERT_EQ(runParallel(parallel.dir(), 2), 0)
        << fileText(parallel.dir()/"log.test");

    const auto a = timeSeries(serial.dir());
    const auto b = timeSeries(parallel.dir());
    ASSERT_EQ(a.size(), b.size());
    double worst = 0;
    for (std::size_t r = 0; r < a.size(); ++r)
    {
        for (const int c : {8, 9, 10, 11, 12, 13, 21, 22, 23})
        {
            worst = std::max(worst, std::abs(a[r][c] - b[r][c]));
        }
    }
    std::cout << "    serial vs 2 ranks: largest difference " << worst
        << " over " << a.size() << " steps\n";
    EXPECT_LT(worst, 1e-12);

    const Foam::fileName history("uniform/lagrangian/emCloud/contactHistory");
    for (const std::string t : {"0.03", "0.06"})
    {
        const std::string s = fileText(serial.dir()/t/history);
        ASSERT_NE(s.find("ids             2("), std::string::npos)
            << "not both contacts at " << t << ": " << s;
        const std::size_t from = s.find("tangentialSpring");
        for (const std::string proc : {"processor0", "processor1"})
        {
            const std::string p = fileText(parallel.dir()/proc/t/history);
            ASSERT_NE(p.find("tangentialSpring"), std::string::npos) << p;
            // Same pairs in the same order, the numbers to 1e-12
            std::istringstream sa(s.substr(from)), sb(p.substr(p.find("tangentialSpring")));
            std::string ta, tb;
            double scale = 1e-300, diff = 0;
            int nNumbers = 0;
            while (sa >> ta && sb >> tb)
            {
                for (std::string* x : {&ta, &tb})
                {
                    for (char& c : *x)
                    {
                        if (c == '(' || c == ')' || c == ';')
                        {
                            c = ' ';
                        }
                    }
                }
                std::istringstream na(ta), nb(tb);
                double va, vb;
                while (na >> va && nb >> vb)
                {
                    scale = std::max(scale, std::abs(va));
                    diff = std::max(diff, std::abs(va - vb));
                    ++nNumbers;
                }
            }
            std::cout << "    " << proc << '/' << t << " contact history: "
                << nNumbers << " numbers, largest difference " << diff/scale
                << " of the largest\n";
            EXPECT_GT(nNumbers, 10);
            EXPECT_LT(diff/scale, 1e-12) << proc << '/' << t;
        }
    }
}


// Re-insertion across processors: particles gyrating in B = (0 0 2) T
// leave through plain x1 and x2 patches and re-enter at the opposite face,
// often on the other processor of a 2 x 2 decomposition. Their
// trajectories (every 10 steps, by id) must equal the serial run's to 1e-9.
namespace
{

//- The 2 x 1 x 1 box of 10 x 6 x 5 cells graded by 'grading' (blockMesh's)
//  with re-insertion pairs (x and y) and rebound walls (z), the fluid at
//  rest, 4 ranks (2 2 1), 300 steps of 0.01 s; each step checks the move's
//  cell-order count against a pass (DebugSwitches). The cloud's keys:
//  'cloud', with the patch interactions appended
std::map<std::string, std::pair<std::string, std::string>> reinsertionBox
(
    const std::string& grading,
    const std::string& cloud
)
{
    const std::string blockMesh =
        "scale 1;\n"
        "vertices ((0 0 0) (2 0 0) (2 1 0) (0 1 0)"
        " (0 0 1) (2 0 1) (2 1 1) (0 1 1));\n"
        "blocks (hex (0 1 2 3 4 5 6 7) (10 6 5) " + grading + ");\n"
        "boundary (\n"
        " xMin { type patch; faces ((0 4 7 3)); }\n"
        " xMax { type patch; faces ((1 2 6 5)); }\n"
        " yMin { type patch; faces ((0 1 5 4)); }\n"
        " yMax { type patch; faces ((3 7 6 2)); }\n"
        " walls { type wall; faces ((0 3 2 1) (4 5 6 7)); }\n"
        ");\n";
    const std::string fixedU =
        "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (0 0 0);\n"
        "boundaryField { \".*\" { type fixedValue; value uniform (0 0 0); } }";
    return
    {
        {"system/blockMeshDict", {"dictionary", blockMesh}},
        {"system/controlDict", {"dictionary",
            "application emParticleFoam; startFrom startTime; startTime 0;\n"
            "stopAt endTime; endTime 3; deltaT 0.01;\n"
            "writeControl runTime; writeInterval 3; writeFormat ascii;\n"
            "writePrecision 17; timeFormat general; timePrecision 10;\n"
            "runTimeModifiable false; logInterval 100;\n"
            "DebugSwitches { emParticleCloud 1; }\n"}},
        {"system/decomposeParDict", {"dictionary",
            "numberOfSubdomains 4; method simple;\n"
            "simpleCoeffs { n (2 2 1); delta 0.001; }\n"}},
        {"constant/transportProperties", {"dictionary",
            "nu 1e-2; rho 1000; flow prescribed;"}},
        {"0/U", {"volVectorField", fixedU}},
        {"0/p", {"volScalarField",
            "dimensions [0 2 -2 0 0 0 0];\ninternalField uniform 0;\n"
            "boundaryField { \".*\" { type zeroGradient; } }"}},
        {"constant/emCloudProperties", {"dictionary", cloud +
            "patchInteraction {\n"
            " xMin { type reinsert; neighbourPatch xMax; }\n"
            " xMax { type reinsert; neighbourPatch xMin; }\n"
            " yMin { type reinsert; neighbourPatch yMax; }\n"
            " yMax { type reinsert; neighbourPatch yMin; }\n"
            " walls { type rebound; e 1; }\n"
            "}\n"}}
    };
}


//- The cloud's report of the cell-order check: the steps checked (the
//  fewest of any processor) and the descents they held (all processors'),
//  from the last report of the log; -1 -1 if none
std::pair<int, int> cellOrderChecked(const std::string& log)
{
    const std::string checked = "cell order checked in ";
    const std::size_t at = log.rfind(checked);
    if (at == std::string::npos)
    {
        return {-1, -1};
    }
    std::istringstream is(log.substr(at + checked.size()));
    int steps = -1;
    std::string word;
    char paren;
    int descents = -1;
    is >> steps >> word >> paren >> descents;
    return {steps, descents};
}


//- Four charged particles gyrate through the re-insertion box
//  (reinsertionBox) graded by 'grading'; 4 ranks must equal the serial run
//  (trajectory rows every 10 steps to 1e-9), and the log must say how a
//  leaving particle finds its cell ('faces')
void expectReinsertionEqualsSerial
(
    const std::string& name,
    const std::string& grading,
    const std::string& faces
)
{
    const auto npos = std::string::npos;
    const auto files = reinsertionBox
    (
        grading,
        "motion dynamic;\n"
        "integration { phi 0.5; tolerance 1e-14; maxIterations 50; }\n"
        "forces { lorentz {} }\n"
        "magneticField { type uniform; value constant (0 0 2); }\n"
        "trajectories { interval 10; }\n"
        "initialParticles { radius 0.01; density 1000; specificCharge 1;"
        " gamma 0; species 1;\n"
        " particles (\n"
        "  { position (1.9 0.5 0.5); U (1.2 0.3 0.05); }\n"
        "  { position (0.2 0.9 0.3); U (-0.8 0.9 -0.02); }\n"
        "  { position (1.1 0.1 0.7); U (0.4 -1.5 0); }\n"
        "  { position (0.6 0.4 0.5); U (-1 -1 0.1); }\n"
        " ); }\n"
    );
    testCase serial(name + "Serial", files);
    testCase parallel(name + "Ranks", files);
    ASSERT_EQ(runInCase(serial.dir(), "emParticleFoam"), 0)
        << fileText(serial.dir()/"log.test");
    ASSERT_EQ
    (
        runParallel(parallel.dir(), 4),
        0
    ) << fileText(parallel.dir()/"log.test");
    // Rows every 10 steps of 0.01 s, keyed by (step, id)
    const auto a = trajectories(serial.dir(), 0.01);
    const auto b = trajectories(parallel.dir(), 0.01);
    ASSERT_EQ(a.size(), 4u*31u);
    ASSERT_EQ(a.size(), b.size());
    double worst = 0;
    for (const auto& row : a)
    {
        const auto it = b.find(row.first);
        ASSERT_TRUE(it != b.end()) << "t " << row.first.first << " id "
            << row.first.second;
        for (int c = 0; c < 6; ++c)
        {
            worst = std::max(worst, std::abs(row.second[c] - it->second[c]));
        }
    }
    std::cout << "    serial vs 4 ranks with re-insertion (" << faces
        << "): largest difference " << worst << '\n';
    EXPECT_LT(worst, 1e-9);

    // Particles did leave and re-enter
    EXPECT_EQ
    (
        fileText(serial.dir()/"log.test").find(" 0 re-inserted"), npos
    );
    for (const testCase* c : {&serial, &parallel})
    {
        const std::string log = fileText(c->dir()/"log.test");
        EXPECT_NE(log.find("re-insertion xMin <-> xMax: " + faces), npos)
            << log;
        EXPECT_NE(log.find("re-insertion yMin <-> yMax: " + faces), npos)
            << log;
        // The move's count of the list's cell order equalled a pass's at
        // every step after the first (the first has no move before it)
        EXPECT_EQ(cellOrderChecked(log).first, 299) << log;
    }
}

} // End anonymous namespace


// The 10 x 6 x 5 box: the re-insertion patches' faces match, and a
// particle leaving through xMin on processor 0 enters the cell behind the
// image face on processor 1 without a search
TEST(parallel, reinsertAcrossProcessorsEqualsSerial)
{
    expectReinsertionEqualsSerial
    (
        "reinsert",
        "simpleGrading (1 1 1)",
        "faces matched"
    );
}


// The same box graded differently along y at x = 0 and x = 2, so that no
// xMin face matches an xMax face (nor a yMin face a yMax face, graded along
// x the other way): each processor searches its cell octree and the lowest
// holder takes the particle, which must still equal the serial run
TEST(parallel, reinsertWithoutMatchingFacesEqualsSerial)
{
    expectReinsertionEqualsSerial
    (
        "reinsertGraded",
        "edgeGrading (2 0.5 0.5 2  3 0.3 0.3 3  1 1 1 1)",
        "faces do not match"
    );
}


// The move counts the cell order of the list it leaves (moveParticles.H),
// which decides when the cloud is sorted: 300 charged particles placed by
// emPlaceParticles drift and gyrate through the re-insertion box, in
// serial and on 4 ranks. At every step the move's count equals a pass
// over the list: particles that arrive from other processors and those
// re-inserted join the list's end in the order they were counted. Fails
// if a kept particle is not counted, or is counted out of its list place;
// the lists did go out of cell order (descents counted), and particles
// crossed processors and re-insertion pairs.
TEST(parallel, moveCountsTheCellOrderOfItsList)
{
    auto files = reinsertionBox
    (
        "simpleGrading (1 1 1)",
        "motion dynamic;\n"
        "integration { phi 0.5; tolerance 1e-12; maxIterations 50; }\n"
        "forces { lorentz {} }\n"
        "electricField { type uniform; value constant (0.3 0.2 0); }\n"
        "magneticField { type uniform; value constant (0 0 2); }\n"
        "initialParticles { density 1000; chargeDensity 1000; gamma 0;"
        " species 1; }\n"
    );
    files["system/emPlaceParticlesDict"] =
    {
        "dictionary",
        "nParticles 300; seed 11; radius { type constant; value 0.01; }\n"
        "velocity (1.2 0.3 0); periodic (true true false); output cloud;\n"
    };
    testCase serial("moveCountSerial", files);
    testCase parallel("moveCountRanks", files);
    ASSERT_EQ(runInCase(serial.dir(),
        "emPlaceParticles > log.place 2>&1 && emParticleFoam"), 0)
        << fileText(serial.dir()/"log.place")
        << fileText(serial.dir()/"log.test");
    ASSERT_EQ(runInCase(parallel.dir(), "emPlaceParticles"), 0)
        << fileText(parallel.dir()/"log.test");
    ASSERT_EQ(runParallel(parallel.dir(), 4), 0)
        << fileText(parallel.dir()/"log.test");
    for (const testCase* c : {&serial, &parallel})
    {
        const std::string log = fileText(c->dir()/"log.test");
        const std::pair<int, int> checked = cellOrderChecked(log);
        EXPECT_EQ(checked.first, 299) << log;
        EXPECT_GT(checked.second, 0) << log;
        EXPECT_EQ(log.find(" 0 re-inserted"), std::string::npos) << log;
        // The Lorentz force in constant uniform fields: the step's start
        // forces are held from the step before, each checked against its
        // linearization through the transfers and re-insertions; the
        // particles a processor keeps find theirs past those that left
        // (all but the first step's, the arrivals' and those of steps
        // after a sort; 89-92 % measured, 40 % if only a particle at the
        // same place in the list could hold)
        const std::pair<long, long> held = heldStartForces(log);
        EXPECT_GT(held.first, 0.8*(held.second - 300)) << log;
        EXPECT_NE(log.find("held from the step before (checked)"),
            std::string::npos) << log;
        std::cout << "    F(t) held for " << held.first << " of "
            << held.second << " particle-steps\n";
    }
}


// ************************************************************************* //


// Drag in a shear flow u = (0.2 + z, 0, 0) (prescribed), the fluid velocity
// interpolated at each tracked iterate (cellPoint, the default): three
// particles at different heights, launched along the flow faster and
// slower than it, cross the processor boundary (x1 = 1) and the cyclic
// pair (on the two processors) within steps of 0.05 s (up to 0.3 m per
// step, cells 0.2 m long). A probe that reaches the processor boundary
// stops there and is evaluated at that point (doc/numerics.md Sec. 8):
// along the flow, where u does not vary, that is the serial value, so the
// time series match to 1e-12 (velocity range and momentum every step).
TEST(parallel, fluidVelocityAtTrackedIteratesEqualsSerial)
{
    const std::map<std::string, std::pair<std::string, std::string>> files
    {
        {"system/controlDict", {"dictionary",
            "application emParticleFoam; startFrom startTime; startTime 0;\n"
            "stopAt endTime; endTime 1; deltaT 0.05;\n"
            "writeControl runTime; writeInterval 1; writeFormat ascii;\n"
            "writePrecision 17; timeFormat general; timePrecision 10;\n"
            "runTimeModifiable false;\n"}},
        {"system/decomposeParDict", {"dictionary",
            "numberOfSubdomains 2; method simple;\n"
            "simpleCoeffs { n (2 1 1); delta 0.001; }\n"}},
        {"constant/transportProperties", {"dictionary",
            "nu 1e-2; rho 1000; flow prescribed;"}},
        {"constant/emCloudProperties", {"dictionary",
            cloudProperties
            (
                "dynamic",
                "{ position (0.83 0.41 0.23); U (6 0 0); }\n"
                "{ position (1.17 0.63 0.55); U (-4 0 0); }\n"
                "{ position (1.91 0.27 0.87); U (2 0 0); }",
                "walls { type rebound; e 1; }",
                "radius 0.01; density 45000; charge 0; gamma 0; species 1;"
            )
          + "integration { phi 0.5; tolerance 1e-14; maxIterations 100; }\n"
            "forces { drag { law Stokes; } }\n"
            "fluidVelocity { interpolation cellPoint; }\n"}}
    };
    testCase serial("fieldsSerial", files);
    testCase parallel("fieldsRanks", files);
    for (const testCase* tc : {&serial, &parallel})
    {
        writeLinearField
        (
            tc->dir(), "U", "0", Foam::dimVelocity,
            Foam::vector(0.2, 0, 0), Foam::Zero,
            Foam::tensor(0, 0, 1, 0, 0, 0, 0, 0, 0)
        );
    }
    ASSERT_EQ(runInCase(serial.dir(), "emParticleFoam"), 0)
        << fileText(serial.dir()/"log.test");
    ASSERT_EQ(runParallel(parallel.dir(), 2), 0)
        << fileText(parallel.dir()/"log.test");
    ASSERT_NE
    (
        fileText(parallel.dir()/"log.test").find("iterates tracked"),
        std::string::npos
    );

    const auto a = timeSeries(serial.dir());
    const auto b = timeSeries(parallel.dir());
    ASSERT_EQ(a.size(), b.size());
    ASSERT_GT(a.size(), 10u);
    double worst = 0;
    for (std::size_t r = 0; r < a.size(); ++r)
    {
        for (const int c : {8, 9, 10, 11, 12, 13, 21, 22, 23})
        {
            worst = std::max(worst, std::abs(a[r][c] - b[r][c]));
        }
        ASSERT_EQ(b[r][17], 3) << "particle count at row " << r;
    }
    std::cout << "    serial vs 2 ranks: largest difference " << worst
        << " over " << a.size() << " steps\n";
    EXPECT_LT(worst, 1e-12);
}


// The initial cloud's checks divide over the processors (initialOverlaps.H,
// initialCloud.C): no processor gathers the cloud. On 2 ranks (x1 = 1 the
// processor boundary, the cyclic pair x1 = 0 / 2 between the two) two
// overlapping pairs, one across the processor boundary and one across
// the cyclic pair, are both found, each once, as in the serial run, and
// the run stops before it writes anything. A placed cloud (emPlaceParticles)
// decomposed, with one id of processor 0 given to a particle of
// processor 1: the repeat is found and named.
TEST(parallel, initialCloudChecksDivideOverProcessors)
{
    const std::string particles =
        "{ position (0.999 0.5 0.5); U (0 0 0); }\n"
        "{ position (1.003 0.5 0.5); U (0 0 0); }\n"
        "{ position (0.002 0.3 0.3); U (0 0 0); }\n"
        "{ position (1.997 0.3 0.3); U (0 0 0); }\n"
        "{ position (0.5 0.7 0.7); U (0 0 0); }\n"
        "{ position (1.5 0.7 0.7); U (0 0 0); }";
    auto files = withStillFluid
    ({
        {"system/decomposeParDict", {"dictionary",
            "numberOfSubdomains 2; method simple;\n"
            "simpleCoeffs { n (2 1 1); delta 0.001; }\n"}},
        {"constant/emCloudProperties", {"dictionary",
            cloudProperties
            (
                "ballistic", particles, "walls { type rebound; e 1; }",
                "radius 0.005; density 1000; charge 0; gamma 0; species 1;"
            )}}
    });
    testCase serial("overlapsSerial", files);
    testCase parallel("overlapsRanks", files);
    EXPECT_NE(runInCase(serial.dir(), "emParticleFoam"), 0);
    EXPECT_NE(runParallel(parallel.dir(), 2), 0);
    for (const testCase* c : {&serial, &parallel})
    {
        const std::string log = fileText(c->dir()/"log.test");
        EXPECT_NE(log.find("2 overlapping pairs of initial particles"),
            std::string::npos) << log;
        EXPECT_NE(log.find("particles 0 and 1"), std::string::npos) << log;
        EXPECT_NE(log.find("particles 2 and 3"), std::string::npos) << log;
        EXPECT_EQ(log.find("particles 1 and 0"), std::string::npos) << log;
        EXPECT_EQ(log.find("particles 3 and 2"), std::string::npos) << log;
    }
    EXPECT_NE(fileText(parallel.dir()/"log.test").find("nProcs : 2"),
        std::string::npos);
    for (const char* written : {"0.05", "processor0/0.05", "processor1/0.05"})
    {
        EXPECT_FALSE(Foam::isDir(parallel.dir()/written)) << written;
    }

    // A placed cloud with an id repeated across the processors
    files["constant/emCloudProperties"] =
    {
        "dictionary",
        "motion ballistic;\n"
        "initialParticles { density 1000; charge 0; gamma 0; species 1; }\n"
        "patchInteraction { walls { type rebound; e 1; } }\n"
    };
    files["system/emPlaceParticlesDict"] =
    {
        "dictionary",
        "nParticles 60; seed 5; radius { type constant; value 0.005; }\n"
        "velocity (0 0 0); periodic (true false false); output cloud;\n"
    };
    testCase placed("repeatedIdRanks", files);
    ASSERT_EQ(runInCase(placed.dir(), "emPlaceParticles"), 0)
        << fileText(placed.dir()/"log.test");
    ASSERT_EQ(runInCase(placed.dir(), "decomposePar"), 0)
        << fileText(placed.dir()/"log.test");
    // The first id of each processor's list (ascii: N, then one per line)
    const auto firstId = [](const std::string& text)
    {
        const std::size_t open = text.find("\n(\n");
        return open == std::string::npos
          ? std::string()
          : text.substr(open + 3, text.find('\n', open + 3) - open - 3);
    };
    const Foam::fileName id0 =
        placed.dir()/"processor0/0/lagrangian/emCloud/id";
    const Foam::fileName id1 =
        placed.dir()/"processor1/0/lagrangian/emCloud/id";
    std::string text1 = fileText(id1);
    const std::string a = firstId(fileText(id0));
    const std::string b = firstId(text1);
    ASSERT_FALSE(a.empty()) << fileText(id0);
    ASSERT_FALSE(b.empty()) << text1;
    ASSERT_NE(a, b);
    text1.replace(text1.find("\n(\n" + b + "\n") + 3, b.size(), a);
    {
        std::ofstream os(id1.c_str());
        os << text1;
    }
    EXPECT_NE(runInCase(placed.dir(),
        mpirunCommand(2, "emParticleFoam")), 0);
    const std::string log = fileText(placed.dir()/"log.test");
    EXPECT_NE(log.find("have id " + a + " in"), std::string::npos) << log;
    EXPECT_NE(log.find("ids must be unique"), std::string::npos) << log;
}
