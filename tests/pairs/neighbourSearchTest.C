/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Tests of neighbourSearch.H: the cell and Verlet pair lists against the
    direct all-pairs sum (Sec. 7.3, Remark 1), the rebuild policy and the
    layout of the list (partners before their particle in cell order),
    a listed mask (only the pairs with a listed particle), and windowed
    lists (setWindow, windowAround): every pair with a
    particle in the window's core found once, with the whole box's rij,
    in boxes periodic in 1, 2 and 3 directions with windows across the
    periodic faces; a window too long for its periodic direction falls
    back to the whole direction.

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
#include <iostream>
#include <map>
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


// A listed mask (a processor's anchors among its halo): the list holds
// exactly the pairs of the full list with a listed particle, visited in
// the full list's order (so the forces on listed particles are the same
// sums, bit for bit), in a box periodic in x with the listed particles in
// a slab across the periodic face; update()'s rebuild keeps the mask, a
// mask of another size than the positions throws.
TEST(neighbourSearch, listedMaskKeepsThePairsWithAListedParticle)
{
    const emp::Box box({0, 0, 0}, {20, 8, 8}, {{true, false, false}});
    Particles p(3000, box, 17);
    std::vector<char> listed(p.x.size());
    for (std::size_t i = 0; i < p.x.size(); ++i)
    {
        listed[i] = p.x[i][0] < 3 || p.x[i][0] > 17;
    }

    emp::NeighbourSearch all(box, 2.5, 0.3);
    emp::NeighbourSearch masked(box, 2.5, 0.3);
    all.build(p.x);
    masked.build(p.x, listed);

    const auto visited = [&](const emp::NeighbourSearch& s, const bool keep)
    {
        pairList pairs;
        s.forEachPair
        (
            p.x,
            [&](const int i, const int j, const Eigen::Vector3d&)
            {
                if (!keep || listed[i] || listed[j])
                {
                    pairs.push_back(std::make_pair(i, j));
                }
            }
        );
        return pairs;
    };
    const pairList expected = visited(all, true);
    EXPECT_EQ(visited(masked, false), expected);
    EXPECT_GT(expected.size(), 1000u);
    EXPECT_LT(2*masked.nPairs(), all.nPairs());

    // A displacement past skin/2 rebuilds, with the same mask
    p.x[0] += Eigen::Vector3d(0.2, 0, 0);
    EXPECT_TRUE(masked.update(p.x));
    all.build(p.x);
    EXPECT_EQ(visited(masked, false), visited(all, true));

    EXPECT_THROW
    (
        masked.build(p.x, std::vector<char>(p.x.size() - 1, 1)),
        std::invalid_argument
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


// Windows (setWindow, windowAround). The pairs of a search, keyed by the
// lower index, each with rij from that lower index's particle to the
// other; a pair listed twice fails
typedef std::map<std::pair<int, int>, Eigen::Vector3d> pairMap;

pairMap pairsWithSeparation
(
    const emp::NeighbourSearch& search,
    const vectorList& x
)
{
    pairMap pairs;
    search.forEachPair
    (
        x,
        [&](const int i, const int j, const Eigen::Vector3d& rij)
        {
            const bool inOrder = i < j;
            const auto key = std::make_pair(std::min(i, j), std::max(i, j));
            const bool fresh = pairs.emplace
            (
                key, inOrder ? Eigen::Vector3d(rij) : Eigen::Vector3d(-rij)
            ).second;
            EXPECT_TRUE(fresh) << "pair " << i << ' ' << j << " twice";
        }
    );
    return pairs;
}


//- The pairs of a search over window w (default: the whole box)
pairMap searchPairs
(
    const emp::Box& box,
    const double range,
    const double skin,
    const vectorList& x,
    const emp::SearchWindow& w = emp::SearchWindow()
)
{
    emp::NeighbourSearch search(box, range, skin);
    search.setWindow(w);
    search.build(x);
    return pairsWithSeparation(search, x);
}


//- Is x at least margin inside window w in its active directions? (The
//  test's own unwrapping: u - lower = (x - lower) mod L in a periodic
//  direction)
bool insideWindow
(
    const emp::Box& box,
    const emp::SearchWindow& w,
    const Eigen::Vector3d& x,
    const double margin
)
{
    for (int dir = 0; dir < 3; ++dir)
    {
        if (!w.active[dir])
        {
            continue;
        }
        double d = x[dir] - w.lower[dir];
        if (box.periodic(dir))
        {
            d = std::fmod(d, box.length()[dir]);
            d += d < 0 ? box.length()[dir] : 0;
        }
        if (d < margin || d > w.width[dir] - margin)
        {
            return false;
        }
    }
    return true;
}


//- Compare the search over window w with the whole-box one on positions
//  x: every pair of the windowed list is one of the whole box's with the
//  same rij (bit for bit) and listed once; every pair of the whole box
//  with a particle in the window's core (range + skin inside it) is in
//  the windowed list. Returns the number of core pairs
std::size_t expectCorePairs
(
    const emp::Box& box,
    const double range,
    const double skin,
    const vectorList& x,
    const emp::SearchWindow& w
)
{
    const pairMap all = searchPairs(box, range, skin, x);
    const pairMap found = searchPairs(box, range, skin, x, w);
    emp::NeighbourSearch windowed(box, range, skin);
    windowed.setWindow(w);

    for (const auto& pair : found)
    {
        const auto it = all.find(pair.first);
        EXPECT_TRUE(it != all.end()) << "pair " << pair.first.first << ' '
            << pair.first.second << " not closer than range";
        if (it != all.end())
        {
            EXPECT_EQ(it->second, pair.second);
        }
    }
    const emp::SearchWindow& used = windowed.window();
    std::size_t nCore = 0;
    for (const auto& pair : all)
    {
        if
        (
            insideWindow(box, used, x[pair.first.first], range + skin)
         || insideWindow(box, used, x[pair.first.second], range + skin)
        )
        {
            ++nCore;
            EXPECT_EQ(found.count(pair.first), 1u) << "core pair "
                << pair.first.first << ' ' << pair.first.second << " missed";
        }
    }
    return nCore;
}


//- Random positions in the box, every fifth shifted by a period in each
//  periodic direction (the caller need not wrap them)
vectorList randomPositions(const int n, const emp::Box& box, unsigned seed)
{
    vectorList x = Particles(n, box, seed).x;
    for (std::size_t i = 0; i < x.size(); i += 5)
    {
        for (int dir = 0; dir < 3; ++dir)
        {
            if (box.periodic(dir))
            {
                x[i][dir] += (i % 2 ? 1 : -1)*box.length()[dir];
            }
        }
    }
    return x;
}


// A window straddling the box's lower faces (and one at random) in a box
// periodic in 1, 2 and 3 directions, 2000 random particles, four seeds:
// the windowed list holds every pair with a particle in the window's
// core, once, with the whole-box rij, and has fewer cells
TEST(neighbourSearch, windowFindsTheCorePairs)
{
    const double range = 2.5, skin = 0.3, c = range + skin;
    const emp::Box boxes[] =
    {
        emp::Box({-3, 0, 1}, {17, 16, 13}, {{true, false, false}}),
        emp::Box({-3, 0, 1}, {17, 16, 13}, {{true, true, false}}),
        emp::Box({-3, 0, 1}, {17, 16, 13}, {{true, true, true}})
    };
    std::mt19937 gen(17);
    std::uniform_real_distribution<double> u(0, 1);
    for (const emp::Box& box : boxes)
    {
        for (const unsigned seed : {1u, 2u, 3u, 4u})
        {
            const vectorList x = randomPositions(2000, box, seed);
            for (const bool atFace : {true, false})
            {
                emp::SearchWindow w;
                for (int dir = 0; dir < 3; ++dir)
                {
                    const double L = box.length()[dir];
                    w.active[dir] = true;
                    w.width[dir] = atFace
                      ? std::min(11.0, L - c - 0.5)
                      : 2*c + 1 + (L - 3*c - 1)*u(gen);
                    w.lower[dir] = atFace
                      ? box.lower()[dir] - 4 : box.lower()[dir] + L*u(gen);
                    if (!box.periodic(dir))
                    {
                        w.lower[dir] = std::min
                        (
                            w.lower[dir], box.lower()[dir] + L - w.width[dir]
                        );
                    }
                }
                emp::NeighbourSearch windowed(box, range, skin);
                windowed.setWindow(w);
                for (int dir = 0; dir < 3; ++dir)
                {
                    EXPECT_TRUE(windowed.window().active[dir]);
                }
                windowed.build(x);
                emp::NeighbourSearch whole(box, range, skin);
                whole.build(x);
                EXPECT_LT(windowed.nBins(), whole.nBins());

                const std::size_t nCore =
                    expectCorePairs(box, range, skin, x, w);
                EXPECT_GT(nCore, 20u) << "seed " << seed;
                if (seed == 1)
                {
                    std::cout << "    periodic " << box.periodic(0)
                        << box.periodic(1) << box.periodic(2) << ", window "
                        << (atFace ? "at the faces" : "at random") << ": "
                        << nCore << " core pairs, " << windowed.nBins()
                        << " cells (whole box " << whole.nBins() << ")\n";
                }
            }
        }
    }
}


// A window longer than L - (range + skin) in a periodic direction falls
// back to the whole direction there (periodic cells again) and, with no
// other direction, to the whole box: the same pairs as the whole box
TEST(neighbourSearch, windowThatDoesNotFitFallsBack)
{
    const double range = 2.5, skin = 0.3, c = range + skin;
    const emp::Box box({0, 0, 0}, {20, 16, 12}, {{true, true, false}});
    const vectorList x = randomPositions(2000, box, 7);

    emp::SearchWindow w;
    w.active = {{true, true, false}};
    w.lower = Eigen::Vector3d(-4, 3, 0);
    w.width = Eigen::Vector3d(20 - c + 0.01, 16 - c, 0);
    emp::NeighbourSearch search(box, range, skin);
    search.setWindow(w);
    EXPECT_FALSE(search.window().active[0]);
    EXPECT_TRUE(search.window().active[1]);
    EXPECT_GT(expectCorePairs(box, range, skin, x, w), 500u);

    w.active = {{true, false, false}};
    search.setWindow(w);
    EXPECT_FALSE(search.window().any());
    search.build(x);
    emp::NeighbourSearch whole(box, range, skin);
    whole.build(x);
    EXPECT_EQ(search.nCells(), whole.nCells());
    EXPECT_TRUE(listedPairs(search, x) == listedPairs(whole, x));
}


// The points' interval around a periodic direction (what the pair halo
// gathers as a processor's anchor box): a layer on both sides of the
// periodic face x = 0 = 40 gets its short interval (upper beyond the
// box), not [0, 40]; points all round the period have none; a
// non-periodic direction gets the least and greatest coordinate
TEST(neighbourSearch, pointsIntervalIsShortAcrossPeriodicFaces)
{
    const emp::Box box({0, 0, 0}, {40, 30, 20}, {{true, true, false}});
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(0, 1);
    vectorList layer;
    for (int i = 0; i < 200; ++i)
    {
        // x in [38.5, 40) or [0, 1.5), y all round, z in [2, 7]
        const double t = 3*u(gen) - 1.5;
        layer.push_back
        (
            Eigen::Vector3d(t < 0 ? t + 40 : t, 30*u(gen), 2 + 5*u(gen))
        );
    }
    const emp::PointsInterval x = emp::pointsInterval(box, layer, 0, 1.1);
    ASSERT_TRUE(x.found);
    EXPECT_GT(x.lower, 38.5 - 1e-12);
    EXPECT_LT(x.upper, 41.5 + 1e-12);
    EXPECT_GT(x.upper - x.lower, 2.5);
    EXPECT_LT(x.upper - x.lower, 3 + 1e-12);
    // Each point lies in it, unwrapped by one period at most
    for (const Eigen::Vector3d& p : layer)
    {
        const double y = p.x() < x.lower ? p.x() + 40 : p.x();
        EXPECT_GE(y, x.lower);
        EXPECT_LE(y, x.upper);
    }
    EXPECT_FALSE(emp::pointsInterval(box, layer, 1, 1.1).found);
    const emp::PointsInterval z = emp::pointsInterval(box, layer, 2, 1.1);
    ASSERT_TRUE(z.found);
    double lo = 20, hi = 0;
    for (const Eigen::Vector3d& p : layer)
    {
        lo = std::min(lo, p.z());
        hi = std::max(hi, p.z());
    }
    EXPECT_EQ(z.lower, lo);
    EXPECT_EQ(z.upper, hi);
}


// windowAround: a cluster straddling the periodic x faces (x in
// [L - 3, L) and [0, 2), shifted by periods) gets the window of its short
// interval, 5 + 2 (range + skin) long, not the whole period; the pairs of
// the cluster are all found. A cluster spread over the whole period (y)
// gets no window there; one in a non-periodic direction (z) its bounding
// box grown, cut to the box
TEST(neighbourSearch, windowAroundUnwrapsAcrossPeriodicFaces)
{
    const double range = 1, skin = 0.1, c = range + skin;
    const emp::Box box({0, 0, 0}, {40, 30, 20}, {{true, true, false}});
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> u(0, 1);
    vectorList cluster;
    for (int i = 0; i < 400; ++i)
    {
        const double t = 5*u(gen) - 3;
        cluster.push_back
        (
            Eigen::Vector3d
            (
                t < 0 ? t + 40 : t + (i % 7 == 0 ? 40 : 0),
                30*u(gen),
                0.5 + 3*u(gen)
            )
        );
    }
    const emp::SearchWindow w = emp::windowAround(box, cluster, c);
    EXPECT_TRUE(w.active[0]);
    EXPECT_FALSE(w.active[1]);
    EXPECT_TRUE(w.active[2]);
    EXPECT_LT(w.width[0], 5 + 2*c + 1e-6);
    EXPECT_GT(w.width[0], 4.5 + 2*c);
    EXPECT_NEAR(w.lower[2], 0, 1e-6);
    EXPECT_LT(w.width[2], 3.5 + c + 1e-6);
    // Every point range + skin inside along x (z: cut to the box)
    emp::SearchWindow alongX = w;
    alongX.active[2] = false;
    for (const Eigen::Vector3d& p : cluster)
    {
        EXPECT_TRUE(insideWindow(box, alongX, p, c)) << p.transpose();
    }

    // The cluster among other particles: all the pairs of its particles
    vectorList x = randomPositions(6000, box, 3);
    const std::size_t nOthers = x.size();
    x.insert(x.end(), cluster.begin(), cluster.end());
    const pairMap all = searchPairs(box, range, skin, x);
    const pairMap found = searchPairs(box, range, skin, x, w);
    std::size_t nCluster = 0;
    for (const auto& pair : all)
    {
        if (std::size_t(pair.first.second) >= nOthers)
        {
            ++nCluster;
            const auto it = found.find(pair.first);
            ASSERT_TRUE(it != found.end());
            EXPECT_EQ(it->second, pair.second);
        }
    }
    emp::NeighbourSearch whole(box, range, skin), windowed(box, range, skin);
    windowed.setWindow(w);
    whole.build(x);
    windowed.build(x);
    std::cout << "    cluster across the x faces: window " << w.width[0]
        << " x (whole) x " << w.width[2] << ", " << nCluster << " pairs, "
        << windowed.nBins() << " cells (whole box " << whole.nBins() << ")\n";
    EXPECT_GT(nCluster, 1000u);
    EXPECT_LT(4*windowed.nBins(), whole.nBins());

    // No points: the whole box; points all over: no window either
    EXPECT_FALSE(emp::windowAround(box, vectorList(), c).any());
    EXPECT_FALSE(emp::windowAround(box, x, c).any());
}

} // End anonymous namespace

// ************************************************************************* //
