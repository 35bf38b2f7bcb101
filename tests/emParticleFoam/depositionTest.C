/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Where particles land (depositionFunctionObject.H): counts per patch and
    per region, landings and areal densities against straight ballistic
    paths computed here; the balance, serial = parallel and restarted =
    continuous from disk (2 ranks); bad regions refused naming the file
    and key before anything is written.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include "emParticleCloud.H"
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

using namespace emptest;

namespace
{

typedef std::pair<std::string, std::string> foamFile;
typedef std::map<std::string, foamFile> caseFiles;
typedef std::vector<std::vector<std::string>> csvRows;

//- The 2 x 1 x 1 box with an inlet (x = 0) and an outlet (x = 2), a floor
//  (y = 0) and walls
const char* ductMesh =
    "scale 1;\n"
    "vertices ((0 0 0) (2 0 0) (2 1 0) (0 1 0)"
    " (0 0 1) (2 0 1) (2 1 1) (0 1 1));\n"
    "blocks (hex (0 1 2 3 4 5 6 7) (10 5 5) simpleGrading (1 1 1));\n"
    "boundary (\n"
    " inlet { type patch; faces ((0 4 7 3)); }\n"
    " outlet { type patch; faces ((1 2 6 5)); }\n"
    " floor { type wall; faces ((0 1 5 4)); }\n"
    " walls { type wall; faces ((3 7 6 2) (0 3 2 1) (4 5 6 7)); }\n"
    ");\n";

//- A face zone of the floor's faces with x < 1 (the box region's faces)
const char* zoneDict =
    "actions (\n"
    " { name floorLeft; type faceSet; action new; source patchToFace;"
    " sourceInfo { patch floor; } }\n"
    " { name floorLeft; type faceSet; action subset; source boxToFace;"
    " sourceInfo { box (0 -0.01 0) (1 0.01 1); } }\n"
    " { name damaged; type faceZoneSet; action new; source setToFaceZone;"
    " sourceInfo { faceSet floorLeft; } }\n"
    ");\n";

const double vy = -0.3;

//- Particle k of 24: on a 4 x 2 x 3 grid, moving down at vy and along x
//  at one of six speeds, some out of the inlet or the outlet first
void particle(const int k, double x[3], double U[3])
{
    x[0] = 0.41 + 0.4*(k % 4);
    x[1] = 0.31 + 0.3*((k/4) % 2);
    x[2] = 0.25 + 0.25*(k/8);
    U[0] = 0.25*((k % 6) - 2.5);
    U[1] = vy;
    U[2] = 0.07*((k % 5) - 2);
}

std::string particles()
{
    std::ostringstream os;
    os.precision(17);
    for (int k = 0; k < 24; ++k)
    {
        double x[3], U[3];
        particle(k, x, U);
        os  << "  { position (" << x[0] << ' ' << x[1] << ' ' << x[2]
            << "); U (" << U[0] << ' ' << U[1] << ' ' << U[2] << "); }\n";
    }
    return os.str();
}

foamFile controlDict(const std::string& endTime)
{
    return
    {
        "dictionary",
        "application emParticleFoam; startFrom latestTime; startTime 0;\n"
        "stopAt endTime; endTime " + endTime + "; deltaT 0.05;\n"
        "writeControl adjustableRunTime; writeInterval 0.5;\n"
        "writeFormat ascii; writePrecision 17; timeFormat general;\n"
        "timePrecision 10; runTimeModifiable false;\n"
    };
}

std::string cloudFile
(
    const std::string& regions,
    const std::string& floor = "floor { type stick; }",
    const std::string& radius = "1e-3"
)
{
    return
        cloudProperties
        (
            "ballistic", particles(),
            "inlet { type escape; } outlet { type escape; } " + floor
          + " walls { type rebound; e 1; }",
            "radius " + radius + "; density 2000; charge 0; gamma 0;"
            " species 1;"
        )
      + "deposition { interval 1; regions { " + regions + " } }\n";
}

const std::string regions =
    "left { patch floor; box (0 -0.01 0) (1 0.01 1); }"
    " zone { patch floor; faceZone damaged; }";

caseFiles files(const std::string& endTime)
{
    return
    {
        {"system/blockMeshDict", {"dictionary", ductMesh}},
        {"system/topoSetDict", {"dictionary", zoneDict}},
        {"system/controlDict", controlDict(endTime)},
        {"system/decomposeParDict", {"dictionary",
            "numberOfSubdomains 2; method simple;\n"
            "simpleCoeffs { n (2 1 1); delta 0.001; }\n"}},
        {"constant/transportProperties", {"dictionary",
            "nu 1e-2; rho 1000; flow prescribed;\n"}},
        {"0/U", {"volVectorField",
            "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (0 0 0);\n"
            "boundaryField { \".*\" { type fixedValue;"
            " value uniform (0 0 0); } }"}},
        {"0/p", {"volScalarField",
            "dimensions [0 2 -2 0 0 0 0];\ninternalField uniform 0;\n"
            "boundaryField { \".*\" { type zeroGradient; } }"}},
        {"constant/emCloudProperties", {"dictionary", cloudFile(regions)}}
    };
}

csvRows csv(const Foam::fileName& path)
{
    csvRows rows;
    std::ifstream is(path);
    std::string line;
    while (std::getline(is, line))
    {
        rows.emplace_back();
        std::istringstream ls(line);
        std::string cell;
        while (std::getline(ls, cell, ','))
        {
            rows.back().push_back(cell);
        }
    }
    return rows;
}

//- The column of the given header in rows (-1: none)
int column(const csvRows& rows, const std::string& name)
{
    for (std::size_t c = 0; c < rows[0].size(); ++c)
    {
        if (rows[0][c] == name)
        {
            return c;
        }
    }
    ADD_FAILURE() << "no column " << name;
    return -1;
}

//- Where each particle of the straight paths ends: on the floor at
//  t = y0/|vy| if it is then inside (0, 2) in x, else out of the inlet or
//  the outlet
struct fate
{
    int id;
    double t;
    double x;
    std::string patch;
};

//- Particle k's start: its height and its velocity along x
std::pair<double, double> heightAndUx(const int k)
{
    double x[3], U[3];
    particle(k, x, U);
    return {x[1], U[0]};
}

std::vector<fate> predictedFates()
{
    std::vector<fate> fates;
    for (int k = 0; k < 24; ++k)
    {
        double x[3], U[3];
        particle(k, x, U);
        const double tFloor = x[1]/-vy;
        const double xFloor = x[0] + U[0]*tFloor;
        if (xFloor <= 0 || xFloor >= 2)
        {
            fates.push_back({k, (U[0] < 0 ? -x[0] : 2 - x[0])/U[0], 0,
                U[0] < 0 ? "inlet" : "outlet"});
        }
        else
        {
            fates.push_back({k, tFloor, xFloor, "floor"});
        }
    }
    return fates;
}

//- The counts of deposition.csv at time t (its row), by column name
std::map<std::string, long> countsAt(const csvRows& rows, const double t)
{
    std::map<std::string, long> counts;
    for (std::size_t r = 1; r < rows.size(); ++r)
    {
        if (std::abs(std::stod(rows[r][0]) - t) < 1e-9)
        {
            for (std::size_t c = 1; c < rows[0].size(); ++c)
            {
                counts[rows[0][c]] = std::stol(rows[r][c]);
            }
        }
    }
    return counts;
}

void expectBalance(const csvRows& rows)
{
    const int lost = column(rows, "lost");
    for (std::size_t r = 1; r < rows.size(); ++r)
    {
        EXPECT_EQ(rows[r][lost], "0") << "at t = " << rows[r][0];
    }
}

//- The same landings, positions and velocities to 1e-12 (a particle
//  handed to another processor is tracked in that processor's tets)
void expectSameLandings(const csvRows& a, const csvRows& b)
{
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t r = 0; r < a.size(); ++r)
    {
        ASSERT_EQ(a[r].size(), b[r].size());
        for (std::size_t c = 0; c < a[r].size(); ++c)
        {
            if (r == 0 || c == 0 || c == 8)
            {
                EXPECT_EQ(a[r][c], b[r][c]) << "row " << r;
            }
            else
            {
                EXPECT_NEAR(std::stod(a[r][c]), std::stod(b[r][c]), 1e-12)
                    << "row " << r << " column " << a[0][c];
            }
        }
    }
}


