/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Lazy tracking (convexCells.H, emParticle.H): the in-cell test against
    OpenFOAM's own tracking on random points; warped cells kept off the
    fast path; lazy against always-tracked runs of the same scenes (same
    particles to round-off, same cells, same patch events); a write while
    particles lag.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include "emParticleCloud.H"
#include "convexCells.H"
#include "convexCell.H"
#include "eigenVector.H"
#include <map>
#include <random>

using namespace emptest;

namespace
{

typedef std::pair<std::string, std::string> foamFile;

//- The test box with plain patches at x = 0 and 2 (re-insertion), walls
//  elsewhere; 'moved' replaces the vertex list (a moved vertex)
std::string boxMesh
(
    const std::string& cells = "(10 5 5)",
    const std::string& vertices =
        "(0 0 0) (2 0 0) (2 1 0) (0 1 0) (0 0 1) (2 0 1) (2 1 1) (0 1 1)"
)
{
    return
        "scale 1;\nvertices (" + vertices + ");\n"
        "blocks (hex (0 1 2 3 4 5 6 7) " + cells + " simpleGrading (1 1 1));\n"
        "boundary (\n"
        " left { type patch; faces ((0 4 7 3)); }\n"
        " right { type patch; faces ((1 2 6 5)); }\n"
        " walls { type wall; faces ((0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); }\n"
        ");\n";
}

//- The files of a case on boxMesh: prescribed fluid at U0, the cloud
std::map<std::string, foamFile> boxFiles
(
    const std::string& U0,
    const std::string& cloud,
    const std::string& endTime
)
{
    return
    {
        {"system/blockMeshDict", {"dictionary", boxMesh()}},
        {"system/controlDict", controlDictFile(endTime, "0.05")},
        {"constant/transportProperties", {"dictionary",
            "nu 1e-2; rho 1000; flow prescribed;\n"}},
        {"0/U", {"volVectorField",
            "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform " + U0
          + ";\nboundaryField { left { type fixedValue; value uniform " + U0
          + "; } right { type zeroGradient; } walls { type slip; } }"}},
        {"0/p", {"volScalarField",
            "dimensions [0 2 -2 0 0 0 0];\ninternalField uniform 0;\n"
            "boundaryField { left { type zeroGradient; }"
            " right { type zeroGradient; } walls { type zeroGradient; } }"}},
        {"constant/emCloudProperties", {"dictionary", cloud}}
    };
}

//- Seeded particles: positions in the box, velocities up to vMax
std::string particles(const int n, const double vMax, const unsigned seed)
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::ostringstream os;
    for (int i = 0; i < n; ++i)
    {
        const double x = 0.1 + 1.8*u(gen), y = 0.1 + 0.8*u(gen),
            z = 0.1 + 0.8*u(gen);
        os  << "{ position (" << x << ' ' << y << ' ' << z << "); U ("
            << vMax*(2*u(gen) - 1) << ' ' << vMax*(2*u(gen) - 1) << ' '
            << vMax*(2*u(gen) - 1) << "); }\n";
    }
    return os.str();
}

const char* patches =
    "walls { type rebound; e 0.8; }\n"
    "left { type reinsert; neighbourPatch right; }\n"
    "right { type reinsert; neighbourPatch left; }";

//- Does OpenFOAM's tracking from the centre of celli to x stay in celli?
bool trackedInside(const Foam::polyMesh& mesh, const Foam::label celli,
    const Foam::point& x)
{
    Foam::particle p(mesh, mesh.cellCentres()[celli], celli);
    const Foam::scalar left = p.track(x - p.position(), 0);
    return left == 0 && p.cell() == celli;
}

//- Distance of x behind the nearest face plane of celli (< 0: in front)
double depth(const Foam::polyMesh& mesh, const Foam::label celli,
    const Foam::point& x)
{
    double d = Foam::GREAT;
    for (const Foam::label facei : mesh.cells()[celli])
    {
        const Foam::vector S =
            mesh.faceOwner()[facei] == celli
          ? mesh.faceAreas()[facei] : -mesh.faceAreas()[facei];
        d = std::min(d, -emp::planeDistance(Foam::toEigen(x),
            Foam::toEigen(mesh.faceCentres()[facei]), Foam::toEigen(S)));
    }
    return d;
}

