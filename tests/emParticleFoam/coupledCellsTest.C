/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    The cells inside a particle across cyclic and processor patches
    (particleCells.H, processorParticleCells.H, doc/physics.md Sec. 4.4):
    the set equals a brute-force scan over the periodic images, also where
    the walk is skipped (a sphere below its cell's reach); a particle
    straddling a cyclic boundary sees the mean fluid velocity of one in the
    middle and gives the fluid the same force, which sums to minus its own;
    and, through the solver, a two-way coupled particle straddling the
    cyclic or the processor boundary (serial, 2 ranks) runs as the same
    particle in the middle of the mesh, conserving momentum.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include "emParticleCloud.H"
#include "particleCells.H"
#include "particleFluidExchange.H"
#include "eigenVector.H"
#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <vector>

using namespace emptest;

namespace
{

//- Cells whose centres lie within R of x or of one of its images by the
//  periods L (the three components; 0: not periodic), by scanning all cells
std::set<Foam::label> scanImages
(
    const Foam::fvMesh& mesh,
    const Foam::point& x,
    const double R,
    const Foam::vector& L
)
{
    std::set<Foam::label> inside;
    const Foam::vectorField& C = mesh.C();
    for (int i = -1; i <= 1; ++i)
    {
        for (int j = -1; j <= 1; ++j)
        {
            for (int k = -1; k <= 1; ++k)
            {
                const Foam::point xi =
                    x + Foam::vector(i*L.x(), j*L.y(), k*L.z());
                forAll(C, c)
                {
                    if (Foam::magSqr(C[c] - xi) <= R*R)
                    {
                        inside.insert(c);
                    }
                }
            }
        }
    }
    return inside;
}

} // End anonymous namespace


// The cells inside a sphere in the fully periodic box (10 x 5 x 5 cells of
// 0.2, periods (2, 1, 1)): at a corner (straddling all three cyclic pairs),
// at an x1 end and in the middle, R up to 0.45 (the largest radius the
// input check allows is 0.5). The walk's set equals the brute-force scan
// of the 27 images exactly, each cell once; the corner sphere holds as
// many cells as the same sphere moved by whole cells into the middle.
TEST(coupledCells, cellsAcrossCyclicPatchesEqualImageScan)
{
    testCase tc("cellsAcrossCyclics", periodicBoxFiles());
    foamCase c(tc.dir());
    const Foam::vector L(2, 1, 1);
    Foam::DynamicList<Foam::label> cells;
    struct sphere { Foam::point x; double R; };
    const sphere spheres[] =
    {
        {{0.05, 0.07, 0.93}, 0.45},     // corner: three cyclic pairs
        {{0.85, 0.47, 0.53}, 0.45},     // the corner one moved by cells
        {{1.97, 0.5, 0.5}, 0.3},        // the x1 = 2 end
        {{1.03, 0.41, 0.62}, 0.3},      // middle
        {{0.02, 0.5, 0.5}, 0.05},       // smaller than a cell
    };
    std::vector<std::size_t> counts;
    for (const sphere& s : spheres)
    {
        const Foam::label celli = c.mesh.findCell(s.x);
        Foam::cellsInsideParticle(c.mesh, s.x, s.R, celli, cells);
        std::set<Foam::label> expected = scanImages(c.mesh, s.x, s.R, L);
        if (expected.empty())
        {
            expected.insert(celli);
        }
        const std::set<Foam::label> found(cells.begin(), cells.end());
        EXPECT_EQ(found.size(), std::size_t(cells.size()))
            << "a cell listed twice at " << s.x;
        EXPECT_TRUE(found == expected)
            << "at " << s.x << " R " << s.R << ": walk " << found.size()
            << " cells, scan " << expected.size();
        counts.push_back(found.size());
    }
    EXPECT_EQ(counts[0], counts[1]);
    EXPECT_GT(counts[0], 40u);
    std::cout << "    corner sphere R 0.45: " << counts[0] << " cells, "
        << "moved into the middle: " << counts[1] << '\n';
}


// The walk is skipped where its first ring can find no centre (a sphere
// below its cell's reach, particleCells.H): the cells found still equal
// the brute-force scan, for 3,000 random spheres with R from 0.02 to 0.25
// in the periodic box of cells 0.2 wide (R < 0.05 the test by volume, up
// to 0.1 the reach, beyond it the walk; a reach of the whole cell width
// would miss the neighbour of every sphere within R - 0.1 of a face). On
// a graded, sheared block of planar cells the walk itself departs from
// the scan now and then (a centre inside that only a cell with its centre
// outside touches): there 3,000 spheres with R from 0.02 to 0.3 are also
// walked below the reach (the debug switch), which stops if the walk
// finds another cell there.
TEST(coupledCells, aWalkIsSkippedOnlyWhereItFindsNothing)
{
    const bool wasThrowing = Foam::FatalError.throwExceptions();
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0, 1);
    Foam::DynamicList<Foam::label> cells;
    const auto check = [&]
    (
        const Foam::fvMesh& mesh,
        const Foam::point& x,
        const double R,
        const Foam::vector& L
    )
    {
        const Foam::label celli = mesh.findCell(x);
        if (celli < 0)
        {
            return 0;
        }
        Foam::cellsInsideParticle(mesh, x, R, celli, cells);
        if (L == Foam::vector::zero)
        {
            return cells.size() > 1 ? 1 : 0;
        }
        std::set<Foam::label> expected = scanImages(mesh, x, R, L);
        if (expected.empty())
        {
            expected.insert(celli);
        }
        const std::set<Foam::label> found(cells.begin(), cells.end());
        EXPECT_TRUE(found == expected && found.size() == cells.size())
            << "at " << x << " R " << R << ": " << found.size()
            << " cells found, " << expected.size() << " by the scan";
        return found.size() > 1 ? 1 : 0;
    };

    testCase box("cellsSkipWalkBox", periodicBoxFiles());
    foamCase c(box.dir());
    int several = 0;
    for (int k = 0; k < 3000; ++k)
    {
        const Foam::point x(2*u(rng), u(rng), u(rng));
        several += check(c.mesh, x, 0.02 + 0.23*u(rng), {2, 1, 1});
    }
    EXPECT_GT(several, 300);

    testCase sheared
    (
        "cellsSkipWalkSheared",
        {{"system/blockMeshDict", {"dictionary", gradedShearedBlockMesh}}}
    );
    const meshCase m(sheared.dir());
    const Foam::fvMesh& mesh = m.mesh;
    several = 0;
    Foam::particleCellSearch::debug = 1;
    EXPECT_NO_THROW
    (
        for (int k = 0; k < 3000; ++k)
        {
            const Foam::point x(2.4*u(rng), u(rng), u(rng));
            several += check(mesh, x, 0.02 + 0.28*u(rng), Foam::Zero);
        }
    );
    Foam::particleCellSearch::debug = 0;
    EXPECT_GT(several, 300);
    // as the binary runs every other test (testMain.C)
    Foam::FatalError.throwExceptions(wasThrowing);
}


