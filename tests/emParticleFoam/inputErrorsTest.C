/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Malformed cloud input stops with an error that names the file, the key
    (or the particles) and what would be valid, before anything is written.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include "emParticleCloud.H"

using namespace emptest;

namespace
{

const std::string defaults =
    "radius 1e-3; density 5000; charge 0; gamma 0; species 1;";

//- Construct the cloud of a case with the given properties and return the
//  error message it stops with ("" if it does not stop)
std::string cloudError
(
    const std::string& name,
    const std::string& properties
)
{
    testCase tc
    (
        name,
        {{"constant/emCloudProperties", {"dictionary", properties}}}
    );
    foamCase c(tc.dir());
    return emptest::cloudError(c);
}

std::string withParticle(const std::string& particle, const std::string& d)
{
    return cloudProperties("ballistic", particle, "walls { type rebound; e 1; }", d);
}

const std::string oneParticle = "{ position (1 0.5 0.5); U (0 0 0); }";

} // End anonymous namespace


// The message names the key, the file and the valid range
TEST(inputErrors, negativeRadius)
{
    const std::string msg = cloudError("negativeRadius", withParticle
        ("{ position (1 0.5 0.5); U (0 0 0); radius -1e-3; }", defaults));
    EXPECT_NE(msg.find("'radius'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("emCloudProperties"), std::string::npos) << msg;
    EXPECT_NE(msg.find("must be > 0"), std::string::npos) << msg;
}


TEST(inputErrors, missingDensity)
{
    const std::string msg = cloudError("missingDensity", withParticle
        (oneParticle, "radius 1e-3; charge 0; gamma 0; species 1;"));
    EXPECT_NE(msg.find("density"), std::string::npos) << msg;
}


TEST(inputErrors, twoChargeSpecifications)
{
    const std::string msg = cloudError("twoCharges", withParticle
        (oneParticle, defaults + " specificCharge 1;"));
    EXPECT_NE(msg.find("'charge'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'specificCharge'"), std::string::npos) << msg;
}


TEST(inputErrors, noChargeSpecification)
{
    const std::string msg = cloudError("noCharge", withParticle
        (oneParticle, "radius 1e-3; density 5000; gamma 0; species 1;"));
    EXPECT_NE(msg.find("No charge"), std::string::npos) << msg;
    EXPECT_NE(msg.find("chargeDensity"), std::string::npos) << msg;
}


TEST(inputErrors, speciesSignOutOfRange)
{
    const std::string msg = cloudError("species", withParticle
        (oneParticle, "radius 1e-3; density 5000; charge 0; gamma 0; species 2;"));
    EXPECT_NE(msg.find("'species'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("1 and -1"), std::string::npos) << msg;
}


// Both particles of the overlapping pair are named
TEST(inputErrors, overlappingParticles)
{
    const std::string msg = cloudError("overlap", withParticle
        (
            "{ position (1 0.5 0.5); U (0 0 0); }\n"
            "{ position (1.2 0.5 0.5); U (0 0 0); }\n"
            "{ position (1.0015 0.5 0.5); U (0 0 0); }",
            defaults
        ));
    EXPECT_NE(msg.find("particles 0 and 2"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("particles 0 and 1"), std::string::npos) << msg;
}


// initialOverlaps takes error or allow: another name stops naming the
// key, the file and the names; allow starts from the overlap of the test
// above (overlapStartTest.C: the energy of the release)
TEST(inputErrors, initialOverlapsChoice)
{
    const std::string overlap =
        "{ position (1 0.5 0.5); U (0 0 0); }\n"
        "{ position (1.0015 0.5 0.5); U (0 0 0); }";
    const std::string msg = cloudError
    (
        "overlapMode",
        "initialOverlaps maybe;\n" + withParticle(overlap, defaults)
    );
    EXPECT_NE(msg.find("'initialOverlaps'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("emCloudProperties"), std::string::npos) << msg;
    EXPECT_NE(msg.find("allow"), std::string::npos) << msg;
    EXPECT_EQ
    (
        cloudError
        (
            "overlapAllowed",
            "initialOverlaps allow;\n" + withParticle(overlap, defaults)
        ),
        ""
    );
}


// An overlap across the cyclic pair x1 = 0 | 2 is one too (minimum image):
// centres 2 - 1.9995 + 0.0008 = 0.0013 m apart, R_i + R_j = 0.002 m
TEST(inputErrors, overlapAcrossPeriodicPatch)
{
    const std::string msg = cloudError("overlapPeriodic", withParticle
        (
            "{ position (0.0008 0.5 0.5); U (0 0 0); }\n"
            "{ position (1.9995 0.5 0.5); U (0 0 0); }",
            defaults
        ));
    EXPECT_NE(msg.find("particles 0 and 1"), std::string::npos) << msg;
}


TEST(inputErrors, particleOutsideMesh)
{
    const std::string msg = cloudError("outside", withParticle
        ("{ position (1 1.5 0.5); U (0 0 0); }", defaults));
    EXPECT_NE(msg.find("Particle 0"), std::string::npos) << msg;
    EXPECT_NE(msg.find("outside the mesh"), std::string::npos) << msg;
}


// Every wall must say what particles do there; the valid types are listed
TEST(inputErrors, missingPatchInteraction)
{
    const std::string msg = cloudError("noPatch", cloudProperties
        ("ballistic", oneParticle, "", defaults));
    EXPECT_NE(msg.find("walls"), std::string::npos) << msg;
    EXPECT_NE(msg.find("rebound"), std::string::npos) << msg;
}


TEST(inputErrors, restitutionOutOfRange)
{
    const std::string msg = cloudError("restitution", cloudProperties
        ("ballistic", oneParticle, "walls { type rebound; e 1.5; }", defaults));
    EXPECT_NE(msg.find("'e'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("[0, 1]"), std::string::npos) << msg;
}


TEST(inputErrors, unknownMotionModel)
{
    const std::string msg = cloudError("motion", cloudProperties
        ("swimming", oneParticle, "walls { type rebound; e 1; }", defaults));
    EXPECT_NE(msg.find("swimming"), std::string::npos) << msg;
    EXPECT_NE(msg.find("tracer"), std::string::npos) << msg;
}



namespace
{

//- The error of a cloud with the dipole pair law 'dipole' (the body of its
//  dictionary) and the applied fields 'fields'
std::string dipoleError
(
    const std::string& name,
    const std::string& dipole,
    const std::string& fields
)
{
    return cloudError(name, cloudProperties
        ("dynamic", oneParticle, "walls { type rebound; e 1; }", defaults)
      + "integration { phi 0.5; tolerance 1e-12; maxIterations 20; }\n"
        "forces {}\n" + fields
      + "pairInteractions { contact { model springDashpot; kn 100; e 1; }\n"
        " dipole { " + dipole + " } }\n");
}

const std::string uniformB =
    "magneticField { type uniform; value constant (0 0 0.1); }\n";

} // End anonymous namespace


// The contrast beta = (p - f)/(p + 2 f) of positive material constants is
// in the open interval (-1/2, 1): both ends and beyond are refused, naming
// the key, the file and the range
TEST(inputErrors, dipoleContrastOutOfRange)
{
    for (const char* beta : {"1", "-0.5", "1.5", "-2"})
    {
        const std::string msg = dipoleError("dipoleBeta", "field magnetic;"
            " fluidRelativePermeability 1; beta " + std::string(beta)
          + "; cutoff 4;",
            uniformB);
        EXPECT_NE(msg.find("'beta'"), std::string::npos) << msg;
        EXPECT_NE(msg.find("emCloudProperties"), std::string::npos) << msg;
        EXPECT_NE(msg.find("(-0.5, 1)"), std::string::npos) << msg;
    }
}


// A particle's own contrast ('beta' of initialParticles, a particle's
// entry or the defaults) outside (-1/2, 1) is refused as the law's is,
// naming the particle's dictionary; so is one of the time's cloud read
// from disk (initialCloudTest: the field checks)
TEST(inputErrors, particleContrastOutOfRange)
{
    for (const char* beta : {"1", "-0.5", "-0.7"})
    {
        const std::string msg = cloudError("particleBeta", cloudProperties
            (
                "dynamic",
                "{ position (1 0.5 0.5); U (0 0 0); beta "
              + std::string(beta) + "; }",
                "walls { type rebound; e 1; }", defaults
            )
          + "integration { phi 0.5; tolerance 1e-12; maxIterations 20; }\n"
            "forces {}\n" + uniformB
          + "pairInteractions { contact { model springDashpot; kn 100;"
            " e 1; }\n dipole { field magnetic; fluidRelativePermeability"
            " 1; beta 0.5; cutoff 4; } }\n");
        EXPECT_NE(msg.find("'beta'"), std::string::npos) << msg;
        EXPECT_NE(msg.find("particles[0]"), std::string::npos) << msg;
        EXPECT_NE(msg.find("(-0.5, 1)"), std::string::npos) << msg;
    }
}


// A cut-off inside the contact distance (cutoff < 1 in units of R_i + R_j)
TEST(inputErrors, dipoleCutoffBelowContact)
{
    const std::string msg = dipoleError("dipoleCutoff", "field magnetic;"
        " fluidRelativePermeability 1; beta 0.5; cutoff 0.9;", uniformB);
    EXPECT_NE(msg.find("'cutoff'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("emCloudProperties"), std::string::npos) << msg;
    EXPECT_NE(msg.find("[1, 20]"), std::string::npos) << msg;
}


// A dipole law without the applied field that induces its moments; and an
// electric one given the magnetic fluid's key
TEST(inputErrors, dipoleWithoutField)
{
    const std::string msg = dipoleError("dipoleNoField", "field electric;"
        " fluidRelativePermittivity 2; beta 0.5; cutoff 4;", uniformB);
    EXPECT_NE(msg.find("'electricField'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("emCloudProperties"), std::string::npos) << msg;
    EXPECT_NE(msg.find("dipole"), std::string::npos) << msg;

    const std::string wrongKey = dipoleError("dipoleKey", "field electric;"
        " fluidRelativePermeability 2; beta 0.5; cutoff 4;", uniformB);
    EXPECT_NE(wrongKey.find("fluidRelativePermeability"), std::string::npos)
        << wrongKey;
    EXPECT_NE(wrongKey.find("fluidRelativePermittivity"), std::string::npos)
        << wrongKey;
}


// OpenFOAM's cloudInfo function object looks the cloud up as a
// kinematicCloud and stopped the run at its first step with a stack
// trace: refused before the run, naming the function object and what to
// use instead, nothing written
TEST(inputErrors, cloudInfoFunctionObjectIsRefused)
{
    testCase tc("cloudInfoRefused", withStillFluid
    ({
        {"system/controlDict", {"dictionary",
            controlDictFile("0.1", "0.01").second
          + "functions { info { type cloudInfo;"
            " libs (\"liblagrangianFunctionObjects.so\"); clouds (emCloud); } }\n"}},
        {"constant/emCloudProperties", {"dictionary", cloudProperties
            ("dynamic", "{ position (0.5 0.5 0.5); U (0.1 0 0); }")}}
    }));
    EXPECT_NE(runInCase(tc.dir(), "emParticleFoam"), 0);
    const std::string log = fileText(tc.dir()/"log.test");
    EXPECT_NE(log.find("Function object 'info' (type cloudInfo)"),
        std::string::npos) << log;
    EXPECT_NE(log.find("timeSeries.dat"), std::string::npos) << log;
    EXPECT_EQ(log.find("stack trace"), std::string::npos) << log;
    EXPECT_FALSE(Foam::isDir(tc.dir()/"0.1"));
}


// ************************************************************************* //
