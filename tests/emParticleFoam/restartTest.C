/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Restarts from disk: a run stopped at a write time and restarted from it
    equals the continuous run, with the step control still changing dt, in
    serial and on 2 ranks; dt never exceeds maxDeltaT while landing on the
    write times; a cloud whose particles all left stays empty on a restart;
    an interrupted write is refused with a message naming the time.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include "seriesDifference.H"
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>
#include <map>
#include <random>

using namespace emptest;

namespace
{

typedef std::pair<std::string, std::string> foamFile;
typedef std::map<std::string, foamFile> caseFiles;

const double maxDeltaT = 0.05;

foamFile controlDict(const std::string& endTime)
{
    return
    {
        "dictionary",
        "application emParticleFoam; startFrom latestTime; startTime 0;\n"
        "stopAt endTime; endTime " + endTime + "; deltaT 0.01;\n"
        "writeControl adjustableRunTime; writeInterval 0.2;\n"
        "writeFormat ascii; writePrecision 17; timeFormat general;\n"
        "timePrecision 10; runTimeModifiable false;\n"
    };
}

//- Eight charged particles with contact, friction, drag, E and B, two-way
//  coupled, the staggered iteration adapting dt (it still changes at the
//  write times)
caseFiles files
(
    const std::string& endTime,
    const std::string& walls,
    const double vy = 0.2
)
{
    std::ostringstream particles;
    for (int i = 0; i < 8; ++i)
    {
        const double x = 0.25 + 0.5*(i % 4);
        const double y = i < 4 ? 0.3 : 0.7;
        particles
            << "  { position (" << x << ' ' << y << ' ' << 0.5 << "); U ("
            << (i % 2 ? -0.4 : 0.4) << ' ' << (i < 4 ? -vy : vy)
            << " 0.05); }\n";
    }
    return
    {
        {"system/controlDict", controlDict(endTime)},
        {"system/fvSolution", {"dictionary",
            "solvers {\n"
            " p { solver PCG; preconditioner DIC; tolerance 1e-12;"
            " relTol 0; }\n"
            " pFinal { $p; }\n"
            "}\n"
            "PISO { momentumPredictor no; nCorrectors 2;"
            " nNonOrthogonalCorrectors 0; pRefCell 0; pRefValue 0; }\n"
            "staggered { tolerance 1e-4; Kd 4; maxDeltaT 0.05;"
            " minDeltaT 1e-7; }\n"}},
        {"system/decomposeParDict", {"dictionary",
            "numberOfSubdomains 2; method simple;\n"
            "simpleCoeffs { n (2 1 1); delta 0.001; }\n"}},
        {"constant/emCloudProperties", {"dictionary",
            "motion dynamic; coupling twoWay;\n"
            "integration { phi 0.5; tolerance 1e-13; maxIterations 50;"
            " subSteps 2; }\n"
            "forces { drag { law Chow; } lorentz {} }\n"
            "electricField { type uniform; value constant (0 0.5 0); }\n"
            "magneticField { type uniform; value constant (0 0 2); }\n"
            "pairInteractions { contact { model overlap; Kp 1e5; pp 2; }\n"
            " friction { Kf 10; muS 0.3; muD 0.2; } }\n"
            "initialParticles { radius 0.08; density 1000; charge 0.5;"
            " gamma 0; species 1;\n particles (\n" + particles.str()
          + " ); }\n"
            "patchInteraction { " + walls + " }\n"}}
    };
}


//- The numbers of a case file after its FoamFile header, in order
std::vector<double> numbers(const Foam::fileName& path)
{
    std::string text = fileText(path);
    const std::size_t header = text.find("FoamFile");
    if (header != std::string::npos)
    {
        text = text.substr(text.find('}', header) + 1);
    }
    for (char& c : text)
    {
        if (c == '(' || c == ')' || c == ';' || c == '{' || c == '}')
        {
            c = ' ';
        }
    }
    std::istringstream is(text);
    std::vector<double> values;
    std::string token;
    while (is >> token)
    {
        char* end = nullptr;
        const double v = std::strtod(token.c_str(), &end);
        if (end != token.c_str() && *end == '\0')
        {
            values.push_back(v);
        }
    }
    return values;
}


//- Largest difference of two files' numbers relative to the largest value
//  of the first; 1 if their counts differ or the first has none
double fileDifference(const Foam::fileName& a, const Foam::fileName& b)
{
    const std::vector<double> x(numbers(a)), y(numbers(b));
    if (x.empty() || x.size() != y.size())
    {
        return 1;
    }
    double scale = 1e-300, diff = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        scale = std::max(scale, std::abs(x[i]));
        diff = std::max(diff, std::abs(x[i] - y[i]));
    }
    return diff/scale;
}


//- The rows of timeSeries.dat of the run started at 'start'
std::vector<std::vector<double>> series
(
    const Foam::fileName& dir,
    const std::string& start
)
{
    std::ifstream is(dir/"postProcessing/emParticleFoam"/start/"timeSeries.dat");
    std::vector<std::vector<double>> rows;
    std::string line;
    while (std::getline(is, line))
    {
        if (!line.empty() && line[0] != '#')
        {
            std::istringstream ls(line);
            rows.emplace_back();
            double v;
            while (ls >> v)
            {
                rows.back().push_back(v);
            }
        }
    }
    return rows;
}


//- Set endTime of the case's controlDict (startFrom latestTime restarts)
void setEndTime(const Foam::fileName& dir, const std::string& endTime)
{
    const foamFile cd = controlDict(endTime);
    writeFoamFile(dir/"system/controlDict", cd.first, cd.second);
}


const char* walls = "walls { type rebound; e 1; }";

const std::vector<std::string> comparedFiles
{
    "U", "p", "particleForce", "lagrangian/emCloud/U",
    "lagrangian/emCloud/coordinates"
};


//- Compare run 'b' (restarted) with run 'a' (continuous) at time 'end'
//  under the folder 'sub' (processor0/1 or the case), and their time
//  series from 'restartAt' on
void expectSameRun
(
    const Foam::fileName& a,
    const Foam::fileName& b,
    const std::string& sub,
    const std::string& end
)
{
    for (const std::string& f : comparedFiles)
    {
        const Foam::fileName fa(a/sub/end/f), fb(b/sub/end/f);
        ASSERT_FALSE(numbers(fa).empty()) << fa;
        const double d = fileDifference(fa, fb);
        std::cout << "    " << sub << '/' << end << '/' << f
            << ": largest difference " << d << " of the largest value\n";
        EXPECT_LT(d, 1e-12) << fb;
    }
}


