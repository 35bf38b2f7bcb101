/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Tests of kernels/wallContact.H: the nearest point of a triangle and a
    polygon, one contact per contact plane (coplanar faces, convex and
    concave edges), the laws' wall forms against the pair laws' limits,
    and the bin grid of wall faces against a brute-force search.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "wallContact.H"

#include <random>
#include <set>
#include <vector>

namespace
{

typedef Eigen::Vector3d V;

//- The unit square [x0, x0 + 1] x [y0, y0 + 1] at z = 0, normal +z
std::vector<V> square(const double x0, const double y0)
{
    return {V(x0, y0, 0), V(x0 + 1, y0, 0), V(x0 + 1, y0 + 1, 0), V(x0, y0 + 1, 0)};
}

std::vector<emp::WallSite> sitesOf
(
    const V& x,
    const double R,
    const std::vector<std::vector<V>>& faces
)
{
    std::vector<emp::WallCandidate> near;
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
        near.push_back({emp::nearestPointOnFace(x, faces[f]), int(f)});
    }
    return emp::wallSites(x, R, near);
}

} // End anonymous namespace


// The nearest point of a triangle in each of its seven regions (inside,
// beyond each edge, beyond each vertex), exact for these binary values.
TEST(wallContact, nearestPointOnTriangleRegions)
{
    const V a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    EXPECT_EQ(emp::nearestPointOnTriangle(V(0.25, 0.25, 1), a, b, c), V(0.25, 0.25, 0));
    EXPECT_EQ(emp::nearestPointOnTriangle(V(-1, -1, 1), a, b, c), a);
    EXPECT_EQ(emp::nearestPointOnTriangle(V(2, -1, 1), a, b, c), b);
    EXPECT_EQ(emp::nearestPointOnTriangle(V(-1, 2, 1), a, b, c), c);
    EXPECT_EQ(emp::nearestPointOnTriangle(V(0.5, -1, 1), a, b, c), V(0.5, 0, 0));
    EXPECT_EQ(emp::nearestPointOnTriangle(V(-1, 0.5, 1), a, b, c), V(0, 0.5, 0));
    EXPECT_EQ(emp::nearestPointOnTriangle(V(1, 1, 1), a, b, c), V(0.5, 0.5, 0));
}


// A square face: above it the projection, beside it the nearest point of
// its boundary (edge or corner), to 1e-15.
TEST(wallContact, nearestPointOnSquare)
{
    const std::vector<V> f(square(0, 0));
    EXPECT_LT((emp::nearestPointOnFace(V(0.3, 0.7, 2), f) - V(0.3, 0.7, 0)).norm(), 1e-15);
    EXPECT_LT((emp::nearestPointOnFace(V(1.5, 0.4, 2), f) - V(1, 0.4, 0)).norm(), 1e-15);
    EXPECT_LT((emp::nearestPointOnFace(V(-1, -2, 2), f) - V(0, 0, 0)).norm(), 1e-15);
}


// A sphere over the shared corner of four coplanar faces, and over the
// shared edge of two, touches the plane once: one site, the overlap
// R - d, the normal -z. Four sites would be four times the force.
TEST(wallContact, coplanarFacesGiveOneContact)
{
    const std::vector<std::vector<V>> floor
    {
        square(-1, -1), square(0, -1), square(-1, 0), square(0, 0)
    };
    const double R = 0.1;
    for (const V& x : {V(0, 0, 0.09), V(0.5, 0, 0.09), V(0.03, 0.02, 0.09)})
    {
        const std::vector<emp::WallSite> s = sitesOf(x, R, floor);
        ASSERT_EQ(s.size(), 1u) << x.transpose();
        EXPECT_NEAR(s[0].overlap, 0.01, 1e-15);
        EXPECT_LT((s[0].n - V(0, 0, -1)).norm(), 1e-15);
    }
}


// A concave edge (floor z = 0 and wall y = 0, the domain y, z > 0): a
// sphere touching both has two contacts, one per wall; at a concave
// corner of three walls, three.
TEST(wallContact, concaveEdgeAndCornerGiveOneContactPerWall)
{
    const std::vector<V> floor{V(0, 0, 0), V(1, 0, 0), V(1, 1, 0), V(0, 1, 0)};
    const std::vector<V> side{V(0, 0, 0), V(0, 0, 1), V(1, 0, 1), V(1, 0, 0)};
    const std::vector<V> end{V(0, 0, 0), V(0, 1, 0), V(0, 1, 1), V(0, 0, 1)};
    const double R = 0.1;
    const std::vector<emp::WallSite> two =
        sitesOf(V(0.5, 0.09, 0.08), R, {floor, side});
    ASSERT_EQ(two.size(), 2u);
    EXPECT_NEAR(two[0].overlap, 0.02, 1e-15);     // the floor, nearer
    EXPECT_NEAR(two[1].overlap, 0.01, 1e-15);
    const std::vector<emp::WallSite> three =
        sitesOf(V(0.09, 0.09, 0.09), R, {floor, side, end});
    EXPECT_EQ(three.size(), 3u);
}


