/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    A start from an overlapping packing (initialOverlaps allow;
    doc/numerics.md Sec. 16): equal spheres (R = 0.05 m, 1000 kg/m^3) at
    rest, pushed apart by the overlap law (Kp 1e5, p_p 2, no friction, no
    drag, a still prescribed fluid), must not be blown apart: the kinetic
    energy after separation (the same at t = 1.8 and 2, when no pair is in
    contact any more) is at most the overlaps' potential energy under the
    law (to the phi-scheme's second-order energy error, +0.12% and +0.35%
    at 4 sub-steps per step), the closed form

        E = Kp pi/(4 s^pp) (2 s u0^(pp+2)/(pp+2) - u0^(pp+3)/(pp+3)),

    s = 2R, u0 = s - d0, the integral of Eq. (5.2) with the area of Eq.
    (10.5) for equal radii, A = pi u (2s - u)/4, summed over the
    overlapping pairs, and at least 0.99 of it (the law is conservative:
    the push releases it). For two particles and for a cluster of seven
    with several overlapping pairs (the deepest 4%), serial and on 2
    ranks (the split x1 = 1 through the cluster; equal to serial to
    1e-12). Without the key the same cloud stops the run (the error names
    the key).

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

using namespace emptest;

namespace
{

const double R = 0.05;
const double rhoP = 1000;
const double Kp = 1e5;
const int pp = 2;

struct ball
{
    double x, y, z;
};


//- The potential energy of the overlap law in the overlapping pairs
double overlapEnergy(const std::vector<ball>& balls)
{
    const double s = 2*R;
    double E = 0;
    for (std::size_t i = 0; i < balls.size(); ++i)
    {
        for (std::size_t j = i + 1; j < balls.size(); ++j)
        {
            const double d = std::sqrt
            (
                std::pow(balls[i].x - balls[j].x, 2)
              + std::pow(balls[i].y - balls[j].y, 2)
              + std::pow(balls[i].z - balls[j].z, 2)
            );
            const double u0 = s - d;
            if (u0 > 0)
            {
                E += Kp*M_PI/(4*std::pow(s, pp))
                   *(
                        2*s*std::pow(u0, pp + 2)/(pp + 2)
                      - std::pow(u0, pp + 3)/(pp + 3)
                    );
            }
        }
    }
    return E;
}


std::map<std::string, std::pair<std::string, std::string>> overlapFiles
(
    const std::vector<ball>& balls,
    const std::string& mode
)
{
    std::ostringstream list;
    list.precision(17);
    for (const ball& b : balls)
    {
        list<< "  { position (" << b.x << ' ' << b.y << ' ' << b.z
            << "); U (0 0 0); }\n";
    }
    return withStillFluid
    ({
        {"system/controlDict", {"dictionary",
            "application emParticleFoam; startFrom startTime; startTime 0;\n"
            "stopAt endTime; endTime 2; deltaT 0.05;\n"
            "writeControl adjustableRunTime; writeInterval 0.2;\n"
            "writeFormat ascii; writePrecision 17; timeFormat general;\n"
            "timePrecision 10; runTimeModifiable false;\n"}},
        {"system/decomposeParDict", {"dictionary",
            "numberOfSubdomains 2; method simple;\n"
            "simpleCoeffs { n (2 1 1); delta 0.001; }\n"}},
        {"constant/emCloudProperties", {"dictionary",
            mode
          + cloudProperties
            (
                "dynamic",
                list.str(),
                "walls { type rebound; e 1; }",
                "radius 0.05; density 1000; charge 0; gamma 0; species 1;"
            )
          + "integration { phi 0.5; tolerance 1e-12; maxIterations 50;"
            " subSteps 4; }\n"
            "forces {}\n"
            "pairInteractions { contact { model overlap; Kp 1e5; pp 2; } }\n"
        }}
    });
}


//- The kinetic energy of the cloud written at 'time' (serial, or summed
//  over the processor folders)
double kineticEnergy(const Foam::fileName& dir, const std::string& time)
{
    const double m = rhoP*4.0/3.0*M_PI*R*R*R;
    double E = 0;
    int found = 0;
    for (const std::string sub : {"", "processor0", "processor1"})
    {
        const Foam::fileName path =
            (sub.empty() ? dir : dir/sub)/time/"lagrangian/emCloud/U";
        std::string text = fileText(path);
        if (text.empty())
        {
            continue;
        }
        ++found;
        // the list after the header and its "// * * *" line
        const std::size_t rule = text.find("// *", text.find("FoamFile"));
        text = text.substr(text.find('\n', rule) + 1);
        for (char& c : text)
        {
            c = (c == '(' || c == ')' || c == ';') ? ' ' : c;
        }
        std::istringstream is(text);
        long n = 0;
        is >> n;
        for (long k = 0; k < n; ++k)
        {
            double u, v, w;
            is >> u >> v >> w;
            E += 0.5*m*(u*u + v*v + w*w);
        }
    }
    return found ? E : -1;
}


void checkStart(const std::vector<ball>& balls, const std::string& name)
{
    const double E0 = overlapEnergy(balls);
    ASSERT_GT(E0, 0);

    // Without the key: an error naming the key
    testCase refused(name + "Refused", overlapFiles(balls, ""));
    ASSERT_NE(runInCase(refused.dir(), "emParticleFoam"), 0);
    const std::string msg = fileText(refused.dir()/"log.test");
    EXPECT_NE(msg.find("overlapping pairs of initial particles"),
        std::string::npos) << msg;
    EXPECT_NE(msg.find("initialOverlaps allow"), std::string::npos) << msg;

    const auto files = overlapFiles(balls, "initialOverlaps allow;\n");
    testCase serial(name, files);
    ASSERT_EQ(runInCase(serial.dir(), "emParticleFoam"), 0)
        << fileText(serial.dir()/"log.test");
    EXPECT_NE(fileText(serial.dir()/"log.test").find("started from them"),
        std::string::npos);
    const double E1 = kineticEnergy(serial.dir(), "1.8");
    const double E2 = kineticEnergy(serial.dir(), "2");
    std::cout << "    " << name << ": overlap energy " << E0
        << " J, kinetic energy after separation " << E2 << " J (ratio "
        << E2/E0 << ")\n";
    EXPECT_NEAR(E1, E2, 1e-9*E0) << "still in contact at t = 1.8";
    // The phi-scheme's energy error of the release, second order in the
    // sub-step: +0.12% (pair) and +0.35% (cluster) at 4 sub-steps of
    // 0.0125 s, +2% at one (doc/numerics.md Sec. 17)
    EXPECT_LE(E2, E0*(1 + 5e-3));
    EXPECT_GE(E2, 0.99*E0);

    testCase parallel(name + "Ranks", files);
    ASSERT_EQ(runParallel(parallel.dir(), 2), 0)
        << fileText(parallel.dir()/"log.test");
    const double P2 = kineticEnergy(parallel.dir(), "2");
    EXPECT_NEAR(P2, E2, 1e-12*E0) << "2 ranks against serial";
}

} // End anonymous namespace