void expectSameSeries
(
    const std::vector<std::vector<double>>& continuous,
    const std::vector<std::vector<double>>& restarted,
    const double restartAt
)
{
    std::vector<std::vector<double>> tail;
    for (const auto& row : continuous)
    {
        if (row[0] > restartAt + 1e-9)
        {
            tail.push_back(row);
        }
    }
    ASSERT_EQ(tail.size(), restarted.size());
    double worst = 0;
    for (std::size_t r = 0; r < tail.size(); ++r)
    {
        // t, dt, K, w, restarts: the step control resumed where it was
        for (std::size_t c = 0; c < 5; ++c)
        {
            const double scale = std::max(1e-30, std::abs(tail[r][c]));
            worst =
                std::max(worst, std::abs(tail[r][c] - restarted[r][c])/scale);
        }
    }
    std::cout << "    time series after " << restartAt << ": " << tail.size()
        << " steps, largest relative difference of t, dt, K, w, restarts "
        << worst << "\n";
    EXPECT_LT(worst, 1e-10);
}

} // End anonymous namespace


// Serial: run A goes 0 -> 0.6 in one go, run B 0 -> 0.2, then restarts
// from its write time 0.2 (startFrom latestTime) to 0.6. At a write time
// the step control is mid-adaptation, so B continues only if the next dt
// was saved, and the particles' force on the fluid, the fluid and the
// particles are read back as they were. Every particle and field at 0.6
// agrees to 1e-12 of its largest value (measured: round-off; a dt taken
// from controlDict or a reverse force starting from zero differ by
// 1e-4..1e-2), and every step after 0.2 has the same t, dt, K and w.
// No step exceeds maxDeltaT: landing on the write times shortens only.
TEST(restart, restartedRunEqualsContinuousRun)
{
    testCase a("restartContinuous", files("0.6", walls));
    ASSERT_EQ(runInCase(a.dir(), "emParticleFoam"), 0)
        << fileText(a.dir()/"log.test");

    testCase b("restartRestarted", files("0.2", walls));
    ASSERT_EQ(runInCase(b.dir(), "emParticleFoam"), 0)
        << fileText(b.dir()/"log.test");
    setEndTime(b.dir(), "0.6");
    ASSERT_EQ(runInCase(b.dir(), "emParticleFoam"), 0)
        << fileText(b.dir()/"log.test");
    EXPECT_NE(fileText(b.dir()/"log.test").find("read 8 particles"),
        std::string::npos) << "the restart did not read the cloud";

    expectSameRun(a.dir(), b.dir(), "", "0.6");

    const auto rowsA = series(a.dir(), "0");
    expectSameSeries(rowsA, series(b.dir(), "0.2"), 0.2);

    // The step control changes dt across the write times, within maxDeltaT
    double dtMin = 1, dtMax = 0;
    for (const auto& row : rowsA)
    {
        EXPECT_LE(row[1], maxDeltaT*(1 + 1e-12)) << "at t = " << row[0];
        dtMin = std::min(dtMin, row[1]);
        dtMax = std::max(dtMax, row[1]);
    }
    std::cout << "    dt from " << dtMin << " to " << dtMax << " over "
        << rowsA.size() << " steps\n";
    EXPECT_LT(dtMin, 0.5*dtMax) << "dt did not adapt: a weak test";
}


// The same on 2 ranks (decomposed along x1, particles on both sides):
// the restarted parallel run equals the continuous parallel run in every
// processor's particles and fields.
TEST(restart, parallelRestartEqualsContinuousRun)
{
    testCase a("restartParallelContinuous", files("0.6", walls));
    ASSERT_EQ(runParallel(a.dir(), 2), 0) << fileText(a.dir()/"log.test");

    testCase b("restartParallelRestarted", files("0.2", walls));
    ASSERT_EQ(runParallel(b.dir(), 2), 0) << fileText(b.dir()/"log.test");
    setEndTime(b.dir(), "0.6");
    ASSERT_EQ
    (
        runInCase
        (
            b.dir(),
            mpirunCommand(2, "emParticleFoam")
        ),
        0
    ) << fileText(b.dir()/"log.test");

    for (const std::string proc : {"processor0", "processor1"})
    {
        expectSameRun(a.dir(), b.dir(), proc, "0.6");
    }
    expectSameSeries(series(a.dir(), "0"), series(b.dir(), "0.2"), 0.2);
}


//- The solver's command on nProcs ranks (1: serial)
std::string solverCommand(const int nProcs)
{
    return
        nProcs == 1
      ? "emParticleFoam"
      : mpirunCommand(nProcs, "emParticleFoam");
}


//- Run the continuous case a and the first part of the restarted case b,
//  on nProcs ranks (decomposed first when in parallel)
void runBoth(const testCase& a, const testCase& b, const int nProcs)
{
    for (const testCase* tc : {&a, &b})
    {
        const int status =
            nProcs == 1
          ? runInCase(tc->dir(), solverCommand(1))
          : runParallel(tc->dir(), nProcs);
        ASSERT_EQ(status, 0) << fileText(tc->dir()/"log.test");
    }
}


//- The restart case with the tangential spring for friction
caseFiles springFiles(const std::string& endTime)
{
    caseFiles f(files(endTime, walls));
    std::string& cloud = f["constant/emCloudProperties"].second;
    const std::string paper = "friction { Kf 10; muS 0.3; muD 0.2; }";
    cloud.replace
    (
        cloud.find(paper), paper.size(),
        "friction { model tangentialSpring; kt 20; etat 1; muS 0.3;"
        " muD 0.2; }"
    );
    // Two more particles, of opposite charges, touching along y: the field
    // presses them together, a contact lasting through the write times
    cloud.insert
    (
        cloud.find("particles (\n") + 12,
        "  { position (0.99 0.4 0.5); U (-0.1 0 0); charge 5; }\n"
        "  { position (0.99 0.5601 0.5); U (0.1 0 0); charge -5; }\n"
    );
    return f;
}


//- The number of contacts of a contactHistory file (-1 if none)
int nContacts(const Foam::fileName& path)
{
    const std::string text = fileText(path);
    const std::size_t at = text.find("ids");
    if (at == std::string::npos)
    {
        return -1;
    }
    std::istringstream is(text.substr(at + 3));
    int n = -1;
    is >> n;
    return n;
}


// Induced dipoles restart from disk: the moments are not state (each
// evaluation takes them from the applied field at the particles'
// positions), so the run stopped at 0.2 and restarted to 0.4 equals the
// continuous one: the particles' velocities and positions at 0.4 agree to
// 1e-12 of their largest value (dipoleChainCloud: pairs attracting head to
// tail across the cyclic pair, contact).
TEST(restart, dipoleRestartEqualsContinuousRun)
{
    const auto files = [](const std::string& endTime)
    {
        return withStillFluid
        ({
            {"system/controlDict", controlDict(endTime)},
            {"constant/emCloudProperties",
                {"dictionary", dipoleChainCloud(1000)}}
        });
    };
    testCase a("dipoleContinuous", files("0.4"));
    ASSERT_EQ(runInCase(a.dir(), "emParticleFoam"), 0)
        << fileText(a.dir()/"log.test");
    testCase b("dipoleRestarted", files("0.2"));
    ASSERT_EQ(runInCase(b.dir(), "emParticleFoam"), 0)
        << fileText(b.dir()/"log.test");
    setEndTime(b.dir(), "0.4");
    ASSERT_EQ(runInCase(b.dir(), "emParticleFoam"), 0)
        << fileText(b.dir()/"log.test");
    EXPECT_NE(fileText(b.dir()/"log.test").find("read 8 particles"),
        std::string::npos) << "the restart did not read the cloud";
    for (const char* f : {"U", "coordinates"})
    {
        const Foam::fileName fa(a.dir()/"0.4/lagrangian/emCloud"/Foam::word(f));
        const Foam::fileName fb(b.dir()/"0.4/lagrangian/emCloud"/Foam::word(f));
        ASSERT_FALSE(numbers(fa).empty()) << fa;
        const double d = fileDifference(fa, fb);
        std::cout << "    dipoles, 0.4/" << f << ": largest difference " << d
            << " of the largest value\n";
        EXPECT_LT(d, 1e-12) << fb;
    }
    // The particles did move (the restart has something to continue)
    EXPECT_GT(fileDifference(a.dir()/"0.4/lagrangian/emCloud/U",
        a.dir()/"0.2/lagrangian/emCloud/U"), 0.005);
}