//- Random points around random cells of the mesh: count what the in-cell
//  test and tracking say. Any point the test accepts must be tracked
//  inside; a point tracked inside and deeper than twice the margin must
//  be accepted when its cell is convex.
struct pointCounts { int accepted = 0, inside = 0, wrong = 0, missed = 0; };

pointCounts samplePoints(const Foam::polyMesh& mesh,
    const Foam::convexCells& cells, const int n, const unsigned seed)
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::uniform_int_distribution<int> pick(0, mesh.nCells() - 1);
    pointCounts c;
    for (int k = 0; k < n; ++k)
    {
        const Foam::label celli = pick(gen);
        const Foam::boundBox bb(mesh.points(), mesh.cellPoints()[celli], false);
        const Foam::vector span = bb.span();
        // Points up to 20 % of the cell beyond its box, some on the margin:
        // every tenth is moved onto a face plane's neighbourhood
        Foam::point x
        (
            bb.min().x() + span.x()*(1.4*u(gen) - 0.2),
            bb.min().y() + span.y()*(1.4*u(gen) - 0.2),
            bb.min().z() + span.z()*(1.4*u(gen) - 0.2)
        );
        if (k % 10 == 0)
        {
            x.x() = bb.max().x() - (2*u(gen) - 1)*3*cells.margin();
        }
        const bool accepted = cells.contains(celli, x);
        const bool inside = trackedInside(mesh, celli, x);
        c.accepted += accepted;
        c.inside += inside;
        c.wrong += accepted && !inside;
        c.missed +=
            cells.convex(celli) && inside && !accepted
         && depth(mesh, celli, x) > 2*cells.margin();
    }
    return c;
}

//- Per particle id: cell and state
struct particleState
{
    Foam::label cell;
    Foam::vector x, U;
};

std::map<Foam::label, particleState> states(const Foam::emParticleCloud& c)
{
    std::map<Foam::label, particleState> s;
    for (const Foam::emParticle& p : c)
    {
        s[p.id()] = {p.cell(), p.r(), p.U()};
    }
    return s;
}

//- Run the same case lazily and always tracked, step by step; compare
//  every particle at every step; return the counts of what happened
struct comparison
{
    double dx = 0, dU = 0;
    int cellChanges = 0, reversals = 0, cellMismatches = 0;
    Foam::label lazyMoves = 0, alwaysLazyMoves = 0, reinserted = 0;
    Foam::label cellTests = 0;
    bool sameCounts = true;
};

comparison compareRuns(const std::string& name, const std::string& U0,
    const std::string& cloud, const std::string& endTime)
{
    testCase lazy(name + "Lazy", boxFiles(U0, cloud, endTime));
    testCase always
    (
        name + "Always", boxFiles(U0, cloud + "tracking always;\n", endTime)
    );
    foamCase a(lazy.dir()), b(always.dir());
    Foam::emParticleCloud ca(a.fluid), cb(b.fluid);
    EXPECT_TRUE(ca.lazyTracking());
    EXPECT_FALSE(cb.lazyTracking());
    comparison r;
    std::map<Foam::label, particleState> last(states(ca));
    while (a.runTime.loop())
    {
        b.runTime.loop();
        a.fluid.solve();
        b.fluid.solve();
        ca.evolve();
        cb.evolve();
        const auto sa(states(ca)), sb(states(cb));
        r.sameCounts = r.sameCounts && sa.size() == sb.size();
        for (const auto& kv : sa)
        {
            const auto it = sb.find(kv.first);
            if (it == sb.end())
            {
                r.sameCounts = false;
                continue;
            }
            const particleState& pa = kv.second;
            const particleState& pb = it->second;
            r.cellMismatches += pa.cell != pb.cell;
            r.dx = std::max(r.dx, double(Foam::mag(pa.x - pb.x)));
            r.dU = std::max(r.dU, double(Foam::mag(pa.U - pb.U)));
            const particleState& before = last[kv.first];
            r.cellChanges += pa.cell != before.cell;
            r.reversals +=
                (pa.U.y()*before.U.y() < 0) + (pa.U.z()*before.U.z() < 0);
        }
        last = sa;
    }
    r.lazyMoves = ca.nLazyMoves();
    r.cellTests = ca.nCellTests();
    r.alwaysLazyMoves = cb.nLazyMoves();
    r.reinserted = ca.patchInteraction().nReinserted();
    EXPECT_EQ(r.reinserted, cb.patchInteraction().nReinserted());
    return r;
}

