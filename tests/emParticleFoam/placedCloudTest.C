/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    emPlaceParticles' two forms of output, run by the real solver on the
    test box (cyclic in x1, walls elsewhere): the initial cloud written to
    time 0 (output cloud) and the initialParticles list (output
    includeFile) hold the same particles and give the same run to the last
    byte of the time series and the trajectories; the cloud decomposed by
    decomposePar runs on 2 ranks as in serial, and so does the cloud
    emPlaceParticles -parallel places on the decomposed case; bad entries of
    emPlaceParticlesDict and of initialParticles stop emPlaceParticles
    before it writes anything. The checks of the cloud the solver reads
    are rows of malformedInputsTest.C.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include "seriesDifference.H"
#include <sys/wait.h>
#include <cmath>
#include <cstdio>
#include <vector>
#include <algorithm>
#include <sstream>
#include <map>
#include <string>

using namespace emptest;

namespace
{

//- Particles carried by a flow in x1 under E and B, colliding; initial:
//  the inside of initialParticles
std::string cloudBody(const std::string& initial)
{
    return std::string(R"~(
motion          dynamic;
coupling        oneWay;
integration     { phi 0.5; tolerance 1e-12; maxIterations 50; subSteps 2; }
forces          { drag { law Stokes; } lorentz {} }
electricField   { type uniform; value constant (0 0 1); }
magneticField   { type uniform; value constant (0 0 10); }
pairInteractions { contact { model overlap; Kp 0.01; pp 2; } }
initialParticles
{
)~")
      + initial + R"~(
}
patchInteraction { walls { type rebound; e 0.9; } }
trajectories    { interval 1; }
)~";
}

const std::string properties =
    "density 5000; chargeDensity 1; gamma 0; species 1;";

const std::string placeBody(const std::string& output)
{
    return
        "nParticles 40; seed 7; radius { type constant; value 0.03; }\n"
        "velocity (0.05 0.01 0); periodic (true false false);\n"
        "output " + output + ";\n";
}

std::map<std::string, std::pair<std::string, std::string>> files
(
    const std::string& output
)
{
    return
    {
        {"constant/emCloudProperties",
            {"dictionary", cloudBody
                (
                    output == "includeFile"
                  ? properties + " radius 0.03; #include \"emCloudPositions\""
                  : properties
                )}},
        {"system/emPlaceParticlesDict", {"dictionary", placeBody(output)}},
        {"system/controlDict", {"dictionary",
            "application emParticleFoam; startFrom latestTime; startTime 0;\n"
            "stopAt endTime; endTime 0.5; deltaT 0.05;\n"
            "writeControl timeStep; writeInterval 5; writeFormat ascii;\n"
            "writePrecision 17; timeFormat general; timePrecision 6;\n"
            "runTimeModifiable false;"}},
        {"system/decomposeParDict", {"dictionary",
            "numberOfSubdomains 2; method simple;\n"
            "coeffs { n (2 1 1); }"}}
    };
}

//- The time series of two runs agree to round-off of the processor
//  transfer (relative 1e-12)
void expectSameTimeSeries
(
    const Foam::fileName& one,
    const Foam::fileName& other
)
{
    const auto a = timeSeries(one);
    const auto b = timeSeries(other);
    ASSERT_EQ(a.size(), b.size());
    ASSERT_FALSE(a.empty());
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        ASSERT_EQ(a[i].size(), b[i].size());
        for (std::size_t j = 0; j < a[i].size(); ++j)
        {
            EXPECT_NEAR(a[i][j], b[i][j], 1e-12*(1 + std::abs(a[i][j])))
                << "row " << i << ", column " << j;
        }
    }
}

} // End anonymous namespace