std::string solverOn(const int nProcs)
{
    return nProcs == 1
      ? "emParticleFoam"
      : "mpirun --allow-run-as-root --oversubscribe -np 2"
        " emParticleFoam -parallel";
}

//- Build the case (blockMesh, topoSet, decomposed for 2 ranks) and run it
//  to endTime
void run(const testCase& tc, const int nProcs)
{
    ASSERT_EQ(runInCase(tc.dir(), "topoSet"), 0)
        << fileText(tc.dir()/"log.test");
    if (nProcs > 1)
    {
        ASSERT_EQ(runInCase(tc.dir(), "decomposePar"), 0)
            << fileText(tc.dir()/"log.test");
    }
    ASSERT_EQ(runInCase(tc.dir(), solverOn(nProcs)), 0)
        << fileText(tc.dir()/"log.test");
}

} // End anonymous namespace


// 24 ballistic particles in a still fluid move on straight lines (the
// z walls reflect z only): each lands on the floor at t = y0/|vy| where
// its x is then, or leaves through the inlet or the outlet first. The
// counts per patch and per region (the floor's faces with x < 1, as a
// box and as a face zone) over time, each landing's id, time and x, and
// the areal densities (number per face / face area) are checked against
// these paths, as is each escape's id, time, position, velocity and
// patch; every row balances (lost = 0).
TEST(deposition, countsAndLandingsFollowStraightPaths)
{
    testCase tc("depositionSerial", files("2.5"));
    run(tc, 1);
    const Foam::fileName post(tc.dir()/"postProcessing/emCloud/0");
    const csvRows counts = csv(post/"deposition.csv");
    const csvRows landings = csv(post/"landings.csv");
    ASSERT_GT(counts.size(), 50u);
    expectBalance(counts);

    const std::vector<fate> fates = predictedFates();
    for (const double t : {0.0, 0.5, 1.0, 1.5, 2.5})
    {
        std::map<std::string, long> expected
        {
            {"introduced", 24}, {"inFlight", 0}, {"deposited_floor", 0},
            {"region_left", 0}, {"region_zone", 0}, {"escaped_inlet", 0},
            {"escaped_outlet", 0}
        };
        for (const fate& f : fates)
        {
            if (f.t > t)
            {
                ++expected["inFlight"];
            }
            else if (f.patch == "floor")
            {
                ++expected["deposited_floor"];
                expected["region_left"] += f.x < 1;
                expected["region_zone"] += f.x < 1;
            }
            else
            {
                ++expected["escaped_" + f.patch];
            }
        }
        const auto got = countsAt(counts, t);
        for (const auto& e : expected)
        {
            ASSERT_EQ(got.count(e.first), 1u) << e.first;
            EXPECT_EQ(got.at(e.first), e.second) << e.first << " at " << t;
        }
    }
    const auto end = countsAt(counts, 2.5);
    EXPECT_GT(end.at("region_left"), 0);
    EXPECT_LT(end.at("region_left"), end.at("deposited_floor"));
    EXPECT_GT(end.at("escaped_inlet"), 0);
    EXPECT_GT(end.at("escaped_outlet"), 0);

    // One landing per particle that reaches the floor, when and where its
    // path meets it, step by step
    int nFloor = 0;
    double tLast = -1;
    for (std::size_t r = 1; r < landings.size(); ++r)
    {
        const int id = std::stoi(landings[r][0]);
        const double t = std::stod(landings[r][1]);
        ASSERT_TRUE(id >= 0 && id < 24);
        const fate& f = fates[id];
        EXPECT_EQ(f.patch, "floor") << "particle " << id;
        EXPECT_EQ(landings[r][8], "floor");
        EXPECT_NEAR(t, f.t, 1e-9) << "particle " << id;
        EXPECT_NEAR(std::stod(landings[r][2]), f.x, 1e-9) << id;
        EXPECT_NEAR(std::stod(landings[r][3]), 0, 1e-12) << id;
        EXPECT_NEAR(std::stod(landings[r][6]), vy, 1e-12) << id;
        EXPECT_GE(t, tLast);
        tLast = t;
        ++nFloor;
    }
    EXPECT_EQ(nFloor, end.at("deposited_floor"));

    // One escape per particle that leaves, when and where its path crosses
    // the inlet (x = 0) or the outlet (x = 2), with its velocity
    const csvRows escapes = csv(post/"escapes.csv");
    ASSERT_FALSE(escapes.empty());
    EXPECT_EQ(escapes[0], landings[0]);
    int nOut = 0;
    for (std::size_t r = 1; r < escapes.size(); ++r)
    {
        const int id = std::stoi(escapes[r][0]);
        ASSERT_TRUE(id >= 0 && id < 24);
        const fate& f = fates[id];
        const std::pair<double, double> start = heightAndUx(id);
        EXPECT_EQ(escapes[r][8], f.patch) << "particle " << id;
        EXPECT_NEAR(std::stod(escapes[r][1]), f.t, 1e-9) << id;
        EXPECT_NEAR(std::stod(escapes[r][2]), f.patch == "inlet" ? 0 : 2,
            1e-9) << id;
        EXPECT_NEAR(std::stod(escapes[r][3]), start.first + vy*f.t, 1e-9)
            << id;
        EXPECT_NEAR(std::stod(escapes[r][5]), start.second, 1e-12) << id;
        ++nOut;
    }
    EXPECT_EQ(nOut, end.at("escaped_inlet") + end.at("escaped_outlet"));

    // Areal densities: number and mass per face over the face's area
    meshCase m(tc.dir());
    using Foam::volScalarField;
    using Foam::IOobject;
    const auto read = [&m](const Foam::word& name)
    {
        return volScalarField
        (
            IOobject(name, "2.5", m.mesh, IOobject::MUST_READ), m.mesh
        );
    };
    const volScalarField number(read("depositedNumber"));
    const volScalarField mass(read("depositedMass"));
    const volScalarField numberDensity(read("depositedNumberDensity"));
    const volScalarField massDensity(read("depositedMassDensity"));
    const Foam::label floor = m.mesh.boundaryMesh().findPatchID("floor");
    const Foam::scalarField& A = m.mesh.magSf().boundaryField()[floor];
    const double mp = 2000*4.0/3.0*3.14159265358979323846*1e-9;
    double total = 0;
    forAll(A, facei)
    {
        const double n = number.boundaryField()[floor][facei];
        EXPECT_NEAR(numberDensity.boundaryField()[floor][facei], n/A[facei],
            1e-12*(1 + n/A[facei]));
        EXPECT_NEAR(massDensity.boundaryField()[floor][facei],
            n*mp/A[facei], 1e-12*(1 + n*mp/A[facei]));
        EXPECT_NEAR(mass.boundaryField()[floor][facei], n*mp, 1e-15);
        total += n;
    }
    EXPECT_EQ(total, end.at("deposited_floor"));
}