void report(const std::string& what, const comparison& r)
{
    std::cout << "    " << what << ": " << r.lazyMoves << " lazy moves, "
        << r.cellTests << " in-cell tests, "
        << r.cellChanges << " cell changes, " << r.reversals
        << " velocity reversals, " << r.reinserted << " re-insertions; lazy"
        << " - always: |dx| <= " << r.dx << " m, |dU| <= " << r.dU
        << " m/s, " << r.cellMismatches << " cells differ\n";
}

} // End anonymous namespace


// The in-cell test never accepts a point that OpenFOAM's tracking from the
// cell centre takes out of the cell (2000 random points around random
// cells, a tenth within 3 margins of a face plane), and on a box mesh,
// every cell convex, it accepts every point tracked inside deeper than two
// margins.
TEST(lazyTracking, inCellTestAgreesWithTracking)
{
    testCase tc
    (
        "convexBox", {{"system/blockMeshDict", {"dictionary", boxMesh()}}}
    );
    meshCase m(tc.dir());
    const Foam::convexCells cells(m.mesh);
    EXPECT_EQ(cells.nConvex(), m.mesh.nCells());
    EXPECT_EQ(cells.nBoxes(), m.mesh.nCells()) << "the box test's path";
    const pointCounts c = samplePoints(m.mesh, cells, 2000, 7);
    std::cout << "    box: " << c.accepted << " accepted, " << c.inside
        << " tracked inside of 2000\n";
    EXPECT_EQ(c.wrong, 0);
    EXPECT_EQ(c.missed, 0);
    EXPECT_GT(c.accepted, 400) << "a weak test";
    EXPECT_LT(c.accepted, 1900) << "a weak test";
}


//- The test box sheared along x by 0.3 over its height: planar and
//  convex cells, none an axis-aligned box
testCase parallelepiped()
{
    return testCase
    (
        "parallelepiped",
        {{"system/blockMeshDict", {"dictionary", boxMesh
            (
                "(6 3 3)",
                "(0 0 0) (2 0 0) (2 1 0) (0 1 0)"
                " (0.3 0 1) (2.3 0 1) (2.3 1 1) (0.3 1 1)"
            )}}}
    );
}