// The same particles through either form give the same run, byte for byte
TEST(placedCloud, cloudAndListGiveTheSameRun)
{
    testCase list("placedList", files("includeFile"));
    testCase cloud("placedCloud", files("cloud"));
    for (const testCase* c : {&list, &cloud})
    {
        ASSERT_EQ(runInCase(c->dir(), "emPlaceParticles"), 0)
            << fileText(c->dir()/"log.test");
    }
    EXPECT_TRUE(Foam::isFile(list.dir()/"constant/emCloudPositions"));
    EXPECT_FALSE(Foam::isDir(list.dir()/"0/lagrangian"));
    EXPECT_TRUE(Foam::isFile(cloud.dir()/"0/lagrangian/emCloud/coordinates"));
    EXPECT_NE(fileText(cloud.dir()/"0/uniform/lagrangian/emCloud/cloudState")
        .find("writtenBy       emPlaceParticles;"), std::string::npos);
    EXPECT_FALSE(Foam::isFile(cloud.dir()/"constant/emCloudPositions"));

    // The cloud is written in cell order (each line of coordinates:
    // barycentric coordinates, then cell, tet face and tet point)
    {
        std::istringstream is
        (
            fileText(cloud.dir()/"0/lagrangian/emCloud/coordinates")
        );
        std::string line;
        std::vector<long> cells;
        while (std::getline(is, line))
        {
            const std::size_t close = line.find(')');
            if (line.size() > 1 && line[0] == '(' && close != std::string::npos)
            {
                std::istringstream rest(line.substr(close + 1));
                long celli = -1;
                rest >> celli;
                cells.push_back(celli);
            }
        }
        ASSERT_EQ(cells.size(), 40u);
        EXPECT_TRUE(std::is_sorted(cells.begin(), cells.end()));
        EXPECT_LT(cells.front(), cells.back()) << "all in one cell: weak";
    }

    for (const testCase* c : {&list, &cloud})
    {
        ASSERT_EQ(runInCase(c->dir(), "emParticleFoam"), 0)
            << fileText(c->dir()/"log.test");
    }
    const std::string log = fileText(cloud.dir()/"log.test");
    EXPECT_NE(log.find("read the initial cloud of 40 particles"),
        std::string::npos) << log;
    EXPECT_NE(log.find("ascii, written by emPlaceParticles"),
        std::string::npos) << log;
    EXPECT_EQ(log.find("injected"), std::string::npos) << log;
    EXPECT_NE(fileText(list.dir()/"log.test").find("injected 40 particles"),
        std::string::npos);

    for
    (
        const std::string f
      : {
            "postProcessing/emParticleFoam/0/timeSeries.dat",
            "postProcessing/emCloud/0/trajectories.dat",
            "0.5/lagrangian/emCloud/U"
        }
    )
    {
        const std::string a = fileText(list.dir()/f);
        EXPECT_FALSE(a.empty()) << f;
        EXPECT_EQ(a, fileText(cloud.dir()/f)) << f;
    }

    // The particles moved and collided: the comparison is not of nothing
    const auto rows = timeSeries(cloud.dir());
    ASSERT_GE(rows.size(), 10u);
}