// The contact history is state: the case above with the tangential
// spring (k_t 20 N/m) for friction, and a pair pressed together by the
// field (opposite charges), stopped at 0.2 with contacts in its
// history and restarted, equals the continuous run as above (1e-12 of the
// largest value, every step's t, dt, K, w to 1e-10), in serial and on 2
// ranks, and so does the history written at 0.6 (measured: 0 for all).
// The control: restarted without the history file (the pair's contact,
// sticking at 0.2 with |xi| = 3.5e-3 m, starts unloaded) the velocities
// at 0.6 differ by more than 1e-5 of the largest number of the file
// (measured 7.1e-5; 5e-4 m/s in the pair's velocities).
TEST(restart, tangentialSpringHistoryRestartsExactly)
{
    for (const int nProcs : {1, 2})
    {
        const std::string tag = std::to_string(nProcs);
        testCase a("restartSpringContinuous" + tag, springFiles("0.6"));
        testCase b("restartSpringRestarted" + tag, springFiles("0.2"));
        const std::string solver = solverCommand(nProcs);
        runBoth(a, b, nProcs);
        ASSERT_FALSE(HasFatalFailure());
        const Foam::fileName history
        (
            "uniform/lagrangian/emCloud/contactHistory"
        );
        // Each processor keeps the contacts of its own particles: the
        // contacts of all of them
        int n = 0;
        for
        (
            const std::string proc
          : nProcs == 1
          ? std::vector<std::string>{""}
          : std::vector<std::string>{"processor0", "processor1"}
        )
        {
            n += std::max(nContacts(b.dir()/proc/"0.2"/history), 0);
        }
        std::cout << "    " << nProcs << " rank(s): " << n
            << " contacts in the history at 0.2\n";
        ASSERT_GT(n, 0) << "no contact at the restart time: a weak test";

        setEndTime(b.dir(), "0.6");
        ASSERT_EQ(runInCase(b.dir(), solver), 0)
            << fileText(b.dir()/"log.test");
        EXPECT_NE
        (
            fileText(b.dir()/"log.test").find("read the contact history"),
            std::string::npos
        );
        for (const std::string proc : nProcs == 1
            ? std::vector<std::string>{""}
            : std::vector<std::string>{"processor0", "processor1"})
        {
            expectSameRun(a.dir(), b.dir(), proc, "0.6");
            const Foam::fileName ha(a.dir()/proc/"0.6"/history);
            const Foam::fileName hb(b.dir()/proc/"0.6"/history);
            if (nContacts(ha) > 0)
            {
                const double d = fileDifference(ha, hb);
                std::cout << "    " << proc << " contact history at 0.6:"
                    << " largest difference " << d << "\n";
                EXPECT_LT(d, 1e-12);
            }
        }
        expectSameSeries(series(a.dir(), "0"), series(b.dir(), "0.2"), 0.2);
    }

    // The control: the same restart without the history file differs
    testCase c("restartSpringNoHistory", springFiles("0.2"));
    ASSERT_EQ(runInCase(c.dir(), "emParticleFoam"), 0)
        << fileText(c.dir()/"log.test");
    ASSERT_EQ
    (
        runInCase
        (
            c.dir(), "rm 0.2/uniform/lagrangian/emCloud/contactHistory"
        ),
        0
    );
    setEndTime(c.dir(), "0.6");
    ASSERT_EQ(runInCase(c.dir(), "emParticleFoam"), 0)
        << fileText(c.dir()/"log.test");
    testCase a("restartSpringReference", springFiles("0.6"));
    ASSERT_EQ(runInCase(a.dir(), "emParticleFoam"), 0)
        << fileText(a.dir()/"log.test");
    const double d = fileDifference
    (
        a.dir()/"0.6/lagrangian/emCloud/U", c.dir()/"0.6/lagrangian/emCloud/U"
    );
    std::cout << "    without the history file: particle velocities at 0.6"
        << " differ by " << d << " of the largest\n";
    EXPECT_GT(d, 1e-5);
}


//- The restart case with contact walls (spring-dashpot, the paper's
//  friction) and two more particles pressed onto the wall y = 0 by the
//  field (charge -5 C in E_y = 0.5 V/m: 2.5 N, 2.1 kg), one beside the
//  processor boundary x = 1 of the 2-rank decomposition
caseFiles wallFiles(const std::string& endTime)
{
    caseFiles f
    (
        files
        (
            endTime,
            "walls { type contact; law { model springDashpot; kn 1e4;"
            " e 0.7; } friction { Kf 10; muS 0.3; muD 0.2; } }"
        )
    );
    std::string& cloud = f["constant/emCloudProperties"].second;
    cloud.insert
    (
        cloud.find("particles (\n") + 12,
        "  { position (0.5 0.0805 0.5); U (0.1 0 0); charge -5; }\n"
        "  { position (0.995 0.0805 0.3); U (0.05 0 0); charge -5; }\n"
    );
    return f;
}


// Contact walls keep no state of their own across steps: a run with two
// particles pressed onto a contact wall (in contact at the write time
// 0.2: overlaps 6.3e-5 and 4.9e-5 m, read from a run's positions; the
// second, started 5 mm before the processor boundary x = 1 of the 2-rank
// run, slides across it along the wall to x = 1.02), stopped at 0.2 and
// restarted, equals the continuous run as above, in serial and on 2
// ranks: every particle and field at 0.6 to 1e-12 of its largest value,
// every step's t, dt, K, w to 1e-10 (measured: 0 for all).
TEST(restart, contactWallRestartsExactly)
{
    for (const int nProcs : {1, 2})
    {
        const std::string tag = std::to_string(nProcs);
        testCase a("restartWallContinuous" + tag, wallFiles("0.6"));
        testCase b("restartWallRestarted" + tag, wallFiles("0.2"));
        const std::string solver = solverCommand(nProcs);
        runBoth(a, b, nProcs);
        ASSERT_FALSE(HasFatalFailure());
        setEndTime(b.dir(), "0.6");
        ASSERT_EQ(runInCase(b.dir(), solver), 0)
            << fileText(b.dir()/"log.test");
        for (const std::string proc : nProcs == 1
            ? std::vector<std::string>{""}
            : std::vector<std::string>{"processor0", "processor1"})
        {
            expectSameRun(a.dir(), b.dir(), proc, "0.6");
        }
        expectSameSeries(series(a.dir(), "0"), series(b.dir(), "0.2"), 0.2);
    }
}