namespace
{

//- Two blocks, x in (0, 1) a box, x in (1, 2) with its corner (2 1 1)
//  moved by (0.05 0.1 -0.15): the second block's cells are warped
testCase warpedBox()
{
    return testCase
    (
        "warpedBox",
        {{"system/blockMeshDict", {"dictionary",
            "scale 1;\n"
            "vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0)"
            " (0 0 1) (1 0 1) (1 1 1) (0 1 1)"
            " (2 0 0) (2 1 0) (2 0 1) (2.05 1.1 0.85));\n"
            "blocks (hex (0 1 2 3 4 5 6 7) (2 3 3) simpleGrading (1 1 1)\n"
            " hex (1 8 9 2 5 10 11 6) (2 3 3) simpleGrading (1 1 1));\n"
            "boundary ();\n"
            "defaultPatch { name walls; type wall; }\n"}}}
    );
}


//- A straight pipe along x (length 2, radius 0.5 about y = z = 0.5), the
//  usual five-block O-grid: a square core (side 0.4; 8 x 8 cells) and four
//  blocks (8 x 6) between its sides and the arcs, 20 cells along x
testCase straightPipe()
{
    return testCase
    (
        "straightPipe",
        {{"system/blockMeshDict", {"dictionary",
            "scale 1;\n"
            "vertices\n(\n"
            " (0 0.3 0.3) (0 0.7 0.3) (0 0.7 0.7) (0 0.3 0.7)\n"
            " (0 0.1464466094 0.1464466094) (0 0.8535533906 0.1464466094)\n"
            " (0 0.8535533906 0.8535533906) (0 0.1464466094 0.8535533906)\n"
            " (2 0.3 0.3) (2 0.7 0.3) (2 0.7 0.7) (2 0.3 0.7)\n"
            " (2 0.1464466094 0.1464466094) (2 0.8535533906 0.1464466094)\n"
            " (2 0.8535533906 0.8535533906) (2 0.1464466094 0.8535533906)\n"
            ");\n"
            "blocks\n(\n"
            " hex (0 1 2 3 8 9 10 11) (8 8 20) simpleGrading (1 1 1)\n"
            " hex (4 5 1 0 12 13 9 8) (8 6 20) simpleGrading (1 1 1)\n"
            " hex (5 6 2 1 13 14 10 9) (8 6 20) simpleGrading (1 1 1)\n"
            " hex (6 7 3 2 14 15 11 10) (8 6 20) simpleGrading (1 1 1)\n"
            " hex (7 4 0 3 15 12 8 11) (8 6 20) simpleGrading (1 1 1)\n"
            ");\n"
            "edges\n(\n"
            " arc 4 5 (0 0.5 0) arc 5 6 (0 1 0.5)"
            " arc 6 7 (0 0.5 1) arc 7 4 (0 0 0.5)\n"
            " arc 12 13 (2 0.5 0) arc 13 14 (2 1 0.5)"
            " arc 14 15 (2 0.5 1) arc 15 12 (2 0 0.5)\n"
            ");\n"
            "boundary ();\n"
            "defaultPatch { name walls; type wall; }\n"}}}
    );
}


//- A box mesh graded in every direction (cells 0.05-0.4 long, coordinates
//  not exact in binary)
testCase gradedBox()
{
    return testCase
    (
        "gradedBox",
        {{"system/blockMeshDict", {"dictionary",
            "scale 1;\n"
            "vertices ((0 0 0) (2 0 0) (2 1 0) (0 1 0)"
            " (0 0 1) (2 0 1) (2 1 1) (0 1 1));\n"
            "blocks (hex (0 1 2 3 4 5 6 7) (9 7 5) simpleGrading (3 0.3 2));\n"
            "boundary ();\n"
            "defaultPatch { name walls; type wall; }\n"}}}
    );
}

} // End anonymous namespace


// The box cells' test (six plane coordinates) gives the clearance of the
// face-plane walk: on a graded box mesh (cells 0.05-0.4 long, coordinates
// not exact in binary), for 4000 points in and around random cells, the
// clearance equals min over the cell's faces of the distance behind the
// face plane, less the margin, to 1e-12 m, and both refuse the same
// points (away from the margin by 1e-12); a parallelepiped mesh (planar,
// convex, not axis-aligned) has no box cells
TEST(lazyTracking, boxCellsGiveTheFacePlanesClearance)
{
    const testCase tc(gradedBox());
    meshCase m(tc.dir());
    const Foam::polyMesh& mesh = m.mesh;
    const Foam::convexCells cells(mesh);
    ASSERT_EQ(cells.nBoxes(), mesh.nCells());
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(0, 1);
    std::uniform_int_distribution<int> pick(0, mesh.nCells() - 1);
    int accepted = 0;
    for (int k = 0; k < 4000; ++k)
    {
        const Foam::label celli = pick(gen);
        const Foam::boundBox bb(mesh.points(), mesh.cellPoints()[celli], false);
        const Foam::vector span = bb.span();
        const Foam::point x
        (
            bb.min().x() + span.x()*(1.2*u(gen) - 0.1),
            bb.min().y() + span.y()*(1.2*u(gen) - 0.1),
            bb.min().z() + span.z()*(1.2*u(gen) - 0.1)
        );
        double nearest = 1e300;
        for (const Foam::label facei : mesh.cells()[celli])
        {
            const Foam::vector S =
                mesh.faceOwner()[facei] == celli
              ? mesh.faceAreas()[facei] : -mesh.faceAreas()[facei];
            nearest = std::min
            (
                nearest,
                -emp::planeDistance
                (
                    Foam::toEigen(x),
                    Foam::toEigen(mesh.faceCentres()[facei]),
                    Foam::toEigen(S)
                )
            );
        }
        const double reference = nearest - cells.margin();
        const double clearance = cells.clearance(celli, x);
        // Per axis: the nearer of the two planes normal to it, from the
        // cell's own points; the smallest is the clearance, and the
        // point is inside where all three are positive
        Foam::scalar axes[3];
        ASSERT_TRUE(cells.boxClearances(celli, x, axes));
        double smallest = 1e300;
        for (int d = 0; d < 3; ++d)
        {
            const double axis =
                std::min(x[d] - bb.min()[d], bb.max()[d] - x[d])
              - cells.margin();
            EXPECT_NEAR(axes[d], axis, 1e-12) << "cell " << celli;
            smallest = std::min(smallest, double(axes[d]));
        }
        if (reference > 1e-12)
        {
            EXPECT_NEAR(clearance, reference, 1e-12) << "cell " << celli;
            EXPECT_NEAR(smallest, reference, 1e-12) << "cell " << celli;
            ++accepted;
        }
        else if (reference < -1e-12)
        {
            EXPECT_EQ(clearance, -1) << "cell " << celli;
            EXPECT_LE(smallest, 0) << "cell " << celli;
        }
    }
    EXPECT_GT(accepted, 1500) << "a weak test";
    EXPECT_LT(accepted, 3800) << "a weak test";

    const testCase sheared(parallelepiped());
    meshCase p(sheared.dir());
    const Foam::convexCells skewed(p.mesh);
    EXPECT_EQ(skewed.nConvex(), p.mesh.nCells());
    EXPECT_EQ(skewed.nBoxes(), 0);
    Foam::scalar axes[3] = {7, 7, 7};
    EXPECT_FALSE(skewed.boxClearances(0, p.mesh.cellCentres()[0], axes));
    EXPECT_EQ(axes[0], 7) << "set for a cell that is not a box";
}