// A convex edge (a step: the top z = 0 for x < 0 and its side x = 0 for
// z < 0, the domain above and beside it): a sphere over the edge touches
// it at one point, one contact with the normal from the centre to the
// edge, however many faces hold the point.
TEST(wallContact, convexEdgeGivesOneContact)
{
    const std::vector<V> top{V(-1, 0, 0), V(0, 0, 0), V(0, 1, 0), V(-1, 1, 0)};
    const std::vector<V> side{V(0, 0, 0), V(0, 0, -1), V(0, 1, -1), V(0, 1, 0)};
    const double R = 0.1;
    const V x(0.06, 0.5, 0.06);
    const std::vector<emp::WallSite> s = sitesOf(x, R, {top, side});
    ASSERT_EQ(s.size(), 1u);
    EXPECT_NEAR(s[0].d, std::sqrt(2.0)*0.06, 1e-15);
    EXPECT_LT((s[0].point - V(0, 0.5, 0)).norm(), 1e-15);
}


// The wall forms against the pair laws: the overlap law is the pair law
// with the sphere's mirror image (exactly), Hertz the limit of a partner
// of radius Rj -> infinity (R* -> R; relative difference R/Rj), the
// spring-dashpot the limit of a partner of mass mj -> infinity (m_eff ->
// m, the damping's relative difference m/(2 mj)).
TEST(wallContact, wallLawsAreThePairLawsLimits)
{
    const double R = 0.05, m = 0.5, d = 0.049;
    const emp::WallSite s{V(0, 0, 0), V(0, 0, -1), d, R - d, 0};

    const emp::OverlapContactCoeffs overlap{1e4, 2};
    EXPECT_EQ(emp::overlapWallForce(s, R, overlap), emp::overlapContactForce(2*d, R, R, overlap));
    EXPECT_NEAR
    (
        emp::overlapWallForce(s, R, overlap),
        1e4*std::pow((R - d)/R, 2)*M_PI*(R*R - d*d), 1e-12
    );

    const emp::HertzContactCoeffs hertz{1e7};
    const double Rj = 1e6*R;
    const double pairHertz = emp::hertzNormalForce(R - d, emp::effectiveRadius(R, Rj), hertz);
    EXPECT_NEAR(emp::hertzWallForce(s, R, hertz)/pairHertz - 1, 0, 1e-6);

    const emp::SpringDashpotCoeffs sd{1e4, 0.7};
    const V v(0.1, 0, -0.2);          // approaching at 0.2 m/s
    const double mj = 1e8*m;
    const double pairSd = emp::springDashpotNormalForce
    (
        V(0, 0, -(R + d)), -v, R + d, V(0, 0, -1), R, R, m, mj, sd
    );
    EXPECT_NEAR(emp::springDashpotWallForce(s, v, m, sd)/pairSd - 1, 0, 1e-8);
}


// The bin grid lists, in the bin of any point, every face within reach
// of it: 200 random points against a brute-force distance search over
// 100 random small triangles (none missed).
TEST(wallContact, binsListEveryFaceWithinReach)
{
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(0, 1);
    const double reach = 0.05;
    emp::WallFaceBins bins(V(0, 0, 0), V(2, 1, 1), reach, 500);
    std::vector<std::vector<V>> faces;
    for (int f = 0; f < 100; ++f)
    {
        const V c(2*u(gen), u(gen), u(gen));
        faces.push_back
        ({
            c, c + V(0.1*u(gen), 0.05*u(gen), 0), c + V(0, 0.1*u(gen), 0.1*u(gen))
        });
        V lo = faces.back()[0], hi = lo;
        for (const V& p : faces.back())
        {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
        bins.insert(f, lo, hi);
    }
    int nNear = 0;
    for (int k = 0; k < 200; ++k)
    {
        const V x(2*u(gen), u(gen), u(gen));
        const std::vector<int>& listed = bins.faces(x);
        const std::set<int> inBin(listed.begin(), listed.end());
        for (int f = 0; f < 100; ++f)
        {
            if ((emp::nearestPointOnFace(x, faces[f]) - x).norm() < reach)
            {
                ++nNear;
                EXPECT_TRUE(inBin.count(f)) << "face " << f << " at " << x.transpose();
            }
        }
    }
    EXPECT_GT(nNear, 5) << "too few faces within reach: a weak test";
}


// ************************************************************************* //