// A particle straddling the cyclic pair x1 = 0 / 2 of the test case (walls
// in x2, x3) and the same particle moved by four cells into the middle,
// in a shear flow U = (x2 + 2 x3, x2 x3, 1) (cell values): the same cells
// relative to the particle, so the same mean fluid velocity (Eq. 6.5) to
// 1e-14; with a force F on each, the reverse force (Eq. 6.6) summed over
// the cells is -F on each particle to 1e-14 relative, and the straddling
// particle puts the same share of it behind the cyclic boundary (x1 > 1)
// as the middle one puts beyond x1 = 0.8.
TEST(coupledCells, straddlingCyclicSeesAndPushesAsInTheMiddle)
{
    testCase tc
    (
        "straddlingCyclic",
        {
            {"constant/emCloudProperties", {"dictionary", cloudProperties
            (
                "ballistic",
                "{ position (0.05 0.47 0.55); U (0 0 0); }\n"
                "{ position (0.85 0.47 0.55); U (0 0 0); }",
                "walls { type rebound; e 1; }",
                "radius 0.35; density 1000; charge 0; gamma 0; species 1;"
            )}}
        }
    );
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);
    ASSERT_EQ(cloud.size(), 2);

    Foam::dictionary twoWay;
    twoWay.add("coupling", "twoWay");
    Foam::particleFluidExchange exchange(c.fluid, twoWay);
    Foam::List<Foam::point> x(2);
    std::vector<Eigen::Vector3d> F(2);
    Foam::label i = 0;
    for (const Foam::emParticle& p : cloud)
    {
        x[i] = p.r();
        F[i] = i ? Eigen::Vector3d(-0.3, 2, 0.7) : Eigen::Vector3d(1, -0.5, 2);
        ++i;
    }
    ASSERT_LT(x[0].x(), 0.5) << "cloud order";
    exchange.findCells(cloud, x);

    Foam::volVectorField U
    (
        Foam::IOobject("Utest", c.runTime.timeName(), c.mesh),
        c.mesh,
        Foam::dimensionedVector(Foam::dimVelocity, Foam::Zero)
    );
    const Foam::volVectorField& C = c.mesh.C();
    forAll(U, celli)
    {
        const Foam::point& y = C[celli];
        U[celli] = Foam::vector(y.y() + 2*y.z(), y.y()*y.z(), 1);
    }
    exchange.shareFluidVelocity(U);
    const Foam::vector edge = exchange.meanFluidVelocity(U, 0);
    const Foam::vector middle = exchange.meanFluidVelocity(U, 1);
    EXPECT_LT(Foam::mag(edge - middle), 1e-14) << edge << " " << middle;
    Foam::DynamicList<Foam::label> work;
    EXPECT_LT
    (
        Foam::mag
        (
            Foam::meanOverParticle(U, x[0], 0.35, c.mesh.findCell(x[0]), work)
          - edge
        ),
        1e-14
    );

    exchange.setReverseForce(F);
    const Foam::vectorField& f = c.fluid.particleForce();
    const Foam::scalarField& V = c.mesh.V();
    const double rho = c.fluid.rho();
    Foam::vector sum[2] = {Foam::Zero, Foam::Zero};
    Foam::vector far[2] = {Foam::Zero, Foam::Zero};
    forAll(f, celli)
    {
        const Foam::vector fV = rho*V[celli]*f[celli];
        const int owner = C[celli].x() > 0.45 && C[celli].x() < 1.25;
        sum[owner] += fV;
        if (owner ? C[celli].x() < 0.8 : C[celli].x() > 1)
        {
            far[owner] += fV;
        }
    }
    for (int k = 0; k < 2; ++k)
    {
        const Foam::vector Fk(toFoam(F[k]));
        EXPECT_LT(Foam::mag(sum[k] + Fk), 1e-14*Foam::mag(Fk)) << k;
    }
    // Share beyond the boundary (straddling) and beyond x1 = 0.8 (middle)
    const double share0 = -(far[0] & toFoam(F[0]))/Foam::magSqr(toFoam(F[0]));
    const double share1 = -(far[1] & toFoam(F[1]))/Foam::magSqr(toFoam(F[1]));
    std::cout << "    mean U straddling " << edge << ", middle " << middle
        << "; share of the force behind the boundary " << share0
        << " (middle: " << share1 << ")\n";
    EXPECT_GT(share0, 0.1);
    EXPECT_LT(std::abs(share0 - share1), 1e-14);
}