// The contact history is keyed by particle id: a time whose particles
// share an id (here the id field edited so that two read 0) is refused
// with a message naming the id, not run with mixed-up contacts.
TEST(restart, tangentialSpringRefusesDuplicateIds)
{
    testCase tc("restartSpringDuplicateIds", springFiles("0.2"));
    ASSERT_EQ(runInCase(tc.dir(), "emParticleFoam"), 0)
        << fileText(tc.dir()/"log.test");
    // The second particle of the written list gets the first one's id
    // (the list is in cell order, not in id order)
    const Foam::fileName ids(tc.dir()/"0.2/lagrangian/emCloud/id");
    const std::string before = fileText(ids);
    ASSERT_EQ
    (
        runInCase
        (
            tc.dir(),
            "sed -i 's/^10(\\([0-9]*\\) [0-9]* /10(\\1 \\1 /' "
            "0.2/lagrangian/emCloud/id"
        ),
        0
    );
    const std::string after = fileText(ids);
    ASSERT_NE(after, before) << "the edit did not apply: a weak test";
    const std::string::size_type open = after.find("10(");
    ASSERT_NE(open, std::string::npos) << after;
    std::istringstream list(after.substr(open + 3));
    long first = -1, second = -2;
    list >> first >> second;
    ASSERT_EQ(first, second) << after;
    setEndTime(tc.dir(), "0.4");
    EXPECT_NE(runInCase(tc.dir(), "emParticleFoam"), 0);
    const std::string log = fileText(tc.dir()/"log.test");
    EXPECT_NE(log.find("have the id " + std::to_string(first)),
        std::string::npos) << log;
    EXPECT_FALSE(Foam::isDir(tc.dir()/"0.4"));
}


//- Reverse the particle list of every field file of the cloud at a time
//  (ascii, one particle per line; a uniform list "N{...}" stays)
void reverseCloudFiles(const Foam::fileName& cloudDir)
{
    for (const Foam::word& f : Foam::readDir(cloudDir))
    {
        std::istringstream is(fileText(cloudDir/f));
        std::vector<std::string> lines;
        std::string line;
        while (std::getline(is, line))
        {
            lines.push_back(line);
        }
        std::size_t open = 0;
        while (open < lines.size() && lines[open] != "(")
        {
            ++open;
        }
        std::size_t close = open;
        while (close < lines.size() && lines[close] != ")")
        {
            ++close;
        }
        if (close >= lines.size())
        {
            continue;
        }
        std::reverse(lines.begin() + open + 1, lines.begin() + close);
        std::ofstream os(cloudDir/f);
        for (const std::string& l : lines)
        {
            os << l << '\n';
        }
    }
}


//- Particle velocities by id at a time (the list order may differ)
std::map<long, std::vector<double>> velocitiesById
(
    const Foam::fileName& timeDir
)
{
    const std::vector<double> ids(numbers(timeDir/"lagrangian/emCloud/id"));
    const std::vector<double> U(numbers(timeDir/"lagrangian/emCloud/U"));
    std::map<long, std::vector<double>> byId;
    for (std::size_t i = 1; i < ids.size() && 3*i < U.size(); ++i)
    {
        byId[long(ids[i])] = {U[3*i - 2], U[3*i - 1], U[3*i]};
    }
    return byId;
}


// The cloud is kept in cell order (cellOrder.H): a restart whose written
// list is reversed is sorted at its first step; twelve particles in
// contact then give the continuous run, particle by particle (by id) and
// in the fluid, to round-off
TEST(restart, reorderedCloudGivesTheContinuousRun)
{
    auto twelve = [](const std::string& endTime)
    {
        caseFiles f(files(endTime, walls));
        std::string& cloud = f["constant/emCloudProperties"].second;
        cloud.insert
        (
            cloud.find("particles (\n") + 12,
            "  { position (0.99 0.4 0.5); U (-0.1 0 0); charge 5; }\n"
            "  { position (0.99 0.5601 0.5); U (0.1 0 0); charge -5; }\n"
            "  { position (1.5 0.5 0.3); U (0 0.1 0); }\n"
            "  { position (1.5 0.5 0.7); U (0 -0.1 0); }\n"
        );
        return f;
    };
    testCase a("restartReorderedContinuous", twelve("0.6"));
    testCase b("restartReordered", twelve("0.2"));
    for (const testCase* c : {&a, &b})
    {
        ASSERT_EQ(runInCase(c->dir(), "emParticleFoam"), 0)
            << fileText(c->dir()/"log.test");
    }
    const Foam::fileName cloudDir(b.dir()/"0.2/lagrangian/emCloud");
    const std::string before = fileText(cloudDir/"id");
    reverseCloudFiles(cloudDir);
    ASSERT_NE(fileText(cloudDir/"id"), before)
        << "the list was not reversed: a weak test";
    ASSERT_EQ(velocitiesById(b.dir()/"0.2").size(), 12u);

    setEndTime(b.dir(), "0.6");
    ASSERT_EQ(runInCase(b.dir(), "emParticleFoam"), 0)
        << fileText(b.dir()/"log.test");
    const auto Ua = velocitiesById(a.dir()/"0.6");
    const auto Ub = velocitiesById(b.dir()/"0.6");
    ASSERT_EQ(Ua.size(), 12u);
    ASSERT_EQ(Ub.size(), 12u);
    double scale = 0, diff = 0;
    for (const auto& entry : Ua)
    {
        const std::vector<double>& ub = Ub.at(entry.first);
        for (int k = 0; k < 3; ++k)
        {
            scale = std::max(scale, std::abs(entry.second[k]));
            diff = std::max(diff, std::abs(entry.second[k] - ub[k]));
        }
    }
    std::cout << "    reversed restart: particle velocities at 0.6 differ"
        << " by " << diff/scale << " of the largest\n";
    EXPECT_LT(diff/scale, 1e-9);
    const double dU = fileDifference(a.dir()/"0.6/U", b.dir()/"0.6/U");
    std::cout << "    fluid velocity at 0.6 differs by " << dU << "\n";
    EXPECT_LT(dU, 1e-9);
}