// Two particles 2% into each other, across the processor boundary x1 = 1
TEST(overlapStart, pairReleasesAtMostItsOverlapEnergy)
{
    checkStart({{0.951, 0.5, 0.5}, {1.049, 0.5, 0.5}}, "overlapPair");
}


// Seven particles in the plane z = 0.5: a centre and a ring of six at
// 0.096 - 0.0995 (0.5% - 4% overlaps with the centre and between
// neighbours of the ring)
TEST(overlapStart, clusterReleasesAtMostItsOverlapEnergy)
{
    std::vector<ball> balls{{1.003, 0.5, 0.5}};
    const double radii[6] = {0.0995, 0.097, 0.099, 0.096, 0.0985, 0.098};
    for (int k = 0; k < 6; ++k)
    {
        const double a = M_PI/3*k + 0.05;
        balls.push_back
        ({
            1.003 + radii[k]*std::cos(a), 0.5 + radii[k]*std::sin(a), 0.5
        });
    }
    int pairs = 0;
    for (std::size_t i = 0; i < balls.size(); ++i)
    {
        for (std::size_t j = i + 1; j < balls.size(); ++j)
        {
            pairs += overlapEnergy({balls[i], balls[j]}) > 0;
        }
    }
    std::cout << "    cluster: " << pairs << " overlapping pairs\n";
    EXPECT_GE(pairs, 8);
    checkStart(balls, "overlapCluster");
}


// ************************************************************************* //
