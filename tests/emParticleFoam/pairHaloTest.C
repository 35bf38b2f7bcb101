/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    The pair halo (pairHalo.H) and pairs on any mesh (pairInteraction.H).

    haloEqualsSerial: a pair-dominated scene (120 particles, contact,
    tangential-spring friction with its history, near-field attraction;
    no drag, no fields) on 2 ranks decomposed (2 1 1) and (1 2 1) and on
    4 ranks decomposed (2 2 1) and at random (each cell to a random
    processor: every processor's particles all over the box, crossing
    processors every few steps; Debian's OpenFOAM has no scotch). Each
    run's trajectories (every 10 steps, by id; 12 digits) equal the
    serial run's to 1e-10, its time series (velocity range and momentum,
    every step, 17 digits) to 1e-12; the x momentum (cyclic in x, walls
    rebound normally) stays at its start to 1e-12 in every run, so the
    pair forces sum to zero across processors; each simple decomposition
    sends fewer halo particles than gathering every particle on every
    processor would, N (P - 1).

    migrationKeepsLists: the same particles drifting at 10 m/s along x
    (cyclic), skin 2 R: on 4 ranks decomposed (4 1 1) and at random,
    particles change processor at more than half the steps, with their
    tangential-spring contacts. The trajectories equal the serial run's to
    1e-10 and the pair lists are built as often as in the serial run
    (after skin/2 of motion), not at each change of processor.

    binsDivideOverProcessors: 3000 close particles, contact only, on
    4 ranks (4 1 1) and (2 2 1): each processor's neighbour-search grid
    has fewer bins than its universe has particles and the largest less
    than half the serial grid (it spans the processor's window, not the
    box); the trajectories equal the serial run's to 1e-10.

    shearedMeshEqualsBox: the same particles on a sheared block (x from
    0.5 y to 2 + 0.5 y, cyclic in x by the translation (2 0 0): the
    bounding box is 2.5 long in x) and on the 2 x 1 x 1 box: a pair that
    meets across the box's cyclic pair, one that meets across the sheared
    block's (found only with the period 2, not the box's 2.5) and a
    near-field pair. The trajectories, x taken modulo 2, are equal to
    round-off (the 12 digits of trajectories.dat), serial and on 2 ranks.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

using namespace emptest;

namespace
{

//- Largest difference of positions (x modulo 'period' when > 0) and
//  velocities over the rows of a, which b must all have
double largestDifference
(
    const std::map<std::pair<long, int>, std::vector<double>>& a,
    const std::map<std::pair<long, int>, std::vector<double>>& b,
    const double period = 0
)
{
    double worst = 0;
    for (const auto& row : a)
    {
        const auto it = b.find(row.first);
        if (it == b.end())
        {
            ADD_FAILURE() << "no row for step " << row.first.first << " id "
                << row.first.second;
            return 1e300;
        }
        for (int c = 0; c < 6; ++c)
        {
            double d = row.second[c] - it->second[c];
            if (c == 0 && period > 0)
            {
                d -= period*std::round(d/period);
            }
            worst = std::max(worst, std::abs(d));
        }
    }
    return worst;
}


//- The solver's last 'pair halo' report: the total sent at the last build
long haloSent(const std::string& log)
{
    const std::string key = "the last sent ";
    const std::size_t at = log.rfind(key);
    return at == std::string::npos
        ? -1 : std::stol(log.substr(at + key.size()));
}


//- Uniform numbers in [0, 1) from a fixed linear congruential sequence
struct uniformSequence
{
    unsigned long state;