// Every particle (ballistic, 3 m/s across the walls) leaves through an
// escape patch before the write time 0.2;
// the restart from 0.2 reads an empty cloud, and does not inject the
// initial particles again.
TEST(restart, emptyCloudStaysEmpty)
{
    caseFiles f(files("0.2", "walls { type escape; }", 3));
    std::string& cloud = f["constant/emCloudProperties"].second;
    cloud.replace(cloud.find("motion dynamic"), 14, "motion ballistic");
    testCase tc("restartEmpty", f);
    ASSERT_EQ(runInCase(tc.dir(), "emParticleFoam"), 0)
        << fileText(tc.dir()/"log.test");
    const auto rows = series(tc.dir(), "0");
    ASSERT_FALSE(rows.empty());
    ASSERT_EQ(rows.back()[17], 0) << "particles left in the box: a weak test";

    setEndTime(tc.dir(), "0.4");
    ASSERT_EQ(runInCase(tc.dir(), "emParticleFoam"), 0)
        << fileText(tc.dir()/"log.test");
    const std::string log = fileText(tc.dir()/"log.test");
    EXPECT_NE(log.find("read 0 particles"), std::string::npos) << log;
    EXPECT_EQ(log.find("injected"), std::string::npos) << log;
    for (const auto& row : series(tc.dir(), "0.2"))
    {
        EXPECT_EQ(row[17], 0) << "at t = " << row[0];
    }
}


// A run killed while writing leaves a partial latest time. Each way it can
// be partial stops the restart with a message naming the time, and a
// non-zero exit (never a stack trace, never a silent re-injection):
// the solver's marker (written last) missing (with moveIncompleteTime
// no), the cloud's marker missing, the cloud folder missing, a
// per-particle field shorter than the positions.
TEST(restart, incompleteTimeIsRefused)
{
    struct damage
    {
        std::string name;
        std::string command;
        std::string message;
    };
    const std::vector<damage> cases
    {
        {"noSolverMarker", "rm 0.2/uniform/emParticleFoam",
            "uniform/emParticleFoam"},
        {"noCloudMarker", "rm 0.2/uniform/lagrangian/emCloud/cloudState",
            "incomplete cloud"},
        {"noCloudFolder", "rm -r 0.2/lagrangian", "incomplete cloud"},
        {"shortField",
            "sed -i 's/^8(([^)]*) /7(/' 0.2/lagrangian/emCloud/U",
            "per-particle field"}
    };
    for (const damage& d : cases)
    {
        testCase tc("restartIncomplete_" + d.name, files("0.2", walls));
        ASSERT_EQ(runInCase(tc.dir(), "emParticleFoam"), 0)
            << fileText(tc.dir()/"log.test");
        ASSERT_EQ(runInCase(tc.dir(), d.command), 0) << d.name;
        setEndTime(tc.dir(), "0.4");
        // Without the solver's marker the time is moved aside by default
        // (incompleteLatestTimeIsMovedAside); here the option stops instead
        const foamFile cd = controlDict("0.4");
        writeFoamFile
        (
            tc.dir()/"system/controlDict", cd.first,
            cd.second + "moveIncompleteTime no;\n"
        );
        EXPECT_NE(runInCase(tc.dir(), "emParticleFoam"), 0) << d.name;
        const std::string log = fileText(tc.dir()/"log.test");
        EXPECT_NE(log.find(d.message), std::string::npos) << d.name << log;
        EXPECT_NE(log.find("0.2"), std::string::npos) << d.name << log;
        EXPECT_EQ(log.find("stack trace"), std::string::npos) << d.name << log;
        EXPECT_EQ(log.find("injected"), std::string::npos) << d.name << log;
        EXPECT_FALSE(Foam::isDir(tc.dir()/"0.4")) << d.name;
    }
}



//- The restart case at the fixed deltaT (sequential coupling), written
//  every 'interval' (the mixed serial and parallel runs below take the
//  same steps whatever the decomposition)
caseFiles fixedStepFiles
(
    const std::string& endTime,
    const std::string& interval,
    const int nProcs
)
{
    caseFiles f(files(endTime, walls));
    std::string& cd = f["system/controlDict"].second;
    cd.replace(cd.find("writeInterval 0.2"), 17, "writeInterval " + interval);
    // The flow prescribed (uniform), the particles coupled one way: no
    // mesh field that an iterate across a processor boundary would see
    // extrapolated (README, limits), so that parallel equals serial
    f["constant/transportProperties"] =
        {"dictionary", "nu 1e-2; rho 1000; flow prescribed;"};
    std::string& cloud = f["constant/emCloudProperties"].second;
    cloud.replace(cloud.find("coupling twoWay"), 15, "coupling oneWay");
    std::string& fv = f["system/fvSolution"].second;
    fv = fv.substr(0, fv.find("staggered"));
    f["system/decomposeParDict"].second =
        "numberOfSubdomains " + std::to_string(nProcs) + "; method simple;\n"
        "simpleCoeffs { n (" + std::to_string(nProcs) + " 1 1);"
        " delta 0.001; }\n";
    return f;
}


//- The particles of a time's cloud (ascii) by id: x y z Ux Uy Uz
std::map<long, std::vector<double>> particlesById(const Foam::fileName& t)
{
    const Foam::fileName c(t/"lagrangian/emCloud");
    const std::vector<double> id(numbers(c/"id")), x(numbers(c/"positions")),
        U(numbers(c/"U"));
    std::map<long, std::vector<double>> p;
    if (id.empty() || x.size() != 4*(id.size() - 1) + 1
     || U.size() != 3*(id.size() - 1) + 1)
    {
        return p;
    }
    for (std::size_t i = 0; i + 1 < id.size(); ++i)
    {
        p[std::lround(id[i + 1])] =
        {
            x[1 + 4*i], x[2 + 4*i], x[3 + 4*i],
            U[1 + 3*i], U[2 + 3*i], U[3 + 3*i]
        };
    }
    return p;
}


//- The largest difference of two times' clouds of eight particles,
//  matched by id (a reconstructed cloud is in processor order), relative
//  to the largest position or velocity; a failure and 1 when the clouds
//  do not hold the same eight ids
double particlesDifference(const Foam::fileName& ta, const Foam::fileName& tb)
{
    const auto a = particlesById(ta);
    const auto b = particlesById(tb);
    if (a.size() != 8u || b.size() != a.size())
    {
        ADD_FAILURE() << a.size() << " particles in " << ta << ", "
            << b.size() << " in " << tb << " (8 expected)";
        return 1;
    }
    double scale = 1e-300, worst = 0;
    for (const auto& p : a)
    {
        const auto q = b.find(p.first);
        if (q == b.end())
        {
            ADD_FAILURE() << "id " << p.first << " not in " << tb;
            return 1;
        }
        for (std::size_t c = 0; c < p.second.size(); ++c)
        {
            scale = std::max(scale, std::abs(p.second[c]));
            worst = std::max(worst, std::abs(p.second[c] - q->second[c]));
        }
    }
    return worst/scale;
}


//- Run a step of a mixed chain, failing the test with the log if it fails
void chainStep(const Foam::fileName& dir, const std::string& command)
{
    ASSERT_EQ(runInCase(dir, command), 0)
        << command << ":\n" << fileText(dir/"log.test");
}