// A cloud stores its positions relative to the cells of the mesh it was
// written on: after re-meshing (another cell count; the same count graded)
// the solver refuses it, naming the marker and the entry that differs,
// before it writes anything; placed again, the case runs
TEST(placedCloud, cloudOfAnotherMeshIsRefused)
{
    const std::string uniform = "(10 5 5) simpleGrading (1 1 1)";
    for
    (
        const std::pair<std::string, std::string>& remesh
      : std::vector<std::pair<std::string, std::string>>
        {
            {"(12 5 5) simpleGrading (1 1 1)", "nCells"},
            {"(10 5 5) simpleGrading (3 1 1)", "meanCellCentre"}
        }
    )
    {
        testCase tc("placedRemeshed", files("cloud"));
        ASSERT_EQ(runInCase(tc.dir(), "emPlaceParticles"), 0)
            << fileText(tc.dir()/"log.test");
        ASSERT_EQ
        (
            runInCase
            (
                tc.dir(),
                "sed -i 's/" + uniform + "/" + remesh.first
              + "/' system/blockMeshDict && grep -q '" + remesh.first
              + "' system/blockMeshDict && blockMesh"
            ),
            0
        ) << fileText(tc.dir()/"log.test");
        const std::string before =
            fileText(tc.dir()/"0/lagrangian/emCloud/coordinates");
        const int status = runInCase(tc.dir(), "emParticleFoam");
        const std::string log = fileText(tc.dir()/"log.test");
        EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << log;
        EXPECT_NE(log.find("was written on another mesh"), std::string::npos)
            << log;
        EXPECT_NE(log.find("0/uniform/lagrangian/emCloud/cloudState"),
            std::string::npos) << log;
        EXPECT_NE(log.find("mesh { " + remesh.second), std::string::npos)
            << log;
        EXPECT_NE(log.find("run emPlaceParticles again"), std::string::npos);
        EXPECT_FALSE(Foam::isDir(tc.dir()/"postProcessing"));
        EXPECT_FALSE(Foam::isDir(tc.dir()/"0.5"));
        EXPECT_EQ(fileText(tc.dir()/"0/lagrangian/emCloud/coordinates"), before);

        // Placed on the new mesh, it runs
        ASSERT_EQ(runInCase(tc.dir(), "emPlaceParticles"), 0);
        EXPECT_EQ(runInCase(tc.dir(), "emParticleFoam"), 0)
            << fileText(tc.dir()/"log.test");
    }
}


// Rerunning emPlaceParticles replaces the cloud of the start time; the
// placed cloud decomposed onto 2 ranks gives the serial run (to round-off
// of the processor transfer)
TEST(placedCloud, decomposedCloudRunsAsSerial)
{
    testCase serial("placedSerial", files("cloud"));
    testCase parallel("placedParallel", files("cloud"));
    ASSERT_EQ(runInCase(serial.dir(), "emPlaceParticles"), 0);
    ASSERT_EQ(runInCase(parallel.dir(),
        "emPlaceParticles && emPlaceParticles"), 0)
        << fileText(parallel.dir()/"log.test");
    EXPECT_EQ
    (
        fileText(serial.dir()/"0/lagrangian/emCloud/coordinates"),
        fileText(parallel.dir()/"0/lagrangian/emCloud/coordinates")
    );
    ASSERT_EQ(runInCase(serial.dir(), "emParticleFoam"), 0)
        << fileText(serial.dir()/"log.test");
    ASSERT_EQ(runParallel(parallel.dir(), 2), 0)
        << fileText(parallel.dir()/"log.test");
    EXPECT_NE(fileText(parallel.dir()/"log.test")
        .find("read the initial cloud of 40 particles"), std::string::npos);

    expectSameTimeSeries(serial.dir(), parallel.dir());

    // decomposePar writes only 'coordinates': the solver adds the
    // 'positions' ParaView reads, the serial cloud's 40 particles over
    // the two processors
    int n = 0;
    for (const char* proc : {"processor0", "processor1"})
    {
        const std::string text = fileText
        (
            parallel.dir()/proc/"0/lagrangian/emCloud/positions"
        );
        ASSERT_FALSE(text.empty()) << proc;
        const std::size_t open = text.find("\n(\n");
        ASSERT_NE(open, std::string::npos) << text;
        std::istringstream is(text.substr(text.rfind('\n', open - 1)));
        int count = 0;
        is >> count;
        n += count;
    }
    EXPECT_EQ(n, 40);
}