    double operator()()
    {
        state = (6364136223846793005UL*state + 1442695040888963407UL);
        return double((state >> 11) & ((1UL << 53) - 1))/double(1UL << 53);
    }
};


//- 120 particles on a jittered 10 x 4 x 3 lattice in the 2 x 1 x 1 box,
//  radius 0.06, random velocities up to 0.3 (a fixed linear congruential
//  sequence) plus a drift along x
std::string latticeParticles(const double drift = 0)
{
    uniformSequence uniform{12345};
    std::ostringstream os;
    os.precision(17);
    for (int k = 0; k < 3; ++k)
    {
        for (int j = 0; j < 4; ++j)
        {
            for (int i = 0; i < 10; ++i)
            {
                const double x = 0.1 + 0.2*i + 0.06*(uniform() - 0.5);
                const double y = 0.2 + 0.2*j + 0.06*(uniform() - 0.5);
                const double z = 0.25 + 0.25*k + 0.06*(uniform() - 0.5);
                const double u = drift + 0.6*(uniform() - 0.5);
                const double v = 0.6*(uniform() - 0.5);
                const double w = 0.6*(uniform() - 0.5);
                os  << "{ position (" << x << ' ' << y << ' ' << z
                    << "); U (" << u << ' ' << v << ' ' << w << "); }\n";
            }
        }
    }
    return os.str();
}


//- nx x ny x nz particles on a lattice filling the 2 x 1 x 1 box, each
//  moved by up to +-jitter/2 per coordinate, random velocities up to 0.3
//  (the same linear congruential sequence)
std::string jitteredLattice
(
    const int nx,
    const int ny,
    const int nz,
    const double jitter
)
{
    uniformSequence uniform{54321};
    std::ostringstream os;
    os.precision(17);
    for (int k = 0; k < nz; ++k)
    {
        for (int j = 0; j < ny; ++j)
        {
            for (int i = 0; i < nx; ++i)
            {
                const double x = (i + 0.5)*2.0/nx + jitter*(uniform() - 0.5);
                const double y = (j + 0.5)/ny + jitter*(uniform() - 0.5);
                const double z = (k + 0.5)/nz + jitter*(uniform() - 0.5);
                const double u = 0.6*(uniform() - 0.5);
                const double v = 0.6*(uniform() - 0.5);
                const double w = 0.6*(uniform() - 0.5);
                os  << "{ position (" << x << ' ' << y << ' ' << z
                    << "); U (" << u << ' ' << v << ' ' << w << "); }\n";
            }
        }
    }
    return os.str();
}


const std::string pairLaws =
    "pairInteractions { contact { model springDashpot; kn 500; e 0.8; }"
    " friction { model tangentialSpring; kt 300; etat 0.5; muS 0.4;"
    " muD 0.3; }"
    " nearField { basis mass; a1 0.025; beta1 2; a2 3.6e-4; beta2 4;"
    " cutoff 0.18; } }\n";

//- The lattice scene's case files to endTime: the particles drifting
//  along x, cyclic in x, rebounding walls, no fluid force, the given pair
//  interactions; or the given particles of the given defaults
std::map<std::string, std::pair<std::string, std::string>> latticeFiles
(
    const std::string& endTime,
    const double drift,
    const std::string& pairs,
    const std::string& particles = "",
    const std::string& defaults =
        "radius 0.06; density 1000; charge 0; gamma 0; species 1;"
)
{
    return withStillFluid
    ({
        {"system/controlDict", controlDictFile(endTime, "1e-3")},
        {"constant/emCloudProperties", {"dictionary",
            cloudProperties
            (
                "dynamic",
                particles.empty() ? latticeParticles(drift) : particles,
                "walls { type rebound; e 1; }",
                defaults
            )
          + "integration { phi 0.5; tolerance 1e-13; maxIterations 100; }\n"
            "forces {}\n"
            "trajectories { interval 10; }\n"
          + pairs}}
    });
}

//- The 3000 particles of a jittered 30 x 10 x 10 lattice (radius 0.02,
//  gaps from 0.007) with spring-dashpot contact only, to endTime
std::map<std::string, std::pair<std::string, std::string>>
contactLatticeFiles(const std::string& endTime)
{
    return latticeFiles
    (
        endTime, 0,
        "pairInteractions { contact { model springDashpot; kn 500; e 0.8; }"
        " }\n",
        jitteredLattice(30, 10, 10, 0.02),
        "radius 0.02; density 1000; charge 0; gamma 0; species 1;"
    );
}

} // End anonymous namespace