namespace
{

//- Against OpenFOAM's tets: for n random points inside random cells of
//  the mesh (convex combinations of each cell's points, weights from
//  (0.02, 1), so inside its hull, the cell), convexCells::tetHolding
//  gives a face of the cell and a triangle of its fan whose tet holds the
//  point (barycentric coordinates at least -1e-12). The faces chosen are
//  counted by outward direction (the largest component of the area
//  vector, and its sign) and triangle, and from the neighbour's side
struct tetChoices
{
    std::map<std::pair<int, int>, int> chosen;
    int fromNeighbour = 0;
};

tetChoices checkTetHolding(const Foam::polyMesh& mesh, const int n)
{
    const Foam::convexCells cells(mesh);
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(0.02, 1);
    std::uniform_int_distribution<int> pick(0, mesh.nCells() - 1);
    tetChoices r;
    for (int k = 0; k < n; ++k)
    {
        const Foam::label celli = pick(gen);
        const Foam::labelList& cellPoints = mesh.cellPoints()[celli];
        Foam::point x = Foam::Zero;
        double sum = 0;
        for (const Foam::label pointi : cellPoints)
        {
            const double w = std::pow(u(gen), 4);
            x += w*mesh.points()[pointi];
            sum += w;
        }
        x /= sum;
        Foam::label facei = -1;
        Foam::label tetPti = -1;
        EXPECT_TRUE(cells.tetHolding(celli, x, facei, tetPti));
        if (facei < 0)
        {
            continue;
        }
        EXPECT_GE(mesh.cells()[celli].find(facei), 0) << "cell " << celli;
        EXPECT_GE(tetPti, 1);
        EXPECT_LE(tetPti, mesh.faces()[facei].size() - 2);
        const Foam::barycentric y =
            Foam::tetIndices(celli, facei, tetPti).tet(mesh)
           .pointToBarycentric(x);
        EXPECT_GE(Foam::cmptMin(y), -1e-12)
            << "cell " << celli << ": tet (" << facei << " " << tetPti
            << ") gives " << y.a() << " " << y.b() << " " << y.c() << " "
            << y.d();
        const bool own = mesh.faceOwner()[facei] == celli;
        const Foam::vector out =
            own ? mesh.faceAreas()[facei] : -mesh.faceAreas()[facei];
        int side = 0;
        for (int d = 1; d < 3; ++d)
        {
            side = std::abs(out[d]) > std::abs(out[side]) ? d : side;
        }
        ++r.chosen[{2*side + (out[side] > 0), tetPti}];
        r.fromNeighbour += !own;
    }
    return r;
}

} // End anonymous namespace


