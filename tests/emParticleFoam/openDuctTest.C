/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    The fluid in open and periodic ducts (incompressibleFluid.H) against
    plane Poiseuille and Hagen-Poiseuille flow (doc/verification.md
    Sec. 14). A pipe of radius R, periodic and driven at Ubar by
    meanVelocityForce: u = 2 Ubar (1 - r^2/R^2), -dp/dx = 8 nu Ubar/R^2.
    A channel of height H between no-slip walls, u(y) =
    6 Ubar (y/H)(1 - y/H) and
    dp/dx = -12 nu Ubar/H^2 (kinematic), either fed through an inlet with
    OpenFOAM's fixedProfile (the parabola as a polynomial Function1) and
    left at a fixed outlet pressure, or periodic and driven at Ubar by
    OpenFOAM's meanVelocityForce read from system/fvOptions.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include "IOdictionary.H"
#include <cmath>

using namespace emptest;

namespace
{

typedef std::pair<std::string, std::string> foamFile;

//- A 2D channel, x in [0, 2], y in [0, 1], one cell in z, nx x ny cells;
//  inlet/outlet plain patches, or a cyclic pair
std::string channelMesh(const int ny, const bool periodic)
{
    const std::string ends = periodic
      ? " inlet { type cyclic; neighbourPatch outlet; faces ((0 4 7 3)); }\n"
        " outlet { type cyclic; neighbourPatch inlet; faces ((1 2 6 5)); }\n"
      : " inlet { type patch; faces ((0 4 7 3)); }\n"
        " outlet { type patch; faces ((1 2 6 5)); }\n";
    return
        "scale 1;\n"
        "vertices ((0 0 0) (2 0 0) (2 1 0) (0 1 0)"
        " (0 0 0.1) (2 0 0.1) (2 1 0.1) (0 1 0.1));\n"
        "blocks (hex (0 1 2 3 4 5 6 7) (" + std::to_string(2*ny) + " "
      + std::to_string(ny) + " 1) simpleGrading (1 1 1));\n"
        "boundary (\n" + ends
      + " walls { type wall; faces ((0 1 5 4) (3 7 6 2)); }\n"
        " frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); }\n"
        ");\n";
}

//- The files of the channel at Ubar = 1 m/s, nu = 1 m^2/s (Re = 1)
std::map<std::string, foamFile> channelFiles(const int ny, const bool periodic)
{
    const std::string ends = periodic
      ? "inlet { type cyclic; } outlet { type cyclic; }"
      : "";
    std::map<std::string, foamFile> files
    {
        {"system/blockMeshDict", {"dictionary", channelMesh(ny, periodic)}},
        {"system/controlDict", controlDictFile("1.5", "0.01")},
        {"system/fvSolution", fvSolutionFile("")},
        {"constant/transportProperties", {"dictionary", "nu 1; rho 1;\n"}},
        {"0/U", {"volVectorField",
            "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (1 0 0);\n"
            "boundaryField {\n"
          + (
                periodic ? ends
              : "inlet { type fixedProfile; profile polynomial"
                " (((6 0 0) (1 0 0)) ((-6 0 0) (2 0 0)));"
                " direction (0 1 0); origin 0; }\n"
                "outlet { type zeroGradient; }\n"
            )
          + " walls { type noSlip; } frontAndBack { type empty; } }"}},
        {"0/p", {"volScalarField",
            "dimensions [0 2 -2 0 0 0 0];\ninternalField uniform 0;\n"
            "boundaryField {\n"
          + (
                periodic ? ends
              : "inlet { type zeroGradient; }"
                " outlet { type fixedValue; value uniform 0; }\n"
            )
          + " walls { type zeroGradient; } frontAndBack { type empty; } }"}}
    };
    if (periodic)
    {
        files["system/fvOptions"] = {"dictionary",
            "drive { type meanVelocityForce; selectionMode all;"
            " fields (U); Ubar (1 0 0); }\n"};
    }
    return files;
}

struct channelErrors
{
    //- Largest |u - u_exact| over the cells, relative to Ubar
    double profile;