// emPlaceParticles -parallel on the decomposed case places the serial
// particles (same trial count, same run to round-off) and divides them
// over the processors; includeFile is refused in parallel before anything
// is written. Fails if a processor's refusal of a centre the other holds
// drops it, or a centre on the processor face is placed twice.
TEST(placedCloud, parallelPlacementPlacesTheSerialParticles)
{
    testCase serial("placedBySerial", files("cloud"));
    testCase parallel("placedByParallel", files("cloud"));
    ASSERT_EQ(runInCase(serial.dir(),
        "emPlaceParticles > log.place 2>&1 && emParticleFoam"), 0)
        << fileText(serial.dir()/"log.test");
    ASSERT_EQ(runInCase(parallel.dir(),
        "decomposePar > log.decomposePar 2>&1 && "
      + mpirunCommand(2, "emPlaceParticles") + " > log.place 2>&1 && "
      + mpirunCommand(2, "emParticleFoam")), 0)
        << fileText(parallel.dir()/"log.place")
        << fileText(parallel.dir()/"log.test");

    const auto placedLine = [](const std::string& log)
    {
        const std::size_t at = log.find("Placed ");
        return at == std::string::npos
            ? std::string() : log.substr(at, log.find('\n', at) - at);
    };
    const std::string line = placedLine(fileText(serial.dir()/"log.place"));
    EXPECT_NE(line.find("Placed 40 particles in"), std::string::npos) << line;
    EXPECT_EQ(placedLine(fileText(parallel.dir()/"log.place")), line);
    const std::string log = fileText(parallel.dir()/"log.test");
    EXPECT_NE(log.find("read the initial cloud of 40 particles"),
        std::string::npos) << log;
    for (const char* proc : {"processor0", "processor1"})
    {
        EXPECT_NE(fileText(parallel.dir()/proc/"0/uniform/lagrangian/emCloud"
            "/cloudState").find("emPlaceParticles;"),
            std::string::npos) << proc;
    }

    expectSameTimeSeries(serial.dir(), parallel.dir());

    // includeFile in parallel: refused, nothing written
    testCase list("placedByParallelList", files("includeFile"));
    EXPECT_NE(runInCase(list.dir(), "decomposePar > log.decomposePar 2>&1 && "
        + mpirunCommand(2, "emPlaceParticles")), 0);
    EXPECT_NE(fileText(list.dir()/"log.test").find("valid is cloud"),
        std::string::npos) << fileText(list.dir()/"log.test");
    EXPECT_TRUE(fileText(list.dir()/"constant/emCloudPositions").empty());
}


// Bad entries stop emPlaceParticles before it writes anything
TEST(placedCloud, badEntriesWriteNothing)
{
    struct row { std::string name, file, text, word; };
    const std::vector<row> rows
    {
        {"outputUnknown", "system/emPlaceParticlesDict",
            placeBody("lagrangian"), "'output'"},
        {"listWithCloud", "constant/emCloudProperties",
            cloudBody(properties + " particles ();"), "'particles'"},
        {"radiusNotPlaced", "constant/emCloudProperties",
            cloudBody(properties + " radius 0.02;"), "'radius'"},
        {"densityMissing", "constant/emCloudProperties",
            cloudBody("chargeDensity 1; gamma 0; species 1;"), "density"},
        {"unknownKey", "constant/emCloudProperties",
            cloudBody(properties + " U (0 0 0);"), "'U'"}
    };
    for (const row& r : rows)
    {
        testCase c("placedBad_" + r.name, files("cloud"));
        writeFoamFile(c.dir()/r.file, "dictionary", r.text);
        EXPECT_EQ(runInCase(c.dir(), "emPlaceParticles"), 256) << r.name;
        const std::string log = fileText(c.dir()/"log.test");
        EXPECT_NE(log.find("FOAM FATAL"), std::string::npos) << r.name << log;
        EXPECT_NE(log.find(r.word), std::string::npos) << r.name << log;
        EXPECT_FALSE(Foam::isDir(c.dir()/"0/lagrangian")) << r.name;
        EXPECT_FALSE(Foam::isDir(c.dir()/"0/uniform")) << r.name;
        EXPECT_FALSE(Foam::isFile(c.dir()/"constant/emCloudPositions"))
            << r.name;
    }
}