TEST(pairHalo, haloEqualsSerial)
{
    const double dt = 1e-3;
    auto files = latticeFiles("0.4", 0, pairLaws);
    testCase serial("haloSerial", files);
    ASSERT_EQ(runInCase(serial.dir(), "emParticleFoam"), 0)
        << fileText(serial.dir()/"log.test");
    const auto a = trajectories(serial.dir(), dt);
    ASSERT_EQ(a.size(), 120u*41u);

    // x momentum of the time series (column 22) against its start
    const auto momentumDrift = [](const Foam::fileName& dir)
    {
        const auto rows = timeSeries(dir);
        double drift = 0, scale = 0;
        for (const auto& r : rows)
        {
            drift = std::max(drift, std::abs(r[21] - rows.front()[21]));
            scale = std::max(scale, std::abs(r[22]) + std::abs(r[23]));
        }
        return std::make_pair(drift, scale);
    };
    const auto serialDrift = momentumDrift(serial.dir());
    std::cout << "    serial: x momentum drift " << serialDrift.first
        << " (y + z momentum up to " << serialDrift.second << ")\n";
    EXPECT_LT(serialDrift.first, 1e-12);

    // The scene did what it is for: contacts with a history
    const std::string serialLog = fileText(serial.dir()/"log.test");
    const std::string hist = fileText
    (
        serial.dir()/"0.4/uniform/lagrangian/emCloud/contactHistory"
    );
    EXPECT_EQ(hist.find("ids             0()"), std::string::npos) << hist;

    const std::vector<std::pair<int, std::string>> decompositions
    {
        {2, "method simple; simpleCoeffs { n (2 1 1); delta 0.001; }"},
        {2, "method simple; simpleCoeffs { n (1 2 1); delta 0.001; }"},
        {4, "method simple; simpleCoeffs { n (2 2 1); delta 0.001; }"},
        {4, "method random;"}
    };
    int run = 0;
    for (const auto& d : decompositions)
    {
        files["system/decomposeParDict"] =
        {
            "dictionary",
            "numberOfSubdomains " + std::to_string(d.first) + "; " + d.second
        };
        testCase parallel("haloRanks" + std::to_string(run++), files);
        ASSERT_EQ(runParallel(parallel.dir(), d.first), 0)
            << fileText(parallel.dir()/"log.test");
        const auto b = trajectories(parallel.dir(), dt);
        ASSERT_EQ(a.size(), b.size());
        const double worst = largestDifference(a, b);
        // The time series (17 digits): velocity range and momentum
        const auto sa = timeSeries(serial.dir());
        const auto sb = timeSeries(parallel.dir());
        ASSERT_EQ(sa.size(), sb.size());
        double worstSeries = 0;
        for (std::size_t r = 0; r < sa.size(); ++r)
        {
            for (const int c : {8, 9, 10, 11, 12, 13, 21, 22, 23})
            {
                worstSeries =
                    std::max(worstSeries, std::abs(sa[r][c] - sb[r][c]));
            }
        }
        const auto drift = momentumDrift(parallel.dir());
        const std::string log = fileText(parallel.dir()/"log.test");
        const long sent = haloSent(log);
        std::cout << "    " << d.first << " ranks, " << d.second
            << ": trajectories differ by " << worst << ", time series by "
            << worstSeries << ", x momentum drift "
            << drift.first << ", halo of the last build " << sent
            << " particles (gathering all: " << 120*(d.first - 1) << ")\n";
        // trajectories.dat holds 12 significant digits
        EXPECT_LT(worst, 1e-10) << d.second;
        EXPECT_LT(worstSeries, 1e-12) << d.second;
        EXPECT_LT(drift.first, 1e-12) << d.second;
        EXPECT_GT(sent, 0) << log;
        if (d.second.find("simple") != std::string::npos)
        {
            EXPECT_LT(sent, 120*(d.first - 1)) << log;
        }
    }
}


//- The case 'files' run on nProcs ranks as case 'name': its log, and the
//  largest difference of its trajectories from the serial run's, a
std::pair<double, std::string> runRanks
(
    const std::string& name,
    const std::map<std::string, std::pair<std::string, std::string>>& files,
    const int nProcs,
    const std::map<std::pair<long, int>, std::vector<double>>& a,
    const double dt
)
{
    testCase parallel(name, files);
    if (runParallel(parallel.dir(), nProcs) != 0)
    {
        ADD_FAILURE() << fileText(parallel.dir()/"log.test");
        return {1e300, ""};
    }
    const auto b = trajectories(parallel.dir(), dt);
    EXPECT_EQ(a.size(), b.size());
    return {largestDifference(a, b), fileText(parallel.dir()/"log.test")};
}


