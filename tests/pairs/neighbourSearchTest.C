/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Tests of neighbourSearch.H: the cell and Verlet pair lists against the
    direct all-pairs sum (Sec. 7.3, Remark 1), the rebuild policy and the
    layout of the list (partners before their particle in cell order).

    Force tolerance. A particle's force is a sum of at most ~20 pair
    forces, added in another order by the list than by the direct loop:
    the two differ by at most ~20 eps S_i = 4.4e-15 S_i, S_i = sum_j |f_ij|
    the particle's sum of pair-force magnitudes. The tests demand
    |F_i(list) - F_i(direct)| <= 1e-12 S_i.

\*---------------------------------------------------------------------------*/

#include "neighbourSearch.H"
#include "pairForces.H"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

namespace
{

typedef std::vector<Eigen::Vector3d> vectorList;
typedef std::vector<std::pair<int, int>> pairList;

const double relTol = 1e-12;


//- Random particles: positions uniform in the box, radii in [0.5, 1],
//  velocities in [-1, 1]^3, near-field strengths in [-1, 1]
struct Particles
{
    vectorList x;
    vectorList v;
    std::vector<double> R;
    std::vector<double> s;

    Particles(const int n, const emp::Box& box, const unsigned seed)
    {
        std::mt19937 gen(seed);
        std::uniform_real_distribution<double> u(0, 1);
        for (int i = 0; i < n; ++i)
        {
            const Eigen::Vector3d t(u(gen), u(gen), u(gen));
            x.push_back(box.lower() + t.cwiseProduct(box.length()));
            v.push_back(Eigen::Vector3d(2*u(gen)-1, 2*u(gen)-1, 2*u(gen)-1));
            R.push_back(0.5 + 0.5*u(gen));
            s.push_back(2*u(gen) - 1);
        }
    }
};


//- Overlap contact, friction and near-field to 2.5: range 2.5
emp::PairForceCoeffs allOn()
{
    emp::PairForceCoeffs c;
    c.contactModel = emp::ContactModel::overlap;
    c.overlap = {50, 2};
    c.hertz = {100};
    c.withFriction = true;
    c.friction = {20, 0.3, 0.2, 1e-2};
    c.withNearField = true;
    c.nearField = {1e-3, 2, 2e-3, 4, 2.5};
    return c;
}


//- The pair force over the particles' arrays
emp::PairForceOver forceOf(const Particles& p, const emp::PairForceCoeffs& c)
{
    return {p.v, p.R, p.s, c};
}


//- Sorted pairs (lower index first) of the list
pairList listedPairs
(
    const emp::NeighbourSearch& search,
    const vectorList& x
)
{
    pairList pairs;
    search.forEachPair
    (
        x,
        [&](const int i, const int j, const Eigen::Vector3d&)
        {
            pairs.push_back(std::make_pair(std::min(i, j), std::max(i, j)));
        }
    );
    std::sort(pairs.begin(), pairs.end());
    return pairs;
}


//- What the direct loop gives: the pairs (sorted), the forces and each
//  particle's sum of pair-force magnitudes S_i
struct DirectSums
{
    pairList pairs;
    vectorList F;
    std::vector<double> S;