    //- Relative error of the pressure gradient
    double gradient;
};

//- Run the channel to t = 1.5 H^2/nu (the slowest transient decays as
//  exp(-pi^2 t nu/H^2): by 1e-6) and compare with plane Poiseuille flow
channelErrors runChannel(const int ny, const bool periodic)
{
    testCase tc
    (
        std::string(periodic ? "periodicChannel" : "openChannel")
      + std::to_string(ny),
        channelFiles(ny, periodic)
    );
    foamCase c(tc.dir());
    while (c.runTime.loop())
    {
        c.fluid.solve();
    }

    const Foam::vectorField& C = c.mesh.C().primitiveField();
    const Foam::vectorField& U = c.fluid.U().primitiveField();
    const Foam::scalarField& p = c.fluid.p().primitiveField();
    const double exactGradient = 12;
    double profile = 0;
    double gradient = 0;
    if (periodic)
    {
        // The driving gradient meanVelocityForce wrote with the last time
        Foam::IOdictionary props
        (
            Foam::IOobject
            (
                "driveProperties", c.runTime.timeName(), "uniform", c.mesh,
                Foam::IOobject::MUST_READ, Foam::IOobject::NO_WRITE, false
            )
        );
        gradient =
            std::abs(props.get<Foam::scalar>("gradient") - exactGradient)
           /exactGradient;
    }
    else
    {
        // p = 12 (L - x) away from the inlet's adjustment (x in [0.5, 1.5])
        double pMid = 0, pQuarter = 0;
        int nMid = 0, nQuarter = 0;
        const double dx = 1.0/ny;
        forAll(C, celli)
        {
            if (std::abs(C[celli].x() - (1 - 0.5*dx)) < 0.1*dx)
            {
                pMid += p[celli];
                ++nMid;
            }
            if (std::abs(C[celli].x() - (0.5 + 0.5*dx)) < 0.1*dx)
            {
                pQuarter += p[celli];
                ++nQuarter;
            }
        }
        const double slope =
            (pQuarter/nQuarter - pMid/nMid)/(0.5 - dx);
        gradient = std::abs(slope - exactGradient)/exactGradient;
    }
    forAll(C, celli)
    {
        const double y = C[celli].y();
        if (periodic || std::abs(C[celli].x() - 1.1) < 0.4)
        {
            profile =
                std::max(profile, std::abs(U[celli].x() - 6*y*(1 - y)));
        }
    }
    return {profile, gradient};
}


//- A straight pipe of radius 0.5 about y = z = 0.5, x in [0, 0.2] (cyclic
//  ends, 2 cells), the five-block O-grid of benchmarks/scale/run: a square
//  core of n x n cells and four blocks of n x n between it and the wall
std::string pipeMesh
(
    const int n,
    const std::string& L = "0.2",
    const int nx = 2,
    const std::string& ends =
        " inlet { type cyclic; neighbourPatch outlet; faces ((0 3 2 1)"
        " (4 0 1 5) (5 1 2 6) (6 2 3 7) (7 3 0 4)); }\n"
        " outlet { type cyclic; neighbourPatch inlet; faces ((8 9 10 11)"
        " (12 13 9 8) (13 14 10 9) (14 15 11 10) (15 12 8 11)); }\n"
)
{
    const std::string cells =
        std::to_string(n) + " " + std::to_string(n) + " "
      + std::to_string(nx) + ") simpleGrading (1 1 1";
    std::string text =
        "scale 1;\n"
        "vertices (\n"
        " (0 0.3 0.3) (0 0.7 0.3) (0 0.7 0.7) (0 0.3 0.7)\n"
        " (0 0.1464466094 0.1464466094) (0 0.8535533906 0.1464466094)\n"
        " (0 0.8535533906 0.8535533906) (0 0.1464466094 0.8535533906)\n"
        " (L 0.3 0.3) (L 0.7 0.3) (L 0.7 0.7) (L 0.3 0.7)\n"
        " (L 0.1464466094 0.1464466094) (L 0.8535533906 0.1464466094)\n"
        " (L 0.8535533906 0.8535533906) (L 0.1464466094 0.8535533906));\n"
        "blocks (\n"
        " hex (0 1 2 3 8 9 10 11) (" + cells + ")\n"
        " hex (4 5 1 0 12 13 9 8) (" + cells + ")\n"
        " hex (5 6 2 1 13 14 10 9) (" + cells + ")\n"
        " hex (6 7 3 2 14 15 11 10) (" + cells + ")\n"
        " hex (7 4 0 3 15 12 8 11) (" + cells + "));\n"
        "edges (\n"
        " arc 4 5 (0 0.5 0) arc 5 6 (0 1 0.5) arc 6 7 (0 0.5 1)"
        " arc 7 4 (0 0 0.5)\n"
        " arc 12 13 (L 0.5 0) arc 13 14 (L 1 0.5) arc 14 15 (L 0.5 1)"
        " arc 15 12 (L 0 0.5));\n"
        "boundary (\n" + ends
      + " wall { type wall; faces ((4 5 13 12) (5 6 14 13) (6 7 15 14)"
        " (7 4 12 15)); }\n"
        ");\n";
    // The far end's x
    for (std::size_t at = text.find('L'); at != std::string::npos;
         at = text.find('L', at))
    {
        text.replace(at, 1, L);
    }
    return text;
}

//- The periodic pipe at Ubar = 1 m/s, nu = 1 m^2/s, driven by
//  meanVelocityForce, run to t = 0.6 s = 2.4 R^2/nu (the slowest transient
//  decays as exp(-5.78 t nu/R^2): by 1e-6); the errors of
//  u = 2 Ubar (1 - r^2/R^2) (largest over the cells, of Ubar) and of
//  the driving gradient 8 nu Ubar/R^2 = 32 m/s^2 (relative)
channelErrors runPipe(const int n)
{
    testCase tc
    (
        "periodicPipe" + std::to_string(n),
        {
            {"system/blockMeshDict", {"dictionary", pipeMesh(n)}},
            {"system/controlDict", controlDictFile("0.6", "0.005")},
            {"system/fvSolution", fvSolutionFile("")},
            {"system/fvOptions", {"dictionary",
                "drive { type meanVelocityForce; selectionMode all;"
                " fields (U); Ubar (1 0 0); }\n"}},
            {"constant/transportProperties", {"dictionary",
                "nu 1; rho 1;\n"}},
            {"0/U", {"volVectorField",
                "dimensions [0 1 -1 0 0 0 0];\n"
                "internalField uniform (1 0 0);\n"
                "boundaryField { inlet { type cyclic; } outlet"
                " { type cyclic; } wall { type noSlip; } }"}},
            {"0/p", {"volScalarField",
                "dimensions [0 2 -2 0 0 0 0];\ninternalField uniform 0;\n"
                "boundaryField { inlet { type cyclic; } outlet"
                " { type cyclic; } wall { type zeroGradient; } }"}}
        }
    );
    foamCase c(tc.dir());
    while (c.runTime.loop())
    {
        c.fluid.solve();
    }
    Foam::IOdictionary props
    (
        Foam::IOobject
        (
            "driveProperties", c.runTime.timeName(), "uniform", c.mesh,
            Foam::IOobject::MUST_READ, Foam::IOobject::NO_WRITE, false
        )
    );
    const double R = 0.5, exactGradient = 32;
    const Foam::vectorField& C = c.mesh.C().primitiveField();
    const Foam::vectorField& U = c.fluid.U().primitiveField();
    double profile = 0;
    forAll(C, celli)
    {
        const double r2 =
            Foam::sqr(C[celli].y() - 0.5) + Foam::sqr(C[celli].z() - 0.5);
        profile =
            std::max(profile, std::abs(U[celli].x() - 2*(1 - r2/(R*R))));
    }
    return
    {
        profile,
        std::abs(props.get<Foam::scalar>("gradient") - exactGradient)
       /exactGradient
    };
}

//- An open pipe of length 2 fed by OpenFOAM's mapped inlet: the inlet
//  takes the velocity 0.5 downstream, scaled to the mean Ubar
//  (setAverage), so the inflow develops with the pipe's own flow, no
//  profile written by hand; outlet at p = 0. Run to t = 1.5 s (6 R^2/nu);
//  the errors of the profile over x in [1, 1.6] and of the pressure
//  gradient between x = 0.8 and 1.6 against Hagen-Poiseuille
channelErrors runMappedPipe(const int n)
{
    const std::string ends =
        " inlet { type mappedPatch; sampleMode nearestCell;"
        " sampleRegion region0; samplePatch none; offset (0.5 0 0);"
        " faces ((0 3 2 1) (4 0 1 5) (5 1 2 6) (6 2 3 7) (7 3 0 4)); }\n"
        " outlet { type patch; faces ((8 9 10 11) (12 13 9 8) (13 14 10 9)"
        " (14 15 11 10) (15 12 8 11)); }\n";
    testCase tc
    (
        "mappedPipe" + std::to_string(n),
        {
            {"system/blockMeshDict", {"dictionary",
                pipeMesh(n, "2", 20, ends)}},
            {"system/controlDict", controlDictFile("1.5", "0.02")},
            {"system/fvSolution", fvSolutionFile("")},
            {"constant/transportProperties", {"dictionary",
                "nu 1; rho 1;\n"}},
            {"0/U", {"volVectorField",
                "dimensions [0 1 -1 0 0 0 0];\n"
                "internalField uniform (1 0 0);\n"
                "boundaryField { inlet { type mapped; value uniform (1 0 0);"
                " interpolationScheme cell; setAverage true;"
                " average (1 0 0); } outlet { type zeroGradient; }"
                " wall { type noSlip; } }"}},
            {"0/p", {"volScalarField",
                "dimensions [0 2 -2 0 0 0 0];\ninternalField uniform 0;\n"
                "boundaryField { inlet { type zeroGradient; } outlet"
                " { type fixedValue; value uniform 0; }"
                " wall { type zeroGradient; } }"}}
        }
    );
    foamCase c(tc.dir());
    while (c.runTime.loop())
    {
        c.fluid.solve();
    }
    const double R = 0.5, exactGradient = 32, dx = 0.1;
    const Foam::vectorField& C = c.mesh.C().primitiveField();
    const Foam::vectorField& U = c.fluid.U().primitiveField();
    const Foam::scalarField& p = c.fluid.p().primitiveField();
    const Foam::scalarField& V = c.mesh.V().field();
    double profile = 0, p1 = 0, v1 = 0, p2 = 0, v2 = 0;
    forAll(C, celli)
    {
        const double x = C[celli].x();
        const double r2 =
            Foam::sqr(C[celli].y() - 0.5) + Foam::sqr(C[celli].z() - 0.5);
        if (x > 1 && x < 1.6)
        {
            profile =
                std::max(profile, std::abs(U[celli].x() - 2*(1 - r2/(R*R))));
        }
        if (std::abs(x - (0.8 + 0.5*dx)) < 0.1*dx)
        {
            p1 += p[celli]*V[celli];
            v1 += V[celli];
        }
        if (std::abs(x - (1.6 - 0.5*dx)) < 0.1*dx)
        {
            p2 += p[celli]*V[celli];
            v2 += V[celli];
        }
    }
    const double gradient = (p1/v1 - p2/v2)/(0.8 - dx);
    return {profile, std::abs(gradient - exactGradient)/exactGradient};
}

} // End anonymous namespace