//- The solver's last 'neighbour bins B for S particles': the largest
//  number of bins and of universe slots on a processor at the last build
std::pair<long, long> neighbourBins(const std::string& log)
{
    const std::string key = "neighbour bins ";
    const std::size_t at = log.rfind(key);
    if (at == std::string::npos)
    {
        return {-1, -1};
    }
    const std::string rest = log.substr(at + key.size());
    const std::size_t slots = rest.find(" for ");
    return
    {
        std::stol(rest),
        slots == std::string::npos ? -1 : std::stol(rest.substr(slots + 5))
    };
}


// The bin grid divides over the processors: 3000 particles (radius 0.02,
// a 30 x 10 x 10 lattice jittered by +-0.01, gaps from 0.007), contact
// only (range + skin 0.044). Serial: cells of max(0.044, (2/3000)^(1/3)
// = 0.087) over the 2 x 1 x 1 box, 22 x 11 x 11 = 2662. On 4 ranks a
// processor bins only the window around its anchors: its part of the
// box grown by 2 (range + skin) along the cuts. 'simple' splits the 250
// cells (10 x 5 x 5) by count, 62.5 a processor, so a part spans up to
// 4 of the 10 columns of cells (0.8 x 1 x 1 in (4 1 1); 1 x 0.6 x 1 in
// (2 2 1)). Each processor has at most as many bins as universe slots
// (its cells are at least (window volume/slots)^(1/3) wide), and the
// largest less than half the serial number (by the volumes about 0.44
// and 0.33 of it). The trajectories equal the serial run's (windows
// across the cyclic x faces in (4 1 1), along y in (2 2 1))
TEST(pairHalo, binsDivideOverProcessors)
{
    const double dt = 1e-3;
    auto files = contactLatticeFiles("0.02");
    testCase serial("binsSerial", files);
    ASSERT_EQ(runInCase(serial.dir(), "emParticleFoam"), 0)
        << fileText(serial.dir()/"log.test");
    const auto a = trajectories(serial.dir(), dt);
    ASSERT_EQ(a.size(), 3000u*3u);
    const std::string serialLog = fileText(serial.dir()/"log.test");
    const auto serialBins = neighbourBins(serialLog);
    std::cout << "    serial: " << serialBins.first << " bins for "
        << serialBins.second << " particles\n";
    EXPECT_EQ(serialBins.first, 22*11*11) << serialLog;
    EXPECT_EQ(serialBins.second, 3000);

    int run = 0;
    for (const std::string n : {"(4 1 1)", "(2 2 1)"})
    {
        files["system/decomposeParDict"] =
        {
            "dictionary",
            "numberOfSubdomains 4; method simple; simpleCoeffs { n " + n
          + "; delta 0.001; }"
        };
        const auto ranks =
            runRanks("binsRanks" + std::to_string(run++), files, 4, a, dt);
        const double worst = ranks.first;
        const std::string& log = ranks.second;
        const auto bins = neighbourBins(log);
        std::cout << "    4 ranks " << n << ": at most " << bins.first
            << " bins and " << bins.second << " universe slots on a"
            << " processor, trajectories differ by " << worst << '\n';
        EXPECT_LT(worst, 1e-10) << n;
        EXPECT_GT(bins.first, 0) << log;
        EXPECT_LE(bins.first, bins.second) << n;
        EXPECT_LT(2*bins.first, serialBins.first) << n;
    }
}


