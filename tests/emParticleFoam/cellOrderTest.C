/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    The cloud kept in cell order (cellOrder.H): a cloud injected in the
    reverse of cell order is sorted at its creation, stably (particles of
    one cell keep their order), with every particle's data unchanged; a
    reversed list is sorted again by keepInCellOrder, a sorted one is left
    alone.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include "emParticleCloud.H"
#include "cellOrder.H"
#include <map>
#include <sstream>
#include <vector>

using namespace emptest;

namespace
{

//- 30 particles listed from the last cells to the first, two to each of
//  15 cells (10 x 5 x 5 cells of 0.2 m); id = list index
std::string reversedParticles()
{
    std::ostringstream os;
    for (int k = 14; k >= 0; --k)
    {
        const double x = 0.1 + 0.2*(k % 10);
        const double y = 0.1 + 0.2*(k/10);
        for (int twin = 0; twin < 2; ++twin)
        {
            os  << "  { position (" << x - 0.05 + 0.1*twin << ' ' << y
                << " 0.5); U (" << 0.01*k << " 0 0); }\n";
        }
    }
    return os.str();
}

std::vector<const Foam::emParticle*> listOf(const Foam::emParticleCloud& c)
{
    std::vector<const Foam::emParticle*> list;
    for (const Foam::emParticle& p : c)
    {
        list.push_back(&p);
    }
    return list;
}

} // End anonymous namespace


TEST(cellOrder, cloudIsSortedStablyAtCreation)
{
    testCase tc
    (
        "cellOrderCreate",
        {{"constant/emCloudProperties", {"dictionary", cloudProperties
            ("ballistic", reversedParticles())}}}
    );
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);
    ASSERT_EQ(cloud.size(), 30);
    EXPECT_EQ(Foam::cellOrderDescents(cloud), 0);

    // Each particle as it was listed (id = index in the list): the twin
    // listed first (smaller x) comes first within its cell
    Foam::label previousCell = -1, previousId = -1;
    std::map<Foam::label, int> seen;
    for (const Foam::emParticle& p : cloud)
    {
        const int id = p.id();
        ++seen[id];
        const int k = 14 - id/2;
        const int twin = id % 2;
        EXPECT_NEAR(p.r().x(), 0.05 + 0.2*(k % 10) + 0.1*twin, 1e-12);
        EXPECT_NEAR(p.r().y(), 0.1 + 0.2*(k/10), 1e-12);
        EXPECT_DOUBLE_EQ(p.U().x(), 0.01*k);
        EXPECT_EQ(p.cell(), c.mesh.findCell(p.r()));
        if (p.cell() == previousCell)
        {
            EXPECT_LT(previousId, id) << "not stable within cell " << p.cell();
        }
        previousCell = p.cell();
        previousId = id;
    }
    EXPECT_EQ(seen.size(), 30u);
}


TEST(cellOrder, keepInCellOrderSortsOnlyADisorderedList)
{
    testCase tc
    (
        "cellOrderKeep",
        {{"constant/emCloudProperties", {"dictionary", cloudProperties
            ("ballistic", reversedParticles())}}}
    );
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);

    // Sorted: left alone, the very same particles
    const std::vector<const Foam::emParticle*> sorted(listOf(cloud));
    EXPECT_FALSE(Foam::keepInCellOrder(cloud));
    EXPECT_EQ(listOf(cloud), sorted);

    // Reversed by re-linking: 29 of 29 neighbours descend or tie
    std::vector<Foam::emParticle*> reversed;
    for (Foam::emParticle& p : cloud)
    {
        reversed.insert(reversed.begin(), &p);
    }
    for (Foam::emParticle* p : reversed)
    {
        cloud.remove(p);
    }
    for (Foam::emParticle* p : reversed)
    {
        cloud.addParticle(p);
    }
    EXPECT_GT(4*Foam::cellOrderDescents(cloud), cloud.size());
    std::vector<int> idsBefore;
    for (const Foam::emParticle& p : cloud)
    {
        idsBefore.push_back(p.id());
    }
    EXPECT_TRUE(Foam::keepInCellOrder(cloud));
    EXPECT_EQ(Foam::cellOrderDescents(cloud), 0);
    ASSERT_EQ(cloud.size(), 30);

    // Stable from the reversed list: within a cell the twins now come in
    // the reverse of their ids
    std::vector<int> ids;
    for (const Foam::emParticle& p : cloud)
    {
        ids.push_back(p.id());
    }
    for (std::size_t i = 0; i < ids.size(); i += 2)
    {
        EXPECT_EQ(ids[i], ids[i + 1] + 1) << "at " << i;
    }
}


// ************************************************************************* //