namespace
{

//- The fully periodic box, two-way coupled, one particle (R 0.3, more
//  than a cell: about 14 cells inside) at 'position' with velocity
//  (0.3 0.1 -0.05) in fluid at rest, Chow drag, 20 steps of 0.01 s;
//  decomposeParDict for 2 ranks split at x1 = 1
std::map<std::string, std::pair<std::string, std::string>> straddlingCase
(
    const std::string& position
)
{
    return
    {
        {"system/blockMeshDict", {"dictionary", periodicBlockMesh}},
        {"system/controlDict", controlDictFile("0.2", "0.01")},
        {"system/fvSolution", fvSolutionFile
        (
            "staggered { tolerance 1e-10; Kd 10; maxDeltaT 0.01; }\n"
        )},
        {"system/decomposeParDict", {"dictionary",
            "numberOfSubdomains 2; method simple;\n"
            "simpleCoeffs { n (2 1 1); delta 0.001; }\n"}},
        {"0/U", periodicField("volVectorField", "[0 1 -1 0 0 0 0]",
            "(0 0 0)")},
        {"0/p", periodicField("volScalarField", "[0 2 -2 0 0 0 0]", "0")},
        {"constant/transportProperties", {"dictionary",
            "nu 1e-2; rho 1000;"}},
        {"constant/emCloudProperties", {"dictionary",
            "motion dynamic; coupling twoWay;\n"
            "integration { phi 0.5; tolerance 1e-13; maxIterations 50; }\n"
            "forces { drag { law Chow; } }\n"
            "initialParticles { radius 0.3; density 2000; charge 0;"
            " gamma 0; species 1;\n"
            " particles ( { position " + position + "; U (0.3 0.1 -0.05); } );"
            " }\n"
            "patchInteraction {}\n"}}
    };
}

} // End anonymous namespace