// The catch-up's tet without tracking (convexCells::tetHolding), against
// OpenFOAM's tets for 4000 points each (checkTetHolding): on a box mesh
// graded in every direction (the box planes' path) and on the sheared
// parallelepiped (the faces' planes' path); on both every face direction
// and both triangles of a face are chosen, often from the neighbour's
// side. A warped cell, on neither path, is refused
TEST(lazyTracking, tetHoldingHoldsThePoint)
{
    const testCase graded(gradedBox());
    meshCase m(graded.dir());
    ASSERT_EQ(Foam::convexCells(m.mesh).nBoxes(), m.mesh.nCells());
    const tetChoices box = checkTetHolding(m.mesh, 4000);
    EXPECT_EQ(box.chosen.size(), 12u) << "six directions, two triangles each";
    EXPECT_GT(box.fromNeighbour, 1000) << "a weak test";

    const testCase sheared(parallelepiped());
    meshCase p(sheared.dir());
    const Foam::convexCells skewed(p.mesh);
    ASSERT_EQ(skewed.nConvex(), p.mesh.nCells());
    ASSERT_EQ(skewed.nBoxes(), 0);
    const tetChoices planes = checkTetHolding(p.mesh, 4000);
    EXPECT_EQ(planes.chosen.size(), 12u)
        << "six directions, two triangles each";
    EXPECT_GT(planes.fromNeighbour, 1000) << "a weak test";

    const testCase warped(warpedBox());
    meshCase w(warped.dir());
    const Foam::convexCells some(w.mesh);
    const Foam::label corner = w.mesh.findCell(Foam::point(1.9, 0.9, 0.75));
    ASSERT_GE(corner, 0);
    ASSERT_FALSE(some.convex(corner));
    Foam::label facei = -7;
    Foam::label tetPti = -7;
    EXPECT_FALSE
    (
        some.tetHolding(corner, w.mesh.cellCentres()[corner], facei, tetPti)
    );
    EXPECT_EQ(facei, -7) << "set for a cell that is not planar and convex";
}


// A straight pipe's O-grid (straightPipe) is on the fast path: its faces
// are planar (each lies in a plane of constant x, or is a rectangle
// parallel to the axis) and its cells convex, though only the core's are
// axis-aligned boxes; the catch-up's tet holds the point there too
TEST(lazyTracking, aStraightPipesCellsAreOnTheFastPath)
{
    const testCase pipe(straightPipe());
    meshCase m(pipe.dir());
    ASSERT_EQ(m.mesh.nCells(), 8*8*20 + 4*8*6*20);
    const Foam::convexCells cells(m.mesh);
    std::cout << "    straight pipe: " << cells.nConvex() << " of "
        << m.mesh.nCells() << " cells planar and convex, " << cells.nBoxes()
        << " boxes\n";
    EXPECT_EQ(cells.nConvex(), m.mesh.nCells());
    EXPECT_EQ(cells.nBoxes(), 8*8*20) << "the core's cells";
    const tetChoices choices = checkTetHolding(m.mesh, 4000);
    EXPECT_GT(choices.fromNeighbour, 1000) << "a weak test";
}


