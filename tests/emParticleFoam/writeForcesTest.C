/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    writeForces (forceBreakdown.H): the per-particle field of each force
    and pair law, written by the real emParticleFoam on a small case with
    all three forces and all three pair laws, read back from disk. Their
    sum must be m (v(t) - v(t - dt))/dt of the step to round-off; without
    writeForces no such field is written; a misspelt value stops the run;
    a restart from a time that holds them equals the continuous run.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include "IOField.H"
#include "mathematicalConstants.H"
#include <cmath>

using namespace emptest;

namespace
{

typedef std::map<std::string, std::pair<std::string, std::string>> files;

const double dt = 1e-3;

const char* const models[] =
    {"lorentz", "magnetization", "drag", "contact", "friction", "nearField"};

//- The case: a prescribed uniform flow (0.1 0 0) (drag), charges in a
//  uniform E and a B with a gradient (lorentz, magnetization), an
//  overlapping, sliding pair (contact, friction) and near-field neighbours
//  within the cut-off; every step written; 3 sub-steps, phi 0.6
files caseFiles(const std::string& writeForces, const double endTime)
{
    return
    {
        {"system/controlDict", {"dictionary",
            "application emParticleFoam; startFrom latestTime; startTime 0;\n"
            "stopAt endTime; endTime " + std::to_string(endTime) + ";\n"
            "deltaT 1e-3; writeControl timeStep; writeInterval 1;\n"
            "writeFormat ascii; writePrecision 17; timeFormat general;\n"
            "timePrecision 10; runTimeModifiable false;\n"}},
        {"constant/transportProperties", {"dictionary",
            "nu 1e-2; rho 1000; flow prescribed;"}},
        {"0/U", {"volVectorField",
            "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (0.1 0 0);\n"
            "boundaryField { left { type cyclic; } right { type cyclic; }"
            " walls { type slip; } }"}},
        {"constant/emCloudProperties", {"dictionary",
            cloudProperties
            (
                "dynamic",
                "{ position (0.9 0.5 0.5); U (0.2 0.05 0); }\n"
                "{ position (1.0005 0.5 0.5); U (-0.2 -0.05 0.01); charge -0.2; }\n"
                "{ position (1.2 0.6 0.4); U (0 0.1 0); gamma 0; }\n"
                "{ position (0.6 0.3 0.6); U (0 0 -0.1); }",
                "walls { type rebound; e 1; }",
                "radius 0.05; density 1000; charge 0.1; gamma 0.5;"
                " species 1;"
            )
          + "integration { phi 0.6; tolerance 1e-15; maxIterations 200;"
            " subSteps 3; }\n"
            "forces { lorentz {} magnetization {} drag { law Stokes; } }\n"
            "electricField { type uniform; value constant (0 0 1); }\n"
            "magneticField { type linearGradient; value (0 0 2);"
            " origin (1 0.5 0.5); gradient (0 0 0  0 0 0  1 2 3); }\n"
            "pairInteractions { contact { model overlap; Kp 1e4; pp 1; }"
            " friction { Kf 10; muS 0.3; muD 0.2; }"
            " nearField { basis mass; a1 1e-3; beta1 2; a2 1e-9; beta2 4;"
            " cutoff 0.4; } }\n"
          + writeForces}}
    };
}


//- The cloud fields of a time, read as OpenFOAM reads them
struct cloudFields
{
    std::map<Foam::label, Foam::label> row;     // id -> index
    Foam::vectorField U;
    Foam::scalarField R, rho;
    std::map<std::string, Foam::vectorField> F;
};

Foam::IOobject cloudIO
(
    const Foam::Time& runTime,
    const Foam::word& time,
    const Foam::word& name
)
{
    return Foam::IOobject
    (
        name, time, Foam::fileName("lagrangian")/"emCloud", runTime,
        Foam::IOobject::MUST_READ, Foam::IOobject::NO_WRITE, false
    );
}

cloudFields readCloud(const Foam::Time& runTime, const Foam::word& time)
{
    cloudFields c;
    const Foam::IOField<Foam::label> id(cloudIO(runTime, time, "id"));
    forAll(id, i)
    {
        c.row[id[i]] = i;
    }
    c.U = Foam::IOField<Foam::vector>(cloudIO(runTime, time, "U"));
    c.R = Foam::IOField<Foam::scalar>(cloudIO(runTime, time, "R"));
    c.rho = Foam::IOField<Foam::scalar>(cloudIO(runTime, time, "rho"));
    for (const char* name : models)
    {
        const Foam::fileName path
        (
            runTime.path()/time/"lagrangian"/"emCloud"/name
        );
        if (Foam::isFile(path))
        {
            c.F[name] = Foam::IOField<Foam::vector>(cloudIO(runTime, time, name));
        }
    }
    return c;
}

Foam::wordList writtenTimes(const Foam::fileName& dir)
{
    Foam::wordList times;
    for (const Foam::instant& t : Foam::Time::findTimes(dir, "constant"))
    {
        if (t.name() != "constant")
        {
            times.append(t.name());
        }
    }
    return times;
}


//- Check sum_k F_k = m dv/dt over the written times of a finished case
void checkSums(const Foam::fileName& dir)
{
    Foam::Time runTime
    (
        Foam::Time::controlDictName, dir.path(), Foam::fileName(dir.name())
    );
    const Foam::wordList times(writtenTimes(dir));
    ASSERT_EQ(times.size(), 7) << "times 0 0.001 ... 0.006";

    // The start time holds no cloud (it is injected from the properties)
    EXPECT_FALSE(Foam::isDir(dir/times[0]/"lagrangian"));
    cloudFields previous = readCloud(runTime, times[1]);
    EXPECT_EQ(previous.F.size(), 6u) << "force fields at " << times[1];

    const double pi = Foam::constant::mathematical::pi;
    double worst = 0;
    std::map<std::string, double> largest;
    for (Foam::label n = 2; n < times.size(); ++n)
    {
        const cloudFields c = readCloud(runTime, times[n]);
        ASSERT_EQ(c.row.size(), 4u) << "at " << times[n];
        ASSERT_EQ(c.F.size(), 6u) << "force fields at " << times[n];
        Foam::vector pairSum(Foam::Zero);
        for (const auto& idRow : c.row)
        {
            const Foam::label i = idRow.second;
            ASSERT_EQ(previous.row.count(idRow.first), 1u);
            const Foam::label i0 = previous.row.at(idRow.first);
            Foam::vector sum(Foam::Zero);
            double scale = 0;
            for (const auto& f : c.F)
            {
                ASSERT_EQ(f.second.size(), c.U.size()) << f.first;
                sum += f.second[i];
                scale += Foam::mag(f.second[i]);
                largest[f.first] =
                    std::max(largest[f.first], double(Foam::mag(f.second[i])));
                if (f.first == "contact" || f.first == "friction"
                 || f.first == "nearField")
                {
                    pairSum += f.second[i];
                }
            }
            const double m = c.rho[i]*4.0/3.0*pi*std::pow(c.R[i], 3);
            const Foam::vector ma = m*(c.U[i] - previous.U[i0])/dt;
            scale += m*(Foam::mag(c.U[i]) + Foam::mag(previous.U[i0]))/dt;
            const double err = Foam::mag(sum - ma)/scale;
            worst = std::max(worst, err);
            EXPECT_LT(err, 1e-13)
                << "particle " << idRow.first << " at " << times[n]
                << ": sum " << sum << ", m dv/dt " << ma;
        }
        EXPECT_LT(Foam::mag(pairSum), 1e-13) << "pair forces at " << times[n];
        previous = c;
    }
    std::cout << "    |sum_k F_k - m dv/dt|/scale <= " << worst
        << "; largest |F_k|:";
    for (const auto& l : largest)
    {
        std::cout << ' ' << l.first << ' ' << l.second;
        EXPECT_GT(l.second, 1e-6) << l.first << " never acted";
    }
    std::cout << " N\n";
}

} // End anonymous namespace