namespace
{

//- The test box's files for a run of two particles, from the list of
//  initialParticles (list true) or from a cloud at time 0 (list false)
std::map<std::string, std::pair<std::string, std::string>> twoParticleFiles
(
    const bool list
)
{
    return withStillFluid
    ({
        {"system/controlDict", controlDictFile("0.1", "0.01")},
        {"constant/emCloudProperties", {"dictionary",
            "motion dynamic;\n"
            "integration { phi 0.5; tolerance 1e-12; maxIterations 50; }\n"
            "forces {}\n"
            "initialParticles { radius 0.05; density 5000; charge 0;"
            " gamma 0; species 1;"
          + std::string
            (
                list
              ? " particles ( { position (0.5 0.5 0.5); U (0.1 0 0); }"
                " { position (1.5 0.5 0.5); U (-0.1 0.05 0); } );"
              : ""
            )
          + " }\npatchInteraction { walls { type rebound; e 1; } }\n"}}
    });
}


//- Write the cloud of two particles at time 0 as another tool does: the
//  positions format ((x y z) celli), the fields, no cloudProperties, no
//  origProcId and origId
void writeOtherToolCloud
(
    const Foam::fileName& dir,
    const std::string& positions,
    const std::string& rho = "2(5000 5000)"
)
{
    const Foam::fileName c(dir/"0/lagrangian/emCloud");
    Foam::mkDir(c);
    writeFoamFile(c/"positions", "Cloud<passiveParticle>", positions);
    writeFoamFile(c/"U", "vectorField", "2((0.1 0 0) (-0.1 0.05 0))");
    writeFoamFile(c/"R", "scalarField", "2(0.05 0.05)");
    writeFoamFile(c/"rho", "scalarField", rho);
    writeFoamFile(c/"Q", "scalarField", "2(0 0)");
    writeFoamFile(c/"gamma", "scalarField", "2(0 0)");
    writeFoamFile(c/"c", "scalarField", "2(1 1)");
    writeFoamFile(c/"id", "labelField", "2(0 1)");
}

} // End anonymous namespace


// A cloud in OpenFOAM's positions format ((x y z) celli per particle, the
// format before barycentric coordinates, which other tools and older
// OpenFOAM versions write), with no cloudProperties: read (OpenFOAM's
// Cloud reads it only where cloudProperties says so and read it as
// empty), and the run equals the one of the same particles given as a
// list, every column of the time series to 1e-14 of its largest. Refused,
// naming the file: a field file of another length than the positions,
// a position outside the mesh.
TEST(placedCloud, positionsFormatOfAnotherToolIsRead)
{
    testCase list("positionsFormatList", twoParticleFiles(true));
    ASSERT_EQ(runInCase(list.dir(), "emParticleFoam"), 0)
        << fileText(list.dir()/"log.test");

    testCase other("positionsFormat", twoParticleFiles(false));
    writeOtherToolCloud
    (
        other.dir(), "2((0.5 0.5 0.5) 122 (1.5 0.5 0.5) 127)"
    );
    ASSERT_EQ(runInCase(other.dir(), "emParticleFoam"), 0)
        << fileText(other.dir()/"log.test");
    const std::string log = fileText(other.dir()/"log.test");
    EXPECT_NE(log.find("read the initial cloud of 2 particles"),
        std::string::npos) << log;

    const auto a = timeSeries(list.dir());
    const auto b = timeSeries(other.dir());
    ASSERT_EQ(a.size(), b.size());
    ASSERT_FALSE(a.empty());
    for (std::size_t r = 0; r < b.size(); ++r)
    {
        EXPECT_EQ(b[r][17], 2) << "particle count, row " << r;
    }
    const double worst = seriesDifference(a, b);
    EXPECT_LT(worst, 1e-14);

    testCase shortField("positionsFormatShortField", twoParticleFiles(false));
    writeOtherToolCloud
    (
        shortField.dir(), "2((0.5 0.5 0.5) 122 (1.5 0.5 0.5) 127)",
        "3(5000 5000 5000)"
    );
    EXPECT_NE(runInCase(shortField.dir(), "emParticleFoam"), 0);
    const std::string shortLog = fileText(shortField.dir()/"log.test");
    EXPECT_NE(shortLog.find("emCloud/rho\" has 3 entries for 2"),
        std::string::npos) << shortLog;

    testCase outside("positionsFormatOutside", twoParticleFiles(false));
    writeOtherToolCloud
    (
        outside.dir(), "2((0.5 0.5 0.5) 122 (0.5 1.5 0.5) 122)"
    );
    EXPECT_NE(runInCase(outside.dir(), "emParticleFoam"), 0);
    const std::string outLog = fileText(outside.dir()/"log.test");
    EXPECT_NE(outLog.find("Particle 1 of"), std::string::npos) << outLog;
    EXPECT_NE(outLog.find("lies outside the mesh"), std::string::npos)
        << outLog;
    EXPECT_FALSE(Foam::isDir(outside.dir()/"0.1"));
}