// The same case on 2 ranks (split at x = 1, particles crossing it), and
// restarted at 1.0 on 2 ranks: every row of the counts, every landing and
// every escape equal the serial continuous run's (the counts are read back from the
// per-face fields written with each time).
TEST(deposition, parallelAndRestartedRunsEqualSerial)
{
    testCase serial("depositionSerialRef", files("2.5"));
    run(serial, 1);
    testCase parallel("depositionParallel", files("2.5"));
    run(parallel, 2);
    testCase restarted("depositionRestarted", files("1"));
    run(restarted, 2);
    writeFoamFile(restarted.dir()/"system/controlDict", "dictionary",
        controlDict("2.5").second);
    ASSERT_EQ(runInCase(restarted.dir(), solverOn(2)), 0)
        << fileText(restarted.dir()/"log.test");

    const Foam::fileName post("postProcessing/emCloud");
    const csvRows reference = csv(serial.dir()/post/"0/deposition.csv");
    const csvRows landings = csv(serial.dir()/post/"0/landings.csv");
    const csvRows inParallel = csv(parallel.dir()/post/"0/deposition.csv");
    ASSERT_GT(reference.size(), 50u);
    EXPECT_EQ(inParallel, reference);
    expectSameLandings(csv(parallel.dir()/post/"0/landings.csv"), landings);
    const csvRows escapes = csv(serial.dir()/post/"0/escapes.csv");
    ASSERT_GT(escapes.size(), 1u);
    expectSameLandings(csv(parallel.dir()/post/"0/escapes.csv"), escapes);

    // The restarted part: rows from t = 1 on, and its landings
    const csvRows after = csv(restarted.dir()/post/"1/deposition.csv");
    ASSERT_GT(after.size(), 2u);
    expectBalance(after);
    EXPECT_EQ(after[0], reference[0]);
    std::size_t r0 = 1;
    while (r0 < reference.size() && reference[r0][0] != after[1][0])
    {
        ++r0;
    }
    ASSERT_EQ(reference.size() - r0, after.size() - 1);
    for (std::size_t r = 1; r < after.size(); ++r)
    {
        EXPECT_EQ(after[r], reference[r0 + r - 1]) << "row " << r;
    }
    csvRows landingsAfter = csv(restarted.dir()/post/"0/landings.csv");
    const csvRows second = csv(restarted.dir()/post/"1/landings.csv");
    landingsAfter.insert(landingsAfter.end(), second.begin() + 1, second.end());
    expectSameLandings(landingsAfter, landings);
    csvRows escapesAfter = csv(restarted.dir()/post/"0/escapes.csv");
    const csvRows escapesSecond = csv(restarted.dir()/post/"1/escapes.csv");
    ASSERT_GT(escapesSecond.size(), 1u);
    escapesAfter.insert
    (
        escapesAfter.end(), escapesSecond.begin() + 1, escapesSecond.end()
    );
    expectSameLandings(escapesAfter, escapes);
}