// Serial and parallel mix across restarts as OpenFOAM users work: serial
// to 0.1, decomposePar -latestTime, 2 ranks to 0.2, reconstructPar
// -latestTime, serial to 0.3, decomposePar again, 2 ranks to 0.4,
// reconstructPar (all times), decomposePar -latestTime on 3, 3 ranks to
// 0.5, reconstructPar -latestTime, serial to 0.6. decomposePar copies the
// case's uniform folder (the cloud's marker) to every processor and
// reconstructPar copies processor 0's: each restart must read its cloud
// (the marker's count is the whole cloud's there), and the end equals the
// serial run that did not change, every particle and field to 1e-9 of
// its largest value (the round-off of the parallel sums and of the
// pressure solver's 1e-12). A time whose copied marker disagrees with the
// whole cloud (nParticlesTotal edited) is still refused.
TEST(restart, serialAndParallelMixAcrossRestarts)
{
    testCase a("restartMixedReference", fixedStepFiles("0.6", "0.1", 2));
    chainStep(a.dir(), "emParticleFoam");

    testCase b("restartMixed", fixedStepFiles("0.1", "0.1", 2));
    const Foam::fileName dir(b.dir());
    const auto stage = [&](const std::string& endTime, const int nProcs)
    {
        const caseFiles f(fixedStepFiles(endTime, "0.1", nProcs));
        for (const std::string file : {"system/controlDict",
            "system/decomposeParDict"})
        {
            writeFoamFile
            (
                dir/file, f.at(file).first, f.at(file).second
            );
        }
    };
    const std::string decompose =
        "decomposePar -latestTime -force > log.decomposePar 2>&1";
    const std::string reconstruct =
        "reconstructPar -latestTime > log.reconstructPar 2>&1";

    chainStep(dir, "emParticleFoam");
    stage("0.2", 2);
    chainStep(dir, decompose + " && " + mpirunCommand(2, "emParticleFoam"));
    stage("0.3", 2);
    chainStep(dir, reconstruct + " && emParticleFoam");
    EXPECT_NE(fileText(dir/"log.test").find("read 8 particles"),
        std::string::npos) << fileText(dir/"log.test");
    stage("0.4", 2);
    chainStep(dir, decompose + " && " + mpirunCommand(2, "emParticleFoam"));
    stage("0.5", 3);
    chainStep
    (
        dir,
        "reconstructPar > log.reconstructPar 2>&1 && " + decompose + " && "
      + mpirunCommand(3, "emParticleFoam")
    );
    stage("0.6", 3);
    chainStep(dir, reconstruct + " && emParticleFoam");

    const double worst = particlesDifference(a.dir()/"0.6", dir/"0.6");
    std::cout << "    mixed chain, particles at 0.6: largest difference "
        << worst << " of the largest position or velocity\n";
    EXPECT_LT(worst, 1e-9);

    // A copied marker that disagrees with the whole cloud is refused
    chainStep(dir, decompose);
    chainStep
    (
        dir,
        "sed -i 's/^nParticlesTotal .*/nParticlesTotal 9;/'"
        " processor1/0.6/uniform/lagrangian/emCloud/cloudState"
    );
    stage("0.7", 3);
    EXPECT_NE(runInCase(dir, mpirunCommand(3, "emParticleFoam")), 0);
    const std::string log = fileText(dir/"log.test");
    EXPECT_NE(log.find("over all processors"), std::string::npos) << log;
    EXPECT_FALSE(Foam::isDir(dir/"processor0/0.7"));
}


// The particles' own contrasts are state written with each time (the
// lagrangian field beta): the dipole chain (particles 1 and 2 of beta 0.3
// and 0.9, the others the law's 0.6) run in serial to 0.2, decomposePar
// -latestTime, 2 ranks to 0.4, reconstructPar -latestTime, equals the
// serial run to 0.4, every particle by id to 1e-9 of the largest position
// or velocity (the round-off of the parallel sums), and the reconstructed
// field beta holds each particle's contrast. A run that lost them (every
// particle the law's 0.6 after the restart) differs by 7e-2 of the
// largest value (measured).
TEST(restart, dipoleContrastsThroughDecomposeAndReconstruct)
{
    const auto files = [](const std::string& endTime)
    {
        caseFiles f(withStillFluid
        ({
            {"system/controlDict", controlDict(endTime)},
            {"constant/emCloudProperties",
                {"dictionary", dipoleChainCloud(1000)}}
        }));
        f["system/decomposeParDict"] =
        {
            "dictionary",
            "numberOfSubdomains 2; method simple;\n"
            "simpleCoeffs { n (2 1 1); delta 0.001; }\n"
        };
        return f;
    };
    testCase a("contrastsSerial", files("0.4"));
    chainStep(a.dir(), "emParticleFoam");
    testCase b("contrastsMixed", files("0.2"));
    chainStep(b.dir(), "emParticleFoam");
    setEndTime(b.dir(), "0.4");
    chainStep
    (
        b.dir(),
        "decomposePar -latestTime -force > log.decomposePar 2>&1 && "
      + mpirunCommand(2, "emParticleFoam")
      + " && reconstructPar -latestTime > log.reconstructPar 2>&1"
    );
    ASSERT_FALSE(HasFatalFailure());

    const double worst = particlesDifference(a.dir()/"0.4", b.dir()/"0.4");
    std::cout << "    contrasts, serial vs decomposed and reconstructed at"
        << " 0.4: largest difference " << worst << '\n';
    EXPECT_LT(worst, 1e-9);

    const Foam::fileName c(b.dir()/"0.4/lagrangian/emCloud");
    const std::vector<double> id(numbers(c/"id")), beta(numbers(c/"beta"));
    ASSERT_EQ(beta.size(), id.size());
    ASSERT_EQ(id.size(), 9u);
    for (std::size_t i = 1; i < id.size(); ++i)
    {
        const long n = std::lround(id[i]);
        EXPECT_EQ(beta[i], n == 1 ? 0.3 : n == 2 ? 0.9 : 0.6) << "id " << n;
    }
}


// With adaptive steps the steps that land on the write times depend on
// where the write times are counted from: a restart counted them from its
// own start time (0.18 + 0.02 is not 10 x 0.02 to the bit), so its next
// dt differed in the last bits (0.020000000000000018 against
// 0.01999999999999999). The solver counts them from where the run began
// (writeOrigin in uniform/emParticleFoam) and takes the time value from
// uniform/time: the case of restartedRunEqualsContinuousRun written every
// 0.02, restarted from 0.18, takes the continuous run's t and dt in every
// step (==) and ends with every compared file equal.
TEST(restart, restartTakesTheTimeValueOfUniformTime)
{
    caseFiles f(files("0.3", walls));
    std::string& cd = f["system/controlDict"].second;
    cd.replace(cd.find("writeInterval 0.2"), 17, "writeInterval 0.02");
    testCase a("restartTimeValueContinuous", f);
    chainStep(a.dir(), "emParticleFoam");
    const std::string restartAt = "0.18";

    // The restarted case: the continuous one up to restartAt
    testCase b("restartTimeValueRestarted", f);
    chainStep
    (
        b.dir(),
        "cp -r '" + a.dir() + "'/[0-9]* . && rm -rf $(ls -d [0-9]* | awk"
        " '$1 > " + restartAt + "')"
    );
    ASSERT_TRUE(Foam::isDir(b.dir()/restartAt));
    chainStep(b.dir(), "emParticleFoam");

    const auto rowsA = series(a.dir(), "0");
    const auto rowsB = series(b.dir(), restartAt);
    std::size_t from = 0;
    while (from < rowsA.size() && rowsA[from][0] <= rowsB.front()[0] - 1e-9)
    {
        ++from;
    }
    ASSERT_EQ(rowsA.size() - from, rowsB.size());
    for (std::size_t r = 0; r < rowsB.size(); ++r)
    {
        EXPECT_EQ(rowsA[from + r][0], rowsB[r][0]) << "t, row " << r;
        EXPECT_EQ(rowsA[from + r][1], rowsB[r][1]) << "dt, row " << r;
    }
    for (const std::string& file : comparedFiles)
    {
        EXPECT_EQ(fileDifference(a.dir()/"0.3"/file, b.dir()/"0.3"/file), 0)
            << file;
    }
}