// Open and periodic channels on ny = 8 and 16 cells across: the profile
// (largest error over the cells of x in [0.7, 1.5]) and the pressure
// gradient approach plane Poiseuille flow at second order in the cell
// size (each error falls by 4 +- 1 from 8 to 16 cells), and on 16 cells
// are within the stated mesh errors (doc/verification.md 'Open ducts').
TEST(openDuct, channelFlowIsPlanePoiseuille)
{
    for (const bool periodic : {false, true})
    {
        const channelErrors coarse = runChannel(8, periodic);
        const channelErrors fine = runChannel(16, periodic);
        std::cout << "    " << (periodic ? "periodic" : "open")
            << " channel: profile error " << coarse.profile << " -> "
            << fine.profile << " Ubar, gradient error " << coarse.gradient
            << " -> " << fine.gradient << " (8 -> 16 cells across)\n";
        EXPECT_NEAR(coarse.profile/fine.profile, 4, 1);
        EXPECT_NEAR(coarse.gradient/fine.gradient, 4, 1);
        EXPECT_LT(fine.profile, 0.02);
        EXPECT_LT(fine.gradient, 0.02);
    }
}


// Hagen-Poiseuille: the periodic pipe on the O-grid, n = 4 and 8 cells
// per block edge (the wall's circle resolved by 16 and 32 straight
// faces): profile and driving gradient within the stated mesh errors
// (on n = 8: 0.1 Ubar and 5 %; measured 0.021 and 1.1 %), each falling
// by more than 2.2 from n = 4 to 8 (measured 2.9 and 2.8: order 1.5, the
// polygonal wall's area and the O-grid's skewed cells).
TEST(openDuct, periodicPipeFlowIsHagenPoiseuille)
{
    const channelErrors coarse = runPipe(4);
    const channelErrors fine = runPipe(8);
    std::cout << "    periodic pipe: profile error " << coarse.profile
        << " -> " << fine.profile << " Ubar, gradient error "
        << coarse.gradient << " -> " << fine.gradient << " (n 4 -> 8)\n";
    EXPECT_GT(coarse.profile/fine.profile, 2.2);
    EXPECT_GT(coarse.gradient/fine.gradient, 2.2);
    EXPECT_LT(fine.profile, 0.1);
    EXPECT_LT(fine.gradient, 0.05);
}