// Two blocks, x in (0, 1) a box, x in (1, 2) with its corner (2 1 1) moved
// by (0.05 0.1 -0.15): blockMesh's trilinear map warps the faces of every
// cell of the second block. Every such cell is off the fast path (its
// points more than the tolerance in front of a face plane), the first
// block's cells stay on it, and the in-cell test still accepts no point
// that tracking leaves the cell for.
TEST(lazyTracking, warpedCellsAreTracked)
{
    const testCase tc(warpedBox());
    meshCase m(tc.dir());
    const Foam::convexCells cells(m.mesh);
    const Foam::label corner = m.mesh.findCell(Foam::point(1.9, 0.9, 0.75));
    const Foam::label far = m.mesh.findCell(Foam::point(0.1, 0.1, 0.1));
    ASSERT_GE(corner, 0);
    ASSERT_GE(far, 0);
    EXPECT_FALSE(cells.convex(corner));
    EXPECT_TRUE(cells.convex(far));
    EXPECT_EQ(cells.nConvex(), 18) << "the first block's cells";
    EXPECT_EQ(cells.nBoxes(), 18) << "the first block's cells";
    // Independent of the decision: a cell whose face points lie off the
    // face's own plane by more than the tolerance is never on the path
    Foam::label warped = 0;
    forAll(m.mesh.cells(), celli)
    {
        bool planar = true;
        for (const Foam::label facei : m.mesh.cells()[celli])
        {
            for (const Foam::label pointi : m.mesh.faces()[facei])
            {
                planar = planar && std::abs(emp::planeDistance
                (
                    Foam::toEigen(m.mesh.points()[pointi]),
                    Foam::toEigen(m.mesh.faceCentres()[facei]),
                    Foam::toEigen(m.mesh.faceAreas()[facei])
                )) < 1e-12;
            }
        }
        warped += !planar;
        EXPECT_TRUE(planar || !cells.convex(celli)) << "cell " << celli;
    }
    std::cout << "    warped box: " << cells.nConvex() << " of "
        << m.mesh.nCells() << " cells convex, " << warped << " warped\n";
    EXPECT_GT(warped, 0) << "a weak test";
    const pointCounts c = samplePoints(m.mesh, cells, 2000, 11);
    EXPECT_EQ(c.wrong, 0);
    EXPECT_EQ(c.missed, 0);
}


// Ballistic particles (100, |v_i| <= 0.4 m/s, dt 0.05 s: about one move in
// ten leaves its 0.2 m cell) for 200 steps between rebounding walls (e 0.8)
// and through re-insertion at x = 0 and 2: the lazy run and the run with
// every move tracked have, at every step, the same particles in the same
// cells with the same velocities and positions to 1e-12 m (round-off:
// each tracked move starts from the barycentric state there, from the
// Cartesian position here), the same re-insertions; most moves are lazy.
TEST(lazyTracking, ballisticSameAsAlwaysTracked)
{
    const comparison r = compareRuns
    (
        "lazyBallistic", "(0 0 0)",
        cloudProperties("ballistic", particles(100, 0.4, 3), patches),
        "10"
    );
    report("ballistic", r);
    EXPECT_TRUE(r.sameCounts);
    EXPECT_EQ(r.cellMismatches, 0);
    EXPECT_LT(r.dx, 1e-12);
    EXPECT_LT(r.dU, 1e-12);
    EXPECT_EQ(r.alwaysLazyMoves, 0);
    EXPECT_GT(r.lazyMoves, 100*200/2);
    EXPECT_GT(r.cellChanges, 100);
    EXPECT_GT(r.reversals, 50);
    EXPECT_GT(r.reinserted, 5);
}


// Particles gliding along a face plane: 2 mm below the plane y = 0.4 of
// their 0.2 m cells, at 0.1 m/s in x (5 mm a step, dt 0.05 s), for 100
// steps, through cells and the re-insertion at x = 2. Closer to a plane
// than a step, a single clearance (the nearest plane's) would ask the
// in-cell test at every move; the box cells' clearance per axis asks it
// only where the move's x component outgrows its bound along x, a few
// times per cell crossed (at most a third of the moves here). The lazy
// run still equals the always-tracked one as above.
TEST(lazyTracking, aMoveAlongANearFaceIsNotTested)
{
    std::ostringstream rows;
    for (int i = 0; i < 20; ++i)
    {
        rows<< "{ position (" << 0.05 + 0.0937*i << " 0.398 "
            << 0.45 + 0.005*i << "); U (0.1 0 0); }\n";
    }
    const comparison r = compareRuns
    (
        "lazyGliding", "(0 0 0)",
        cloudProperties("ballistic", rows.str(), patches), "5"
    );
    report("gliding", r);
    EXPECT_TRUE(r.sameCounts);
    EXPECT_EQ(r.cellMismatches, 0);
    EXPECT_LT(r.dx, 1e-12);
    EXPECT_GT(r.cellChanges, 20);
    EXPECT_GT(r.reinserted, 0);
    EXPECT_GT(r.lazyMoves, 20*100*9/10);
    EXPECT_LT(3*r.cellTests, 20*100);
    EXPECT_GT(r.cellTests, 0);
}


