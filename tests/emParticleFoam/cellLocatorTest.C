/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    cellLocator (the octree with the cells' boxes kept, used by
    emPlaceParticles and the particle lists) finds the cell
    polyMesh::findCell finds, for every point: 5,000 random points in and
    around a graded, sheared box (hexahedra with non-parallel faces, cells
    of different sizes), including points outside the mesh (-1 from both).

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include "cellLocator.H"
#include "Time.H"
#include <random>

using namespace emptest;

TEST(cellLocator, findsTheCellOfFindCell)
{
    testCase tc
    (
        "cellLocator",
        {{"system/blockMeshDict", {"dictionary", gradedShearedBlockMesh}}}
    );
    const meshCase m(tc.dir());
    const Foam::polyMesh& mesh = m.mesh;
    const Foam::cellLocator cells(mesh);

    std::mt19937 rng(7);
    std::uniform_real_distribution<double> x(-0.1, 2.5), y(-0.1, 1.1);
    std::uniform_real_distribution<double> z(-0.1, 1.3);
    int inside = 0, outside = 0;
    for (int i = 0; i < 5000; ++i)
    {
        const Foam::point p(x(rng), y(rng), z(rng));
        const Foam::label expected = mesh.findCell(p);
        ASSERT_EQ(cells.find(p), expected) << "at " << p;
        ++(expected >= 0 ? inside : outside);
    }
    EXPECT_GT(inside, 1000);
    EXPECT_GT(outside, 200);
}


// ************************************************************************* //