// 'at surface': a particle deposits where its surface touches the floor
// (at the end of the step), on the processor that holds the face, which
// may not be the particle's: on 2 ranks every row and landing are the
// serial run's. R = 0.02 m against 0.015 m of fall per step: every
// particle that reaches the floor deposits so
TEST(deposition, atSurfaceInParallelEqualsSerial)
{
    caseFiles f(files("2.5"));
    f["constant/emCloudProperties"] = {"dictionary",
        cloudFile(regions, "floor { type stick; at surface; }", "0.02")};
    testCase serial("depositionAtSurfaceSerial", f);
    run(serial, 1);
    testCase parallel("depositionAtSurfaceParallel", f);
    run(parallel, 2);
    const Foam::fileName post("postProcessing/emCloud/0");
    const csvRows reference = csv(serial.dir()/post/"deposition.csv");
    ASSERT_GT(reference.size(), 50u);
    expectBalance(reference);
    EXPECT_GT(countsAt(reference, 2.5).at("deposited_floor"), 0);
    // Deposited at the surface: at a step's end, the centre above the floor
    const csvRows landed = csv(serial.dir()/post/"landings.csv");
    ASSERT_GT(landed.size(), 1u);
    for (std::size_t r = 1; r < landed.size(); ++r)
    {
        const double steps = std::stod(landed[r][1])/0.05;
        EXPECT_NEAR(steps, std::round(steps), 1e-6) << "row " << r;
        EXPECT_GT(std::stod(landed[r][3]), 0) << "row " << r;
    }
    EXPECT_EQ(csv(parallel.dir()/post/"deposition.csv"), reference);
    expectSameLandings
    (
        csv(parallel.dir()/post/"landings.csv"),
        csv(serial.dir()/post/"landings.csv")
    );
}