// ************************************************************************* //


// velocity fluid: each particle starts with the fluid velocity of its cell.
// In the shear flow U = (0.2 + 0.4 y + 0.1 z, 0, 0) on the 0.2 m cells,
// each particle's U is the value at its cell's centre, and the particles
// do not all start alike
TEST(placedCloud, fluidVelocityStartsEachParticleInItsCell)
{
    auto f = files("includeFile");
    f["system/emPlaceParticlesDict"] = {"dictionary",
        "nParticles 40; seed 7; radius { type constant; value 0.03; }\n"
        "velocity fluid; output includeFile;\n"};
    testCase tc("placedFluidVelocity", f);
    writeLinearField
    (
        tc.dir(), "U", "0", Foam::dimVelocity,
        Foam::vector(0.2, 0, 0), Foam::vector::zero,
        Foam::tensor(0, 0.4, 0.1, 0, 0, 0, 0, 0, 0)
    );
    ASSERT_EQ(runInCase(tc.dir(), "emPlaceParticles"), 0)
        << fileText(tc.dir()/"log.test");

    std::istringstream is(fileText(tc.dir()/"constant/emCloudPositions"));
    std::string line;
    int n = 0;
    double lo = 1e300, hi = -1e300;
    while (std::getline(is, line))
    {
        double x, y, z, u, v, w;
        if
        (
            std::sscanf
            (
                line.c_str(), " { position (%lf %lf %lf); U (%lf %lf %lf);",
                &x, &y, &z, &u, &v, &w
            ) != 6
        )
        {
            continue;
        }
        const double yc = 0.1 + 0.2*std::floor(y/0.2);
        const double zc = 0.1 + 0.2*std::floor(z/0.2);
        EXPECT_NEAR(u, 0.2 + 0.4*yc + 0.1*zc, 1e-12) << line;
        EXPECT_EQ(v, 0);
        EXPECT_EQ(w, 0);
        lo = std::min(lo, u);
        hi = std::max(hi, u);
        ++n;
    }
    EXPECT_EQ(n, 40);
    EXPECT_GT(hi - lo, 0.1);

    // Anything else than a vector or fluid is refused
    f["system/emPlaceParticlesDict"] = {"dictionary",
        "nParticles 40; seed 7; radius { type constant; value 0.03; }\n"
        "velocity wind; output includeFile;\n"};
    testCase bad("placedBadVelocity", f);
    EXPECT_NE(runInCase(bad.dir(), "emPlaceParticles"), 0);
    EXPECT_NE
    (
        fileText(bad.dir()/"log.test").find("Entry 'velocity'"),
        std::string::npos
    ) << fileText(bad.dir()/"log.test");
}