    DirectSums
    (
        const emp::Box& box,
        const double range,
        const Particles& p,
        const emp::PairForceOver& force
    )
    :
        F(p.x.size(), Eigen::Vector3d::Zero()),
        S(p.x.size(), 0)
    {
        emp::forEachPairDirect
        (
            box, range, p.x,
            [&](const int i, const int j, const Eigen::Vector3d& rij)
            {
                const Eigen::Vector3d f = force(i, j, rij);
                pairs.push_back(std::make_pair(i, j));
                F[i] += f;
                F[j] -= f;
                S[i] += f.norm();
                S[j] += f.norm();
            }
        );
    }
};


//- Check the list against the direct loop: the same pairs, each once,
//  and the same forces to relTol S_i, summing to zero
void compareWithDirect
(
    const emp::NeighbourSearch& search,
    const Particles& p,
    const DirectSums& direct,
    const emp::PairForceOver& force
)
{
    const pairList listed = listedPairs(search, p.x);
    ASSERT_EQ(listed.size(), direct.pairs.size());
    ASSERT_TRUE(listed == direct.pairs) << "pair sets differ";

    vectorList F(p.x.size(), Eigen::Vector3d::Zero());
    search.accumulatePairForces(p.x, force, F);

    Eigen::Vector3d total = Eigen::Vector3d::Zero();
    double totalScale = 0;
    for (std::size_t i = 0; i < F.size(); ++i)
    {
        ASSERT_LE((F[i] - direct.F[i]).norm(), relTol*direct.S[i])
            << "particle " << i;
        total += F[i];
        totalScale += direct.S[i];
    }
    EXPECT_LE(total.norm(), relTol*totalScale) << "momentum not conserved";
}


// 1e4 random, overlapping, polydisperse particles at volume fraction
// 0.2, contact + friction + near-field: the cell/Verlet list finds the
// very pairs of the all-pairs loop, each once, and the same forces (see
// the tolerance above), in a closed box, a fully periodic one and one
// periodic in x and z only.
TEST(neighbourSearch, equalsDirectSumInClosedPeriodicAndMixedBoxes)
{
    const emp::PairForceCoeffs c = allOn();
    const double range = emp::interactionRange(1, c);

    const emp::Box boxes[] =
    {
        emp::Box({0, 0, 0}, {46.1, 46.1, 46.1}, {{false, false, false}}),
        emp::Box({0, 0, 0}, {46.1, 46.1, 46.1}, {{true, true, true}}),
        emp::Box({-30, 0, 1}, {30, 40, 41.9}, {{true, false, true}})
    };

    for (const emp::Box& box : boxes)
    {
        const Particles p(10000, box, 1);
        const emp::PairForceOver force = forceOf(p, c);
        const DirectSums direct(box, range, p, force);
        emp::NeighbourSearch search(box, range, 0.3);
        search.build(p.x);
        EXPECT_GT(direct.pairs.size(), 10000u);
        compareWithDirect(search, p, direct, force);
    }
}


// accumulatePairForcesDirect is the direct loop adding +f to i and -f to
// j in the same order: bit for bit the sums above.
TEST(neighbourSearch, accumulatePairForcesDirectIsTheDirectSum)
{
    const emp::PairForceCoeffs c = allOn();
    const emp::Box box({0, 0, 0}, {30, 27, 24.2}, {{true, false, true}});
    const Particles p(2000, box, 6);
    const emp::PairForceOver force = forceOf(p, c);
    const DirectSums direct(box, 2.5, p, force);

    vectorList F(p.x.size(), Eigen::Vector3d::Zero());
    emp::accumulatePairForcesDirect(box, 2.5, p.x, force, F);
    EXPECT_EQ(F, direct.F);
}


// 2000 particles drift and jitter for 200 steps in a box periodic in x
// and y, open in z (they leave it through the top: edge cells), wrapped
// back into x and y as a solver would. update() rebuilds only when some
// particle moved more than skin/2, and the list stays equal to the direct
// loop at every step: no interacting pair is ever missed.
TEST(neighbourSearch, staysEqualDirectSumOverARun)
{
    const emp::PairForceCoeffs c = allOn();
    const emp::Box box({0, 0, 0}, {30, 27, 24.2}, {{true, true, false}});
    Particles p(2000, box, 2);
    emp::NeighbourSearch search(box, emp::interactionRange(1, c), 0.3);

    std::mt19937 gen(3);
    std::uniform_real_distribution<double> jitter(-0.01, 0.01);
    const Eigen::Vector3d drift(0.005, -0.003, 0.004);

    const int nSteps = 200;
    for (int step = 0; step < nSteps; ++step)
    {
        for (Eigen::Vector3d& x : p.x)
        {
            x += drift
              + Eigen::Vector3d(jitter(gen), jitter(gen), jitter(gen));
            for (int dir = 0; dir < 2; ++dir)
            {
                const double L = box.length()[dir];
                x[dir] -= L*std::floor(x[dir]/L);
            }
        }
        search.update(p.x);
        const emp::PairForceOver force = forceOf(p, c);
        compareWithDirect
        (
            search, p, DirectSums(box, search.range(), p, force), force
        );
        if (HasFatalFailure())
        {
            FAIL() << "at step " << step;
        }
    }
    EXPECT_GT(search.nBuilds(), 10);
    EXPECT_LT(search.nBuilds(), nSteps/4);
}


// Rebuild policy: a move of skin/2 (1 - 1e-9) keeps the list, one of
// skin/2 (1 + 1e-9) rebuilds it; so does a change in particle number.
// With refreshInterval = 3 and no motion the list is rebuilt at updates
// 1, 4 and 7 (the paper's fixed-interval refresh).
TEST(neighbourSearch, rebuildsOnDisplacementCountAndInterval)
{
    const emp::Box box({0, 0, 0}, {10, 10, 10}, {{false, false, false}});
    vectorList x{Eigen::Vector3d(5, 5, 5), {6, 5, 5}};
    const Eigen::Vector3d x0 = x[0];

    emp::NeighbourSearch search(box, 2, 0.4);
    EXPECT_TRUE(search.update(x));
    x[0] = x0 + Eigen::Vector3d(0, 0.2*(1 - 1e-9), 0);
    EXPECT_FALSE(search.update(x));
    x[0] = x0 + Eigen::Vector3d(0, 0.2*(1 + 1e-9), 0);
    EXPECT_TRUE(search.update(x));
    x.push_back(Eigen::Vector3d(1, 1, 1));
    EXPECT_TRUE(search.update(x));
    EXPECT_EQ(search.nBuilds(), 3);

    emp::NeighbourSearch refreshed(box, 2, 0.4, 3);
    std::vector<bool> rebuilt;
    for (int k = 0; k < 7; ++k)
    {
        rebuilt.push_back(refreshed.update(x));
    }
    EXPECT_EQ
    (
        rebuilt,
        std::vector<bool>({true, false, false, true, false, false, true})
    );
}


// A particle that crosses a periodic face and is wrapped to the other
// side has moved 0.02, not 9.98: no rebuild. Its partner across the face
// is found, at the minimum-image separation -0.2 (to 1e-14: rounding of
// coordinates of size 10).
TEST(neighbourSearch, periodicFaceIsSeamless)
{
    const emp::Box box({0, 0, 0}, {10, 10, 10}, {{true, false, false}});
    vectorList x{Eigen::Vector3d(0.1, 5, 5), {9.9, 5, 5}};
    emp::NeighbourSearch search(box, 1, 0.4);
    search.build(x);

    std::vector<double> separations;
    const auto record = [&](const int i, const int, const Eigen::Vector3d& r)
    {
        separations.push_back(i == 0 ? r.x() : -r.x());
    };
    search.forEachPair(x, record);
    ASSERT_EQ(separations.size(), 1u);
    EXPECT_NEAR(separations[0], -0.2, 1e-14);

    x[1].x() = 0.01;
    EXPECT_FALSE(search.update(x));

    const emp::Box closed({0, 0, 0}, {10, 10, 10}, {{false, false, false}});
    emp::NeighbourSearch apart(closed, 1, 0.4);
    apart.build(x = {Eigen::Vector3d(0.1, 5, 5), {9.9, 5, 5}});
    separations.clear();
    apart.forEachPair(x, record);
    EXPECT_TRUE(separations.empty());
}


// Data reordered into cell order (inCellOrder, then a rebuild) gives the
// same forces, permuted, to the tolerance above.
TEST(neighbourSearch, cellOrderGivesSameForces)
{
    const emp::PairForceCoeffs c = allOn();
    const emp::Box box({0, 0, 0}, {30, 27, 24.2}, {{true, true, true}});
    const double range = emp::interactionRange(1, c);
    const Particles p(2000, box, 4);
    emp::NeighbourSearch search(box, range, 0.3);
    search.build(p.x);

    vectorList F(p.x.size(), Eigen::Vector3d::Zero());
    search.accumulatePairForces(p.x, forceOf(p, c), F);
    const std::vector<double> S =
        search.inCellOrder(DirectSums(box, range, p, forceOf(p, c)).S);
    const vectorList expected = search.inCellOrder(F);

    Particles sorted(p);
    sorted.x = search.inCellOrder(p.x);
    sorted.v = search.inCellOrder(p.v);
    sorted.R = search.inCellOrder(p.R);
    sorted.s = search.inCellOrder(p.s);
    search.build(sorted.x);

    vectorList Fsorted(p.x.size(), Eigen::Vector3d::Zero());
    search.accumulatePairForces(sorted.x, forceOf(sorted, c), Fsorted);
    for (std::size_t a = 0; a < F.size(); ++a)
    {
        ASSERT_LE((Fsorted[a] - expected[a]).norm(), relTol*S[a]);
    }
}


// Data in cell order (inCellOrder, then a rebuild): the pairs come row by
// row in increasing i, each partner j before its particle (j < i), so an
// evaluation reads each particle's data first in its own row, in order.
TEST(neighbourSearch, partnersComeBeforeTheirParticleInCellOrder)
{
    const emp::PairForceCoeffs c = allOn();
    const emp::Box box({0, 0, 0}, {30, 27, 24.2}, {{true, false, true}});
    emp::NeighbourSearch search(box, emp::interactionRange(1, c), 0.3);
    const Particles p(2000, box, 7);
    search.build(p.x);
    const vectorList x = search.inCellOrder(p.x);
    search.build(x);

    int lastRow = -1;
    int outOfOrder = 0;
    int partnersAfter = 0;
    search.forEachPair
    (
        x,
        [&](const int i, const int j, const Eigen::Vector3d&)
        {
            outOfOrder += i < lastRow;
            partnersAfter += j >= i;
            lastRow = i;
        }
    );
    EXPECT_GT(lastRow, 0);
    EXPECT_EQ(outOfOrder, 0);
    EXPECT_EQ(partnersAfter, 0);
}


// Periodic directions of exactly 3 cells, where the neighbours of a cell
// wrap onto all other cells (and "before" in cell order is every one of
// them for the last cell): still the very pairs and forces of the direct
// loop, each pair once, also with a closed direction of one cell.
TEST(neighbourSearch, equalsDirectSumWithThreePeriodicCells)
{
    const emp::PairForceCoeffs c = allOn();
    const double range = emp::interactionRange(1, c);

    const emp::Box boxes[] =
    {
        emp::Box({0, 0, 0}, {8.5, 8.5, 8.5}, {{true, true, true}}),
        emp::Box({0, 0, 0}, {8.5, 2, 9}, {{true, false, true}})
    };

    for (const emp::Box& box : boxes)
    {
        const Particles p(400, box, 8);
        const emp::PairForceOver force = forceOf(p, c);
        const DirectSums direct(box, range, p, force);
        emp::NeighbourSearch search(box, range, 0.3);
        search.build(p.x);
        EXPECT_EQ(search.nCells()[0], 3);
        EXPECT_EQ(search.nCells()[2], 3);
        EXPECT_GT(direct.pairs.size(), 400u);
        compareWithDirect(search, p, direct, force);
    }
}


// 50 particles, 25 close pairs, in a box 1e4 ranges wide: the cells grow
// to keep about one per particle (not 1e12 of them) and the pairs are
// still those of the direct loop.
TEST(neighbourSearch, diluteBoxKeepsFewCells)
{
    const emp::Box box({0, 0, 0}, {1e4, 1e4, 1e4}, {{false, false, true}});
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(0, 1);
    vectorList x;
    for (int k = 0; k < 25; ++k)
    {
        const Eigen::Vector3d centre(1e4*u(gen), 1e4*u(gen), 1e4*u(gen));
        x.push_back(centre);
        x.push_back(centre + Eigen::Vector3d(0.5, 0.6, -0.4));
    }

    emp::NeighbourSearch search(box, 1, 0.1);
    search.build(x);
    const std::array<int, 3>& n = search.nCells();
    EXPECT_LE(n[0]*n[1]*n[2], 50);

    pairList direct;
    emp::forEachPairDirect
    (
        box, 1, x,
        [&](const int i, const int j, const Eigen::Vector3d&)
        {
            direct.push_back(std::make_pair(i, j));
        }
    );
    EXPECT_EQ(direct.size(), 25u);
    EXPECT_EQ(listedPairs(search, x), direct);
}


// Bad input fails loudly: a periodic direction shorter than
// 3 (range + skin), a negative skin, an empty box, a non-finite position,
// and using the list before any build or with data of the wrong size.
TEST(neighbourSearch, badInputThrows)
{
    const emp::Box box({0, 0, 0}, {10, 8, 10}, {{true, true, false}});
    EXPECT_THROW(emp::NeighbourSearch(box, 2.5, 0.2), std::invalid_argument);
    EXPECT_NO_THROW(emp::NeighbourSearch(box, 2.5, 0.1));
    EXPECT_THROW(emp::NeighbourSearch(box, 1, -0.1), std::invalid_argument);
    EXPECT_THROW
    (
        emp::Box({0, 0, 0}, {1, 0, 1}, {{false, false, false}}),
        std::invalid_argument
    );

    emp::NeighbourSearch search(box, 1, 0.1);
    vectorList x{Eigen::Vector3d(1, 1, 1), {2, 2, 2}};
    const auto ignore = [](int, int, const Eigen::Vector3d&) {};
    EXPECT_THROW(search.forEachPair(x, ignore), std::logic_error);

    x[1].y() = std::nan("");
    EXPECT_THROW(search.build(x), std::invalid_argument);
    x[1].y() = 2;
    search.build(x);
    x.push_back(Eigen::Vector3d(3, 3, 3));
    EXPECT_THROW(search.forEachPair(x, ignore), std::logic_error);
}

} // End anonymous namespace

// ************************************************************************* //