// startFrom latestTime on a case whose latest time a killed run did not
// finish (no uniform/emParticleFoam, the solver's marker written last):
// the time is moved aside to <time>.incomplete, never deleted, with a
// warning naming it, and the run resumes from the time before it and
// equals the continuous run (every particle and field at the end to
// 1e-12). In serial, and on 2 ranks with the marker missing on one
// processor only: the folder is moved on both.
TEST(restart, incompleteLatestTimeIsMovedAside)
{
    for (const int nProcs : {1, 2})
    {
        const std::string tag = std::to_string(nProcs);
        testCase a("restartAsideContinuous" + tag, files("0.6", walls));
        testCase b("restartAside" + tag, files("0.4", walls));
        runBoth(a, b, nProcs);
        ASSERT_FALSE(HasFatalFailure());
        chainStep
        (
            b.dir(),
            std::string(nProcs == 1 ? "rm " : "rm processor1/")
          + "0.4/uniform/emParticleFoam"
        );
        setEndTime(b.dir(), "0.6");
        chainStep(b.dir(), solverCommand(nProcs));
        const std::string log = fileText(b.dir()/"log.test");
        EXPECT_NE(log.find("The latest time 0.4 was incomplete"),
            std::string::npos) << log;
        EXPECT_NE(log.find("moved aside to 0.4.incomplete"),
            std::string::npos) << log;
        const std::vector<std::string> dirs
        (
            nProcs == 1
          ? std::vector<std::string>{""}
          : std::vector<std::string>{"processor0", "processor1"}
        );
        for (const std::string& d : dirs)
        {
            EXPECT_TRUE(Foam::isDir(b.dir()/d/"0.4.incomplete")) << d;
            expectSameRun(a.dir(), b.dir(), d, "0.6");
        }
    }
}


// Fault injection: the run of restartedRunEqualsContinuousRun written
// every step is killed with SIGKILL at five random moments (0.3-2 s),
// resumed each time with startFrom latestTime and no hand work, and ends
// equal to the uninterrupted run to the bit (every compared file byte for
// byte), in ascii and in binary. A kill inside a write (its time is then
// moved aside, the count is printed) is a matter of chance here: the
// writes of this small case take milliseconds; the moved-aside time
// itself is tested by incompleteLatestTimeIsMovedAside.
TEST(restart, killedRunsResumeToTheUninterruptedRun)
{
    std::mt19937 random(std::random_device{}());
    std::uniform_real_distribution<double> delay(0.3, 2.0);
    for (const std::string format : {"ascii", "binary"})
    {
        caseFiles f(files("0.6", walls));
        std::string& cd = f["system/controlDict"].second;
        const std::string every = "writeControl adjustableRunTime;";
        cd.replace(cd.find(every), every.size(), "writeControl timeStep;");
        cd.replace(cd.find("writeInterval 0.2"), 17, "writeInterval 1");
        cd.replace(cd.find("writeFormat ascii"), 17, "writeFormat " + format);
        testCase a("restartKillContinuous" + format, f);
        chainStep(a.dir(), "emParticleFoam");
        testCase b("restartKilled" + format, f);

        std::ostringstream kills;
        kills.precision(2);
        for (int k = 0; k < 5; ++k)
        {
            const double d = delay(random);
            kills << ' ' << std::fixed << d;
            runInCase
            (
                b.dir(),
                // after ';': the solver itself in the background (not a
                // subshell of the 'cd' before it), so that $! is its pid
                "true; emParticleFoam > log.killed 2>&1 & pid=$!; sleep "
              + std::to_string(d) + "; kill -9 $pid; wait $pid"
            );
        }
        chainStep(b.dir(), "emParticleFoam");
        int nAside = 0;
        for (const Foam::fileName& d : Foam::readDir(b.dir(),
            Foam::fileName::DIRECTORY))
        {
            nAside += d.find(".incomplete") != std::string::npos;
        }
        std::cout << "    " << format << ": killed after" << kills.str()
            << " s; " << nAside << " incomplete times moved aside\n";
        for (const std::string& file : comparedFiles)
        {
            EXPECT_EQ
            (
                fileText(a.dir()/"0.6"/file), fileText(b.dir()/"0.6"/file)
            ) << format << ' ' << file;
        }
    }
}