// The universe of a processor whose domain is two slabs: on a 20 x 10 x 10
// mesh of the 2 x 1 x 1 box, processor 0 owns the cells below y = 0.2
// and above y = 0.8 (a manual decomposition), processor 1 those between,
// so processor 0's cells' box is the whole box. The 3000 particles of
// binsDivideOverProcessors (rows at y = 0.05, 0.15, ..., 0.95, 1200 of
// them processor 0's), contact only. The particles that may become
// processor 0's before the next build (its anchors beyond its own) are
// those within skin/2 of its box and with one of the 27 cover bins (0.1
// wide: the mean cell) around theirs overlapped by one of its cells: at
// the first build the rows at y = 0.25 and 0.75, 600 of processor 1's
// 1800, not all of them. Over 200 steps (velocities up to 0.3) particles
// cross between the slabs, and each universe (own, anchors and their
// halo) stays below 2,500 slots (2,059 at the last build), where the box
// alone made processor 0's all 3000 (checked: 3000 with the cover test
// left out); the trajectories equal the serial run's
TEST(pairHalo, universeOfASplitDomainIsItsPart)
{
    const double dt = 1e-3;
    auto files = contactLatticeFiles("0.2");
    files["system/blockMeshDict"] =
    {
        "dictionary",
        "scale 1;\n"
        "vertices ((0 0 0) (2 0 0) (2 1 0) (0 1 0)"
        " (0 0 1) (2 0 1) (2 1 1) (0 1 1));\n"
        "blocks (hex (0 1 2 3 4 5 6 7) (20 10 10) simpleGrading (1 1 1));\n"
        "boundary\n(\n"
        "    left { type cyclic; neighbourPatch right; faces ((0 4 7 3)); }\n"
        "    right { type cyclic; neighbourPatch left; faces ((1 2 6 5)); }\n"
        "    walls { type wall; faces ((0 1 5 4) (3 7 6 2) (0 3 2 1)"
        " (4 5 6 7)); }\n"
        ");\n"
    };
    testCase serial("splitSerial", files);
    ASSERT_EQ(runInCase(serial.dir(), "emParticleFoam"), 0)
        << fileText(serial.dir()/"log.test");
    const auto a = trajectories(serial.dir(), dt);
    ASSERT_GT(a.size(), 3000u*10u);

    // blockMesh numbers the cells x fastest, then y
    std::string owners = "2000\n(\n";
    for (int k = 0; k < 2000; ++k)
    {
        const int iy = (k/20) % 10;
        owners += (iy < 2 || iy > 7) ? "0\n" : "1\n";
    }
    owners += ")\n";
    files["constant/cellDecomposition"] = {"labelList", owners};
    files["system/decomposeParDict"] =
    {
        "dictionary",
        "numberOfSubdomains 2; method manual;"
        " manualCoeffs { dataFile \"cellDecomposition\"; }"
    };
    const auto ranks = runRanks("splitRanks", files, 2, a, dt);
    const std::string& log = ranks.second;
    const auto bins = neighbourBins(log);
    std::cout << "    2 ranks, two slabs on one: at most " << bins.second
        << " universe slots on a processor (3000 particles), trajectories"
        << " differ by " << ranks.first << '\n';
    EXPECT_LT(ranks.first, 1e-10);
    EXPECT_GE(bins.second, 1800) << log;
    EXPECT_LT(bins.second, 2500) << log;
    const std::string changed = "own particles changed at ";
    const std::size_t at = log.rfind(changed);
    ASSERT_NE(at, std::string::npos) << log;
    EXPECT_GT(std::stol(log.substr(at + changed.size())), 10)
        << "few steps where particles changed processor: a weak test";
}