// The open pipe fed by OpenFOAM's mapped inlet develops Hagen-Poiseuille
// flow by itself (n = 6: the wall's circle of 24 faces): profile and
// pressure gradient away from the ends within the stated mesh errors
// (0.1 Ubar and 5 %).
TEST(openDuct, mappedInletPipeDevelopsHagenPoiseuille)
{
    const channelErrors e = runMappedPipe(6);
    std::cout << "    open pipe, mapped inlet: profile error " << e.profile
        << " Ubar, pressure gradient error " << e.gradient << " (n 6)\n";
    EXPECT_LT(e.profile, 0.1);
    EXPECT_LT(e.gradient, 0.05);
}


// A bad fvOptions entry stops the fluid's construction, before any
// output, naming the file
TEST(openDuct, badFvOptionsAreRefusedAtConstruction)
{
    auto files = channelFiles(8, true);
    files["system/fvOptions"] = {"dictionary",
        "drive { type noSuchSource; selectionMode all; fields (U); }\n"};
    testCase tc("badFvOptions", files);
    Foam::FatalError.throwExceptions();
    Foam::FatalIOError.throwExceptions();
    std::string msg;
    try
    {
        foamCase c(tc.dir());
    }
    catch (const Foam::error& err)
    {
        msg = err.message();
    }
    EXPECT_NE(msg.find("noSuchSource"), std::string::npos) << msg;
}


// ************************************************************************* //