namespace
{

//- Columns of timeSeries.dat (0-based): fluid solves, skipped, why
//  iterated, the bound of w, the inexact solves
const std::size_t colSolves = 27, colSkipped = 28, colWhy = 29,
    colBound = 30, colInexact = 31;

//- Ten small particles in fluid of density 1000 in the periodic box (the
//  weak coupling of couplingTest's skipConfirmingSolveInWeakCoupling):
//  steps without their confirming fluid solve once the fluid has started,
//  steps iterated by the bound before (none starts on a cell face, where
//  serial and parallel could find different cells). The fluid velocity
//  of the particle's cell: cellPoint differs between serial and 2 ranks
//  by 1e-6 of the particle velocity in this periodic box, skipping or
//  not (measured; cell: 1e-15). Writes every 0.1 s to endTime
caseFiles skippingFiles(const std::string& endTime, const std::string& more)
{
    std::ostringstream particles;
    for (int i = 0; i < 10; ++i)
    {
        particles
            << "  { position (" << 0.11 + 0.18*i << ' ' << 0.15 + 0.07*i
            << ' ' << 0.85 - 0.07*i << "); U (0.3 " << 0.01*i
            << " -0.1); radius 0.01; }\n";
    }
    caseFiles f(periodicBoxFiles());
    f["system/controlDict"] =
    {
        "dictionary",
        "application emParticleFoam; startFrom latestTime; startTime 0;\n"
        "stopAt endTime; endTime " + endTime + "; deltaT 0.02;\n"
        "writeControl adjustableRunTime; writeInterval 0.1;\n"
        "writeFormat ascii; writePrecision 17; timeFormat general;\n"
        "timePrecision 10; runTimeModifiable false;\n"
    };
    f["system/fvSolution"] = fvSolutionFile
    (
        "staggered { tolerance 1e-3; Kd 10; maxDeltaT 0.02; " + more + "}\n"
    );
    f["system/decomposeParDict"] =
        files(endTime, walls)["system/decomposeParDict"];
    f["constant/transportProperties"] = {"dictionary", "nu 1e-2; rho 1000;"};
    f["constant/emCloudProperties"] =
    {
        "dictionary",
        "motion dynamic; coupling twoWay;\n"
        "integration { phi 0.5; tolerance 1e-12; maxIterations 50; }\n"
        "fluidVelocity { interpolation cell; }\n"
        "forces { drag { law Chow; } }\n"
        "initialParticles { density 5000; charge 0; gamma 0; species 1;\n"
        " particles (\n" + particles.str() + " ); }\npatchInteraction {}\n"
    };
    return f;
}


//- Rows of a time series that skipped their confirming solve, that
//  iterated because the bound was above TOL, and that solved inexactly
std::vector<int> decisions(const std::vector<std::vector<double>>& rows)
{
    std::vector<int> n(3, 0);
    for (const auto& row : rows)
    {
        n[0] += row[colSkipped] != 0;
        n[1] += row[colWhy] == 1;
        n[2] += row[colInexact] != 0;
    }
    return n;
}


//- Every row of b has a's fluid solves, skip decision and reason to
//  iterate exactly (their number of rows checked by the caller)
void expectSameDecisions
(
    const std::vector<std::vector<double>>& a,
    const std::vector<std::vector<double>>& b
)
{
    for (std::size_t r = 0; r < a.size() && r < b.size(); ++r)
    {
        for
        (
            const std::size_t c : {colSolves, colSkipped, colWhy, colInexact}
        )
        {
            EXPECT_EQ(a[r][c], b[r][c]) << "t = " << a[r][0] << ", column "
                << c;
        }
    }
}


//- The run to 0.3 s in one go (a) and stopped at 0.1, restarted from its
//  time 0.1 to 0.3 (b), both serial: b's rows equal a's after 0.1 in
//  every column (the skip decisions and the bound included), the fields
//  and particles at 0.3 to round-off; at least 3 steps after the restart
//  have the decision 'weak' of decisions() (else the test is weak)
void expectRestartEqualsContinuous
(
    const std::string& name,
    const std::string& more,
    const int weak
)
{
    testCase a(name + "Continuous", skippingFiles("0.3", more));
    ASSERT_EQ(runInCase(a.dir(), "emParticleFoam"), 0)
        << fileText(a.dir()/"log.test");
    testCase b(name + "Restarted", skippingFiles("0.1", more));
    ASSERT_EQ(runInCase(b.dir(), "emParticleFoam"), 0)
        << fileText(b.dir()/"log.test");
    writeFoamFile
    (
        b.dir()/"system/controlDict", "dictionary",
        skippingFiles("0.3", more).at("system/controlDict").second
    );
    ASSERT_EQ(runInCase(b.dir(), "emParticleFoam"), 0)
        << fileText(b.dir()/"log.test");

    expectSameRun(a.dir(), b.dir(), "", "0.3");
    std::vector<std::vector<double>> tail;
    for (const auto& row : series(a.dir(), "0"))
    {
        if (row[0] > 0.1 + 1e-9)
        {
            tail.push_back(row);
        }
    }
    const auto restarted = series(b.dir(), "0.1");
    ASSERT_EQ(tail.size(), restarted.size());
    const std::vector<int> n = decisions(tail);
    const double worst = seriesDifference(tail, restarted);
    std::cout << "    after the restart: " << tail.size() << " steps, "
        << n[0] << " skipped, " << n[1] << " iterated by the bound, " << n[2]
        << " with inexact solves; largest difference of any column "
        << worst << " of its largest\n";
    EXPECT_GE(n[weak], 3) << "decision " << weak << " too rare after the"
        << " restart: a weak test";
    expectSameDecisions(tail, restarted);
    EXPECT_LT(worst, 1e-12);
}

} // End anonymous namespace


// Skipping the confirming solve across a restart (doc/numerics.md Sec. 13,
// 15): nothing of the skip crosses a step but the particle force of the
// accepted iterate (written with each time as particleForce) and, with
// inexactInnerSolves, the last step's K and w_1 (uniform/emParticleFoam).
// The run stopped at 0.1 and restarted equals the continuous one in every
// column of the time series after 0.1 (the skip decisions, the bound and
// the inexact solves included) and in its fields at 0.3: with the skip
// (skipConfirmingSolve yes, the default) and with the skip off and the
// inner iterates inexact (whose choice of iterates reads K and w_1 of
// the step before the restart).
TEST(restart, skippedConfirmingSolvesRestartAsContinuous)
{
    expectRestartEqualsContinuous("restartSkip", "", 0);
    expectRestartEqualsContinuous
    (
        "restartInexact", "skipConfirmingSolve no; inexactInnerSolves yes; ",
        2
    );
}


// The same scene on 2 ranks (decomposed along x, particles on both
// sides) against serial: the same steps, and every step the same fluid
// solves, skip decision and reason to iterate. The bound of w is the same
// to round-off (the momentum matrix's coefficients across processor faces
// taken from the other side, as an interior face's, doc/numerics.md Sec.
// 13), so a decision can flip only where the bound is within round-off of
// TOL, as a w_K at TOL can. Every column within 1e-9 of its largest.
TEST(parallel, skippedConfirmingSolvesEqualSerial)
{
    testCase a("skipSerial", skippingFiles("0.3", ""));
    ASSERT_EQ(runInCase(a.dir(), "emParticleFoam"), 0)
        << fileText(a.dir()/"log.test");
    testCase b("skipParallel", skippingFiles("0.3", ""));
    ASSERT_EQ(runParallel(b.dir(), 2), 0) << fileText(b.dir()/"log.test");
    const auto rowsA = series(a.dir(), "0"), rowsB = series(b.dir(), "0");
    ASSERT_EQ(rowsA.size(), rowsB.size());
    const std::vector<int> n = decisions(rowsA);
    EXPECT_GE(n[0], 5) << "too few skips: a weak test";
    EXPECT_GE(n[1], 1) << "no step iterated by the bound: a weak test";
    expectSameDecisions(rowsA, rowsB);
    const double worst = seriesDifference(rowsA, rowsB);
    double bound = 0;
    for (std::size_t r = 0; r < rowsA.size(); ++r)
    {
        if (rowsA[r][colBound] > 0)
        {
            bound = std::max
            (
                bound,
                std::abs(rowsA[r][colBound] - rowsB[r][colBound])
               /rowsA[r][colBound]
            );
        }
    }
    std::cout << "    serial vs 2 ranks: " << rowsA.size() << " steps, "
        << n[0] << " skipped, " << n[1] << " iterated by the bound;"
        << " largest difference " << worst << " of a column's largest,"
        << " of the bound " << bound << " of itself\n";
    EXPECT_LT(worst, 1e-9);
    EXPECT_LT(bound, 1e-9);
}


// ************************************************************************* //