TEST(pairHalo, shearedMeshEqualsBox)
{
    const double dt = 1e-3;
    const std::string sheared =
        "scale 1;\n"
        "vertices ((0 0 0) (2 0 0) (2.5 1 0) (0.5 1 0)"
        " (0 0 1) (2 0 1) (2.5 1 1) (0.5 1 1));\n"
        "blocks (hex (0 1 2 3 4 5 6 7) (10 5 5) simpleGrading (1 1 1));\n"
        "boundary (\n"
        " left { type cyclic; neighbourPatch right; faces ((0 4 7 3)); }\n"
        " right { type cyclic; neighbourPatch left; faces ((1 2 6 5)); }\n"
        " walls { type wall; faces ((0 1 5 4) (3 7 6 2) (0 3 2 1)"
        " (4 5 6 7)); }\n"
        ");\n";
    // Three pairs, in the box's coordinates: one that meets across the
    // box's cyclic pair (x = 0/2), one that meets across the sheared
    // block's (x = 0.5 y + 0/2), one attracted by the near field; on the
    // sheared block a particle left of x = 0.5 y sits at x + 2, the same
    // point of the periodic domain. The walls (y, z = 0, 1) are the same
    const auto particles = [](const bool onSheared)
    {
        const double p[6][6] =
        {
            {1.94, 0.6, 0.5, 0.2, 0.05, 0},
            {0.07, 0.62, 0.5, -0.2, 0, 0.03},
            {0.33, 0.8, 0.4, 0.2, 0, 0},
            {0.47, 0.81, 0.42, -0.2, 0.01, 0},
            {1.0, 0.3, 0.5, 0.02, 0, 0},
            {1.16, 0.31, 0.52, -0.02, 0, 0}
        };
        std::ostringstream os;
        os.precision(17);
        for (const auto& q : p)
        {
            const double x = onSheared && q[0] < 0.5*q[1] ? q[0] + 2 : q[0];
            os  << "{ position (" << x << ' ' << q[1] << ' ' << q[2]
                << "); U (" << q[3] << ' ' << q[4] << ' ' << q[5] << "); }\n";
        }
        return os.str();
    };
    const auto files = [&](const bool onSheared)
    {
        return withStillFluid
        ({
            {"system/controlDict", controlDictFile("0.5", "1e-3")},
            {"system/decomposeParDict", {"dictionary",
                "numberOfSubdomains 2; method simple;"
                " simpleCoeffs { n (2 1 1); delta 0.001; }"}},
            {"constant/emCloudProperties", {"dictionary",
                cloudProperties
                (
                    "dynamic",
                    particles(onSheared),
                    "walls { type rebound; e 1; }",
                    "radius 0.06; density 1000; charge 0; gamma 0; species 1;"
                )
              + "integration { phi 0.5; tolerance 1e-13;"
                " maxIterations 100; }\n"
                "forces {}\n"
                "trajectories { interval 10; }\n"
              + pairLaws}}
        });
    };
    testCase box("shearBox", files(false));
    auto shearedFiles = files(true);
    shearedFiles["system/blockMeshDict"] = {"dictionary", sheared};
    testCase shear("shearBlock", shearedFiles);
    testCase shearParallel("shearBlockRanks", shearedFiles);

    ASSERT_EQ(runInCase(box.dir(), "emParticleFoam"), 0)
        << fileText(box.dir()/"log.test");
    ASSERT_EQ(runInCase(shear.dir(), "emParticleFoam"), 0)
        << fileText(shear.dir()/"log.test");
    ASSERT_EQ(runParallel(shearParallel.dir(), 2), 0)
        << fileText(shearParallel.dir()/"log.test");
    const std::string log = fileText(shear.dir()/"log.test");
    // The period is the cyclic's translation (from its face centres)
    const std::size_t at = log.find(", period ");
    ASSERT_NE(at, std::string::npos) << log;
    EXPECT_NEAR(std::stod(log.substr(at + 9)), 2, 1e-12) << log;
    EXPECT_NE(log.find("in direction 0", at), std::string::npos) << log;

    const auto a = trajectories(box.dir(), dt);
    const auto b = trajectories(shear.dir(), dt);
    const auto c = trajectories(shearParallel.dir(), dt);
    ASSERT_EQ(a.size(), 6u*51u);
    ASSERT_EQ(b.size(), a.size());
    ASSERT_EQ(c.size(), a.size());
    const double serialWorst = largestDifference(a, b, 2);
    const double parallelWorst = largestDifference(a, c, 2);
    std::cout << "    sheared block vs box: trajectories differ by "
        << serialWorst << " (serial), " << parallelWorst << " (2 ranks)\n";
    // trajectories.dat holds 12 significant digits: 1e-11 at x ~ 2
    EXPECT_LT(serialWorst, 1e-10);
    EXPECT_LT(parallelWorst, 1e-10);

    // The pairs did act: both colliding pairs turned back, the near-field
    // pair moved off its initial velocities
    const auto last = a.rbegin()->first.first;
    EXPECT_LT(a.at({last, 0})[3], 0) << "particle 0 still moves +x";
    EXPECT_LT(a.at({last, 2})[3], 0) << "particle 2 still moves +x";
    EXPECT_GT(std::abs(a.at({last, 4})[3] - 0.02), 1e-3);
}


// ************************************************************************* //


namespace
{

//- The solver's last 'pair lists: n builds' and 'changed at m steps'
std::pair<long, long> listBuilds(const std::string& log)
{
    const std::string key = "pair lists: ";
    const std::size_t at = log.rfind(key);
    if (at == std::string::npos)
    {
        return {-1, -1};
    }
    const std::string changed = "own particles changed at ";
    const std::size_t c = log.find(changed, at);
    return
    {
        std::stol(log.substr(at + key.size())),
        c == std::string::npos ? -1 : std::stol(log.substr(c + changed.size()))
    };
}

} // End anonymous namespace