// Charged particles with drag in a flow of 0.1 m/s in x and a magnetic
// field along z (gyration radius v m/(Q B) ~ 0.1-0.4 m), cellPoint
// interpolation (the default: each step's particle is tracked to its
// position for its tet, the iterates are tracked probes) and the cell's
// value (no probes): lazy equals always-tracked as above; the phi-scheme
// converges to 1e-14, so the positions agree to 1e-11 m.
TEST(lazyTracking, dynamicSameAsAlwaysTracked)
{
    for (const std::string interpolation : {"cellPoint", "cell"})
    {
        const std::string cloud =
            cloudProperties
            (
                "dynamic", particles(40, 0.3, 5), patches,
                "radius 1e-3; density 5000; specificCharge 1; gamma 0;"
                " species 1;"
            )
          + "integration { phi 0.5; tolerance 1e-14; maxIterations 50; }\n"
            "forces { drag { law Stokes; } lorentz {} }\n"
            "magneticField { type uniform; value constant (0 0 2); }\n"
            "fluidVelocity { interpolation " + interpolation + "; }\n";
        const comparison r =
            compareRuns("lazyDynamic" + interpolation, "(0.1 0 0)", cloud, "5");
        report(interpolation, r);
        EXPECT_TRUE(r.sameCounts);
        EXPECT_EQ(r.cellMismatches, 0);
        EXPECT_LT(r.dx, 1e-11);
        EXPECT_LT(r.dU, 1e-11);
        EXPECT_GT(r.lazyMoves, 40*100/2);
        EXPECT_GT(r.cellChanges, 20);
        EXPECT_GT(r.reversals, 5);
    }
}


// A write while particles lag: the cloud written at t = 0.5 is read back
// as particles at the positions the continuous run continues from
// (emParticle::settle), so a restart from it equals the continuous run.
// Checked in process: after the write every particle of the continuous
// run is in sync, and a cloud read from the written time has the same
// positions, bit for bit, and the same cells.
TEST(lazyTracking, writeWhileLaggingReadsBackExactly)
{
    const std::string cloud =
        cloudProperties("ballistic", particles(50, 0.2, 9), patches);
    testCase tc("lazyWrite", boxFiles("(0 0 0)", cloud, "0.5"));
    std::map<Foam::label, particleState> written;
    {
        foamCase c(tc.dir());
        Foam::emParticleCloud cloudA(c.fluid);
        Foam::label lagging = 0;
        while (c.runTime.loop())
        {
            c.fluid.solve();
            cloudA.evolve();
            lagging = 0;
            for (const Foam::emParticle& p : cloudA)
            {
                lagging += p.lagging();
            }
            if (c.runTime.writeTime())
            {
                EXPECT_GT(lagging, 25) << "a weak test";
                c.runTime.write();
                for (const Foam::emParticle& p : cloudA)
                {
                    EXPECT_FALSE(p.lagging());
                    EXPECT_EQ(p.r(), p.position());
                }
            }
        }
        written = states(cloudA);
    }
    ASSERT_TRUE(Foam::isDir(tc.dir()/"0.5"/"lagrangian"/"emCloud"));
    writeFoamFile
    (
        tc.dir()/"system/controlDict", "dictionary",
        "application emParticleFoam; startFrom latestTime; startTime 0;\n"
        "stopAt endTime; endTime 1; deltaT 0.05;\n"
        "writeControl adjustableRunTime; writeInterval 1;\n"
        "writeFormat ascii; writePrecision 17; timeFormat general;\n"
        "timePrecision 10; runTimeModifiable false;\n"
    );
    foamCase c(tc.dir());
    Foam::emParticleCloud cloudB(c.fluid);
    const auto read(states(cloudB));
    ASSERT_EQ(read.size(), written.size());
    for (const auto& kv : written)
    {
        const particleState& r = read.at(kv.first);
        EXPECT_EQ(r.cell, kv.second.cell) << kv.first;
        EXPECT_EQ(r.x, kv.second.x) << kv.first;
        EXPECT_EQ(r.U, kv.second.U) << kv.first;
    }
}


// ************************************************************************* //