// The six fields at every written time, one value per particle, and
// sum_k F_k = m (v(t) - v(t - dt))/dt for every particle (matched by id)
// from the second step on. Round-off: each field is a phi-weighted mean of
// forces of size |F_k| and dv = v(t) - v(t - dt) is the difference of two
// velocities written to 17 digits, so the bound is 1e-13 (sum_k |F_k| +
// m (|v(t)| + |v(t - dt)|)/dt), about 500 eps; measured 1e-16 (printed).
// Each model must act on some particle (else the test would
// not test it), and the pair laws' fields must be equal and opposite over
// the cloud (sum 0 to round-off).
TEST(writeForces, fieldsAddUpToMassTimesAcceleration)
{
    testCase tc("writeForcesSum", caseFiles("writeForces yes;\n", 0.006));
    ASSERT_EQ(runInCase(tc.dir(), "emParticleFoam"), 0)
        << fileText(tc.dir()/"log.test");
    checkSums(tc.dir());
}


// The same on 2 ranks split at x = 1, where the contact pair sits: the
// pair forces act across the processor boundary and particles cross it
// (their forces are found by id on the processor they left). The
// reconstructed fields add up as in serial and equal the serial run's to
// 1e-11 N, about 1e-12 of the largest force (7.5 N; the pair sums run
// in another order)
TEST(writeForces, decomposedEqualsSerial)
{
    files f(caseFiles("writeForces yes;\n", 0.006));
    f["system/decomposeParDict"] = {"dictionary",
        "numberOfSubdomains 2; method simple;\n"
        "simpleCoeffs { n (2 1 1); delta 0.001; }\n"};
    testCase serial("writeForcesSerial", f);
    testCase parallel("writeForcesParallel", f);
    ASSERT_EQ(runInCase(serial.dir(), "emParticleFoam"), 0)
        << fileText(serial.dir()/"log.test");
    ASSERT_EQ(runParallel(parallel.dir(), 2), 0)
        << fileText(parallel.dir()/"log.test");
    ASSERT_EQ(runInCase(parallel.dir(), "reconstructPar"), 0)
        << fileText(parallel.dir()/"log.test");
    checkSums(parallel.dir());

    Foam::Time a(Foam::Time::controlDictName, serial.dir().path(),
        Foam::fileName(serial.dir().name()));
    Foam::Time b(Foam::Time::controlDictName, parallel.dir().path(),
        Foam::fileName(parallel.dir().name()));
    double worst = 0;
    for (const Foam::word time : {"0.002", "0.004", "0.006"})
    {
        const cloudFields s = readCloud(a, time), p = readCloud(b, time);
        ASSERT_EQ(s.row.size(), p.row.size());
        ASSERT_EQ(p.F.size(), 6u) << time;
        for (const auto& idRow : s.row)
        {
            const Foam::label j = p.row.at(idRow.first);
            for (const auto& field : s.F)
            {
                const double d =
                    Foam::mag(field.second[idRow.second] - p.F.at(field.first)[j]);
                worst = std::max(worst, d);
                EXPECT_LT(d, 1e-11) << field.first << " of particle "
                    << idRow.first << " at " << time;
            }
        }
    }
    std::cout << "    serial vs 2 ranks: largest difference " << worst
        << " N\n";
}