TEST(pairHalo, migrationKeepsLists)
{
    const double dt = 1e-3;
    auto files = latticeFiles
    (
        "0.2", 10, pairLaws.substr(0, pairLaws.rfind('}')) + " skin 2; }\n"
    );
    testCase serial("migrateSerial", files);
    ASSERT_EQ(runInCase(serial.dir(), "emParticleFoam"), 0)
        << fileText(serial.dir()/"log.test");
    const auto a = trajectories(serial.dir(), dt);
    ASSERT_EQ(a.size(), 120u*21u);
    const auto serialBuilds = listBuilds(fileText(serial.dir()/"log.test"));
    // 10 m/s for 0.2 s against skin/2 = 0.06: at least 33 builds
    std::cout << "    serial: " << serialBuilds.first << " builds\n";
    EXPECT_GE(serialBuilds.first, 33);

    const std::vector<std::string> decompositions
    {
        "method simple; simpleCoeffs { n (4 1 1); delta 0.001; }",
        "method random;"
    };
    int run = 0;
    for (const std::string& d : decompositions)
    {
        files["system/decomposeParDict"] =
            {"dictionary", "numberOfSubdomains 4; " + d};
        const auto ranks =
            runRanks("migrateRanks" + std::to_string(run++), files, 4, a, dt);
        const double worst = ranks.first;
        const std::string& log = ranks.second;
        const auto builds = listBuilds(log);
        std::cout << "    4 ranks, " << d << ": trajectories differ by "
            << worst << ", " << builds.first << " builds, particles changed"
            << " processor at " << builds.second << " of 200 steps\n";
        EXPECT_LT(worst, 1e-10) << d;
        EXPECT_EQ(builds.first, serialBuilds.first) << d;
        // The scene did what it is for: migration at most steps
        EXPECT_GT(builds.second, 100) << log;
    }
}

// refreshInterval n: the lists are built again every n evaluations in
// addition, and with them the universe (the displacement test measures
// from the search's positions of the last build, pairInteraction.H). The
// pairs found are those within range either way: the run equals the one
// without refreshes to round-off, on 4 ranks as in serial, and builds
// more often
TEST(pairHalo, refreshRebuildsUniverse)
{
    const double dt = 1e-3;
    const std::string laws = pairLaws.substr(0, pairLaws.rfind('}'));
    auto files = latticeFiles("0.05", 10, laws + " skin 2; }\n");
    testCase plain("refreshPlain", files);
    ASSERT_EQ(runInCase(plain.dir(), "emParticleFoam"), 0)
        << fileText(plain.dir()/"log.test");
    const auto a = trajectories(plain.dir(), dt);
    const long plainBuilds = listBuilds(fileText(plain.dir()/"log.test")).first;

    files = latticeFiles("0.05", 10, laws + " skin 2; refreshInterval 3; }\n");
    files["system/decomposeParDict"] =
        {"dictionary", "numberOfSubdomains 4; method simple;"
         " simpleCoeffs { n (4 1 1); delta 0.001; }"};
    testCase serial("refreshSerial", files);
    ASSERT_EQ(runInCase(serial.dir(), "emParticleFoam"), 0)
        << fileText(serial.dir()/"log.test");
    testCase parallel("refreshRanks", files);
    ASSERT_EQ(runParallel(parallel.dir(), 4), 0)
        << fileText(parallel.dir()/"log.test");
    const auto b = trajectories(serial.dir(), dt);
    const auto c = trajectories(parallel.dir(), dt);
    ASSERT_EQ(a.size(), b.size());
    ASSERT_EQ(a.size(), c.size());
    const long serialBuilds =
        listBuilds(fileText(serial.dir()/"log.test")).first;
    const long parallelBuilds =
        listBuilds(fileText(parallel.dir()/"log.test")).first;
    std::cout << "    builds: " << plainBuilds << " without refresh, "
        << serialBuilds << " serial and " << parallelBuilds
        << " on 4 ranks with refreshInterval 3; trajectories differ by "
        << largestDifference(a, b) << " (serial), " << largestDifference(a, c)
        << " (4 ranks)\n";
    EXPECT_LT(largestDifference(a, b), 1e-10);
    EXPECT_LT(largestDifference(a, c), 1e-10);
    EXPECT_GT(serialBuilds, plainBuilds);
    EXPECT_EQ(parallelBuilds, serialBuilds);
}