// Through the solver: the particle in the middle of the box, M (0.45 0.47
// 0.53), and the same particle moved by whole cells to straddle the corner
// of three cyclic pairs, K (0.05 0.07 0.93) (on 2 ranks split at x1 = 1
// also the processorCyclic x1 = 0 / 2), or, on 2 ranks, the processor
// boundary, P (1.05 0.47 0.53). The box is periodic and the flow starts at
// rest, so physics is invariant under the shift: every column of the time
// series (dt, K, the particle's velocity, the mean fluid velocity, the
// fluid's and the particle's momentum, the particle's step mean) must be
// M's to 1e-9 of the column's largest value (the staggered iteration's
// TOL 1e-10 and the pressure solver's 1e-12 bound the difference), and in
// every run fluid plus particle momentum stays at the initial m v to 1e-9
// of it (measured: 4e-14 and 2e-14). With cells that stopped at the
// cyclic boundary (the code before they crossed it) K's serial run
// differed from M's by 21 % in the fluid's momentum at the end (6.31
// against 8.00 N s) and by 2 of 7 in the iteration count K.
TEST(coupledCells, straddlingParticleRunsAsInTheMiddle)
{
    const std::string M = "(0.45 0.47 0.53)", K = "(0.05 0.07 0.93)",
        P = "(1.05 0.47 0.53)";
    testCase middle("straddleMiddle", straddlingCase(M));
    ASSERT_EQ(runInCase(middle.dir(), "emParticleFoam"), 0)
        << fileText(middle.dir()/"log.test");
    const auto rowsM = timeSeries(middle.dir());
    ASSERT_EQ(rowsM.size(), 20u);

    const double pi = 3.14159265358979323846;
    const double m = 2000*4.0/3.0*pi*std::pow(0.3, 3);
    const double P0[3] = {0.3*m, 0.1*m, -0.05*m};
    const double P0mag = m*std::sqrt(0.09 + 0.01 + 0.0025);
    const int fluidMomentum = 18, particleMomentum = 21;
    std::vector<double> scale(rowsM[0].size(), 1e-300);
    for (const auto& row : rowsM)
    {
        for (std::size_t c = 0; c < row.size(); ++c)
        {
            scale[c] = std::max(scale[c], std::abs(row[c]));
        }
    }
    // The fluid took up a visible part of the momentum
    EXPECT_GT(std::abs(rowsM.back()[fluidMomentum]), 0.05*P0[0]);

    struct run { std::string name, position; int nProcs; };
    const run runs[] =
    {
        {"straddleCyclic", K, 1},
        {"straddleCyclicRanks", K, 2},
        {"straddleProcessorRanks", P, 2},
    };
    for (const run& r : runs)
    {
        testCase tc(r.name, straddlingCase(r.position));
        ASSERT_EQ
        (
            r.nProcs > 1
          ? runParallel(tc.dir(), r.nProcs)
          : runInCase(tc.dir(), "emParticleFoam"),
            0
        ) << fileText(tc.dir()/"log.test");
        const auto rows = timeSeries(tc.dir());
        ASSERT_EQ(rows.size(), rowsM.size()) << r.name;
        double worst = 0, departure = 0;
        for (std::size_t k = 0; k < rows.size(); ++k)
        {
            for (std::size_t c = 1; c < rows[k].size(); ++c)
            {
                // not w_K (at convergence a round-off residual of
                // 1e-11), the restarts, the particle count, the bound of
                // the next w_K (its sampling count differs for a particle
                // over several cells)
                if (c != 3 && c != 4 && c != 17 && c != 30)
                {
                    worst = std::max
                    (
                        worst, std::abs(rows[k][c] - rowsM[k][c])/scale[c]
                    );
                }
            }
            for (int d = 0; d < 3; ++d)
            {
                departure = std::max
                (
                    departure,
                    std::abs
                    (
                        rows[k][fluidMomentum + d]
                      + rows[k][particleMomentum + d] - P0[d]
                    )/P0mag
                );
            }
        }
        std::cout << "    " << r.name << " (" << r.nProcs << " rank"
            << (r.nProcs > 1 ? "s" : "") << "): largest difference from the"
            << " middle " << worst << " of the column's largest, momentum"
            << " departure " << departure << '\n';
        EXPECT_LT(worst, 1e-9) << r.name;
        EXPECT_LT(departure, 1e-9) << r.name;
    }
}


// ************************************************************************* //