// Opt-in: the same case without writeForces writes none of the fields
TEST(writeForces, offByDefault)
{
    testCase tc("writeForcesOff", caseFiles("", 0.002));
    ASSERT_EQ(runInCase(tc.dir(), "emParticleFoam"), 0)
        << fileText(tc.dir()/"log.test");
    for (const char* name : models)
    {
        EXPECT_FALSE
        (
            Foam::isFile(tc.dir()/"0.002"/"lagrangian"/"emCloud"/name)
        ) << name;
    }
    EXPECT_TRUE(Foam::isFile(tc.dir()/"0.002"/"lagrangian"/"emCloud"/"U"));
}


// A misspelt value stops before anything is written, naming the key and
// the valid values; so does writeForces with a motion that has no forces
TEST(writeForces, badValuesAreRefused)
{
    const std::pair<std::string, std::string> bad[] =
    {
        {"writeForces yess;\n", "valid values are yes or no"},
        {"writeForces 1;\n", "valid values are yes or no"},
        {"writeForces yes no;\n", "valid values are yes or no"}
    };
    int k = 0;
    for (const auto& b : bad)
    {
        testCase tc
        (
            "writeForcesBad" + std::to_string(k++), caseFiles(b.first, 0.002)
        );
        EXPECT_NE(runInCase(tc.dir(), "emParticleFoam"), 0) << b.first;
        const std::string log = fileText(tc.dir()/"log.test");
        EXPECT_NE(log.find("writeForces"), std::string::npos) << log;
        EXPECT_NE(log.find(b.second), std::string::npos) << log;
        EXPECT_FALSE(Foam::isDir(tc.dir()/"0.001")) << b.first;
    }

    files ballistic(caseFiles("", 0.002));
    ballistic["constant/emCloudProperties"].second =
        cloudProperties("ballistic", "{ position (0.9 0.5 0.5); U (0.1 0 0); }")
      + "writeForces yes;\n";
    testCase tc("writeForcesBallistic", ballistic);
    EXPECT_NE(runInCase(tc.dir(), "emParticleFoam"), 0);
    const std::string log = fileText(tc.dir()/"log.test");
    EXPECT_NE(log.find("it needs motion dynamic"), std::string::npos) << log;
}


// The fields are output only: a run restarted from a time that holds them
// reads the cloud back and ends equal to the continuous run, in the
// particles' velocities and in the force fields of its last time
TEST(writeForces, restartFromTimeWithForceFields)
{
    testCase whole("writeForcesWhole", caseFiles("writeForces yes;\n", 0.004));
    testCase split("writeForcesSplit", caseFiles("writeForces yes;\n", 0.002));
    ASSERT_EQ(runInCase(whole.dir(), "emParticleFoam"), 0)
        << fileText(whole.dir()/"log.test");
    ASSERT_EQ(runInCase(split.dir(), "emParticleFoam"), 0)
        << fileText(split.dir()/"log.test");
    ASSERT_TRUE
    (
        Foam::isFile(split.dir()/"0.002"/"lagrangian"/"emCloud"/"contact")
    );
    ASSERT_EQ
    (
        runInCase
        (
            split.dir(),
            "sed -i 's/endTime [0-9.e-]*;/endTime 0.004;/' system/controlDict"
            " && emParticleFoam"
        ),
        0
    ) << fileText(split.dir()/"log.test");

    for (const std::string name : {"U", "contact", "drag", "nearField"})
    {
        const std::string a =
            fileText(whole.dir()/"0.004"/"lagrangian"/"emCloud"/name);
        ASSERT_FALSE(a.empty()) << name;
        EXPECT_EQ(a, fileText(split.dir()/"0.004"/"lagrangian"/"emCloud"/name))
            << name;
    }
}


// ************************************************************************* //