// A region that matches no face, names an unknown patch, zone or key, or
// is not on a stick patch stops the cloud's construction, naming the
// file and the key
TEST(deposition, badRegionsAreRefused)
{
    const std::vector<std::pair<std::string, std::string>> cases
    {
        {"left { patch floor; box (0 0.5 0) (1 0.6 1); }", "'box'"},
        {"left { patch ceiling; box (0 -0.01 0) (1 0.01 1); }", "'patch'"},
        {"left { patch walls; box (0 -0.01 0) (1 0.01 1); }",
            "not a stick patch"},
        {"left { patch floor; faceZone nowhere; }", "'faceZone'"},
        {"left { patch floor; }", "exactly one of"},
        {"left { patch floor; box (1 0 0) (0 1 1); }", "'box'"},
        {"left { patch floor; faceZone damaged; colour red; }", "colour"}
    };
    int k = 0;
    for (const auto& bad : cases)
    {
        caseFiles f(files("0.1"));
        f["constant/emCloudProperties"] = {"dictionary", cloudFile(bad.first)};
        testCase tc("badRegion" + std::to_string(k++), f);
        ASSERT_EQ(runInCase(tc.dir(), "topoSet"), 0);
        foamCase c(tc.dir());
        const std::string msg = cloudError(c);
        EXPECT_NE(msg.find(bad.second), std::string::npos)
            << bad.first << ": " << msg;
        EXPECT_NE(msg.find("emCloudProperties"), std::string::npos)
            << bad.first << ": " << msg;
        EXPECT_FALSE(Foam::isDir(tc.dir()/"postProcessing"));
    }
}


// ************************************************************************* //
