/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Tests of randomPacking.H: random sequential addition of non-overlapping
    spheres, checked pair by pair against the all-pairs distances (minimum
    image across periodic faces), for reproducibility, for the radius
    distributions against their analytic means, for the box and predicate
    constraints, and for the error when the packing cannot be reached.

\*---------------------------------------------------------------------------*/

#include "randomPacking.H"

#include <gtest/gtest.h>
#include <cmath>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{

const double sphere1 = 4.0/3.0*M_PI;

//- Number of spheres of radius R filling fraction phi of box
int countFor(const double phi, const emp::Box& box, const double R)
{
    return static_cast<int>(phi*box.length().prod()/(sphere1*R*R*R));
}


//- Smallest surface gap |x_i - x_j| - R_i - R_j over all pairs, by
//  minimum image: the O(N^2) reference
double smallestGap(const emp::Box& box, const emp::Packing& p)
{
    double gap = INFINITY;
    for (std::size_t i = 0; i < p.x.size(); ++i)
    {
        for (std::size_t j = i + 1; j < p.x.size(); ++j)
        {
            const double d = box.separation(p.x[i], p.x[j]).norm();
            gap = std::min(gap, d - p.R[i] - p.R[j]);
        }
    }
    return gap;
}


//- Whether every centre lies in the box, at least R from the faces of
//  the non-periodic directions
void expectInsideBox(const emp::Box& box, const emp::Packing& p)
{
    for (std::size_t i = 0; i < p.x.size(); ++i)
    {
        for (int dir = 0; dir < 3; ++dir)
        {
            const double lo = box.lower()[dir];
            const double hi = lo + box.length()[dir];
            const double R = box.periodic(dir) ? 0 : p.R[i];
            EXPECT_GE(p.x[i][dir], lo + R) << "particle " << i;
            if (box.periodic(dir))
            {
                EXPECT_LT(p.x[i][dir], hi) << "particle " << i;
            }
            else
            {
                EXPECT_LE(p.x[i][dir], hi - R) << "particle " << i;
            }
        }
    }
}


//- Mean and standard deviation of the normal(mu, sd) truncated to [a, b]
//  by Simpson's rule on 2000 intervals (error ~ 1e-13 here): a second
//  implementation of RadiusDistribution::mean()
void truncatedNormalMoments
(
    const double mu,
    const double sd,
    const double a,
    const double b,
    double& mean,
    double& sdev
)
{
    const int n = 2000;
    const double h = (b - a)/n;
    double m0 = 0, m1 = 0, m2 = 0;
    for (int k = 0; k <= n; ++k)
    {
        const double r = a + k*h;
        const double w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
        const double f = w*std::exp(-0.5*std::pow((r - mu)/sd, 2));
        m0 += f;
        m1 += f*r;
        m2 += f*r*r;
    }
    mean = m1/m0;
    sdev = std::sqrt(m2/m0 - mean*mean);
}


//- The number captured by the first group of pattern in text
double captured(const std::string& text, const std::string& pattern)
{
    std::smatch m;
    if (!std::regex_search(text, m, std::regex(pattern)))
    {
        ADD_FAILURE() << "no '" << pattern << "' in: " << text;
        return NAN;
    }
    return std::stod(m[1]);
}


// The uniforms are the standard's mt19937_64 output, top 53 bits times
// 2^-53, on every platform: the standard fixes the 10000th output of a
// default-seeded (5489) generator, 9981545732273789042, and the first is
// 14514284786278117030.
TEST(randomPacking, uniformsComeFromTheStandardRawOutput)
{
    std::mt19937_64 gen(5489);
    EXPECT_EQ
    (
        emp::uniform01(gen),
        (14514284786278117030ULL >> 11)*std::ldexp(1.0, -53)
    );
    gen.discard(9998);
    EXPECT_EQ(gen(), 9981545732273789042ULL);

    std::mt19937_64 top(1);
    for (int k = 0; k < 1000; ++k)
    {
        const double u = emp::uniform01(top);
        ASSERT_GE(u, 0);
        ASSERT_LT(u, 1);
    }
}


// Equal spheres at volume fraction 0.3 (close to jamming, 0.38) in a
// closed box: no two overlap (all-pairs check), every sphere lies inside
// the box, and all 572 requested are placed at the requested fraction.
TEST(randomPacking, equalSpheresDoNotOverlapInClosedBox)
{
    const emp::Box box({0, 0, 0}, {20, 20, 20}, {{false, false, false}});
    const int n = countFor(0.3, box, 1);
    const emp::Packing p = emp::randomPacking
    (
        box, n, emp::RadiusDistribution::constant(1), emp::PackingControls(7)
    );

    ASSERT_EQ(int(p.x.size()), n);
    EXPECT_GE(smallestGap(box, p), 0);
    expectInsideBox(box, p);
    EXPECT_NEAR(p.volumeFraction, n*sphere1/8000, 1e-12);
    EXPECT_EQ(p.volumeFraction, p.requestedFraction);
    EXPECT_GE(p.attempts, n);
}


// Polydisperse spheres with a minimum gap of 0.1 in a fully periodic box
// and in one periodic in x only: every pair keeps the gap by minimum
// image, and dozens of pairs are near contact only across a periodic face
// (their plain distance exceeds 10), so the check sees those faces.
TEST(randomPacking, gapIsKeptAcrossPeriodicFaces)
{
    const double gap = 0.1;
    const emp::Box boxes[] =
    {
        emp::Box({-10, 0, 5}, {10, 20, 25}, {{true, true, true}}),
        emp::Box({0, 0, 0}, {20, 20, 20}, {{true, false, false}})
    };
    for (const emp::Box& box : boxes)
    {
        emp::PackingControls controls(11);
        controls.minGap = gap;
        const emp::Packing p = emp::randomPacking
        (
            box, 1000, emp::RadiusDistribution::uniform(0.5, 1), controls
        );
        ASSERT_EQ(p.x.size(), 1000u);
        EXPECT_GE(smallestGap(box, p), gap);
        expectInsideBox(box, p);

        int acrossFaces = 0;
        for (std::size_t i = 0; i < p.x.size(); ++i)
        {
            for (std::size_t j = i + 1; j < p.x.size(); ++j)
            {
                const double d = box.separation(p.x[i], p.x[j]).norm();
                const double plain = (p.x[j] - p.x[i]).norm();
                acrossFaces += d < p.R[i] + p.R[j] + 0.5 && plain > 10;
            }
        }
        EXPECT_GT(acrossFaces, 20);
    }
}


// The same seed gives the very same packing, bit for bit; another seed
// gives another.
TEST(randomPacking, seedMakesThePackingReproducible)
{
    const emp::Box box({0, 0, 0}, {10, 10, 10}, {{false, true, false}});
    const emp::RadiusDistribution radius =
        emp::RadiusDistribution::normal(0.5, 0.1, 0.3, 0.7);
    const emp::PackingControls seedA(2026), seedB(2027);

    const emp::Packing a1 = emp::randomPacking(box, 300, radius, seedA);
    const emp::Packing a2 = emp::randomPacking(box, 300, radius, seedA);
    const emp::Packing b = emp::randomPacking(box, 300, radius, seedB);

    EXPECT_TRUE(a1.x == a2.x);
    EXPECT_TRUE(a1.R == a2.R);
    EXPECT_EQ(a1.attempts, a2.attempts);
    EXPECT_FALSE(a1.x == b.x);
    EXPECT_FALSE(a1.R == b.R);
}


// 4000 radii, dilute (volume fraction 0.02): all lie in [Rmin, Rmax], are
// placed largest first, and their mean is within 5 standard errors
// (sd/sqrt(4000)) of the distribution's: (Rmin + Rmax)/2 for the uniform,
// the Simpson-rule mean for the normal(1.5, 0.3) truncated to [1.2, 2.5]
// (which RadiusDistribution::mean() matches to 1e-10).
TEST(randomPacking, radiiFollowTheirDistribution)
{
    const int n = 4000;
    double normalMean, normalSd;
    truncatedNormalMoments(1.5, 0.3, 1.2, 2.5, normalMean, normalSd);

    struct Case
    {
        emp::RadiusDistribution radius;
        double mean;
        double sd;
    };
    const Case cases[] =
    {
        {emp::RadiusDistribution::uniform(1, 2), 1.5, 1/std::sqrt(12.0)},
        {
            emp::RadiusDistribution::normal(1.5, 0.3, 1.2, 2.5),
            normalMean,
            normalSd
        }
    };
    EXPECT_NEAR(cases[1].radius.mean(), normalMean, 1e-10);

    for (const Case& c : cases)
    {
        const double L = std::cbrt(n*sphere1*std::pow(2.5, 3)/0.02);
        const emp::Box box({0, 0, 0}, {L, L, L}, {{false, false, false}});
        const emp::Packing p =
            emp::randomPacking(box, n, c.radius, emp::PackingControls(3));
        ASSERT_EQ(int(p.R.size()), n);

        double sum = 0;
        for (int i = 0; i < n; ++i)
        {
            ASSERT_GE(p.R[i], c.radius.Rmin());
            ASSERT_LE(p.R[i], c.radius.Rmax());
            if (i > 0)
            {
                ASSERT_LE(p.R[i], p.R[i - 1]) << "not largest first";
            }
            sum += p.R[i];
        }
        EXPECT_NEAR(sum/n, c.mean, 5*c.sd/std::sqrt(double(n)));
        EXPECT_GE(smallestGap(box, p), 0);
    }
}


// Equal spheres at volume fraction 0.5, beyond the RSA jamming limit
// (0.3841): the packing stops below it and the error names the
// particles placed of those requested, the fractions requested and
// reached, and the limit.
TEST(randomPacking, unreachablePackingThrowsNamingTheNumbers)
{
    const emp::Box box({0, 0, 0}, {10, 10, 10}, {{false, false, false}});
    const double R = 0.5;
    const int n = countFor(0.5, box, R);
    emp::PackingControls controls(5);
    controls.maxAttempts = 2000;

    try
    {
        emp::randomPacking
        (
            box, n, emp::RadiusDistribution::constant(R), controls
        );
        FAIL() << "no exception";
    }
    catch (const std::runtime_error& e)
    {
        const std::string msg = e.what();
        const double placed = captured
        (
            msg, "placed ([0-9]+) of " + std::to_string(n) + " requested"
        );
        const double requested = captured(msg, "requested ([0-9.e+-]+),");
        const double reached = captured(msg, "reached ([0-9.e+-]+);");

        EXPECT_LT(placed, n);
        EXPECT_NEAR(requested, n*sphere1*R*R*R/1000, 1e-5);
        EXPECT_NEAR(reached, placed*sphere1*R*R*R/1000, 1e-5);
        EXPECT_GT(reached, 0.25);
        EXPECT_LT(reached, emp::rsaJammingLimit);
        EXPECT_NE(msg.find("jams near 0.3841"), std::string::npos) << msg;
        EXPECT_NE(msg.find("2000 consecutive trials"), std::string::npos);
    }
}


// A predicate keeping a ball of radius 6 in a 20^3 box: every centre lies
// in the ball; a predicate refusing everything places none and says so.
TEST(randomPacking, predicateIsHonoured)
{
    const emp::Box box({0, 0, 0}, {20, 20, 20}, {{false, false, false}});
    const Eigen::Vector3d c(10, 10, 10);
    long calls = 0;
    const emp::Packing p = emp::randomPacking
    (
        box, 100, emp::RadiusDistribution::constant(0.5),
        emp::PackingControls(1),
        [&](const Eigen::Vector3d& x) { ++calls; return (x - c).norm() < 6; }
    );
    ASSERT_EQ(p.x.size(), 100u);
    for (const Eigen::Vector3d& x : p.x)
    {
        EXPECT_LT((x - c).norm(), 6);
    }
    EXPECT_GT(calls, 100);
    EXPECT_GE(smallestGap(box, p), 0);

    emp::PackingControls controls(1);
    controls.maxAttempts = 50;
    try
    {
        emp::randomPacking
        (
            box, 10, emp::RadiusDistribution::constant(0.5), controls,
            [](const Eigen::Vector3d&) { return false; }
        );
        FAIL() << "no exception";
    }
    catch (const std::runtime_error& e)
    {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("placed 0 of 10"), std::string::npos) << msg;
        EXPECT_NE(msg.find("50 rejected by accept"), std::string::npos)
            << msg;
    }
}


// The batched packing (emPlaceParticles in parallel) is the sequential
// one to the bit: centres, radii, trial count, with a predicate that
// refuses often (a sphere in the box, polydisperse radii, a periodic
// direction) and batches from 1 (every refusal undoes nothing) to more
// than the whole packing; an unreachable packing fails with the same
// message. Fails if an undone trial leaves a particle in the cell list,
// or the sequence resumes from the wrong random state or attempt.
TEST(randomPacking, batchedPackingIsTheSequentialOne)
{
    const emp::Box box({0, 0, 0}, {12, 12, 12}, {{true, false, false}});
    const Eigen::Vector3d c(6, 6, 6);
    const auto inside = [&](const Eigen::Vector3d& x)
    {
        return (x - c).norm() < 5.5;
    };
    const auto insideAll = [&](const std::vector<Eigen::Vector3d>& xs)
    {
        std::vector<bool> kept;
        for (const Eigen::Vector3d& x : xs)
        {
            kept.push_back(inside(x));
        }
        return kept;
    };
    const emp::RadiusDistribution radius =
        emp::RadiusDistribution::uniform(0.3, 0.6);
    const emp::Packing serial = emp::randomPacking
    (
        box, 300, radius, emp::PackingControls(3), inside
    );
    ASSERT_EQ(serial.x.size(), 300u);
    ASSERT_GT(serial.attempts, 400);  // many trials refused or too close
    for (const std::size_t batch : {1, 7, 64, 1000})
    {
        const emp::Packing p = emp::randomPackingInBatches
        (
            box, 300, radius, emp::PackingControls(3), insideAll, batch
        );
        ASSERT_EQ(p.x.size(), serial.x.size()) << "batch " << batch;
        EXPECT_EQ(p.attempts, serial.attempts) << "batch " << batch;
        EXPECT_EQ(p.volumeFraction, serial.volumeFraction);
        for (std::size_t i = 0; i < p.x.size(); ++i)
        {
            ASSERT_EQ(p.x[i], serial.x[i]) << "batch " << batch << ", " << i;
            ASSERT_EQ(p.R[i], serial.R[i]) << "batch " << batch << ", " << i;
        }
    }

    // Too many for the sphere: both stop at the same particle, same words
    emp::PackingControls controls(3);
    controls.maxAttempts = 200;
    std::string sequential, batched;
    try
    {
        emp::randomPacking(box, 3000, radius, controls, inside);
    }
    catch (const std::runtime_error& e)
    {
        sequential = e.what();
    }
    try
    {
        emp::randomPackingInBatches(box, 3000, radius, controls, insideAll, 50);
    }
    catch (const std::runtime_error& e)
    {
        batched = e.what();
    }
    ASSERT_FALSE(sequential.empty());
    EXPECT_EQ(batched, sequential);
}


// Few tiny particles in a large box and in a thin slab: the cell list
// stays at about one cell per particle, and the packing is still exact.
TEST(randomPacking, dilutePackingsKeepFewCells)
{
    const emp::Box cube({0, 0, 0}, {1, 1, 1}, {{false, false, false}});
    const emp::Box slab({0, 0, 0}, {100, 100, 2.5}, {{true, true, false}});
    for (const emp::Box& box : {cube, slab})
    {
        const emp::PackingCells cells(box, 2e-3, 50);
        EXPECT_LE(cells.nCells()[0]*cells.nCells()[1]*cells.nCells()[2], 101);

        const emp::Packing p = emp::randomPacking
        (
            box, 50, emp::RadiusDistribution::uniform(1e-3, 0.05),
            emp::PackingControls(9)
        );
        EXPECT_GE(smallestGap(box, p), 0);
        expectInsideBox(box, p);
    }
}


// Bad arguments throw std::invalid_argument before any placement.
TEST(randomPacking, badArgumentsThrow)
{
    typedef emp::RadiusDistribution RD;
    const emp::Box box({0, 0, 0}, {10, 10, 10}, {{false, false, false}});
    const emp::Box periodic({0, 0, 0}, {10, 10, 10}, {{false, false, true}});
    const emp::PackingControls ok(1);
    emp::PackingControls noAttempts(1), negativeGap(1);
    noAttempts.maxAttempts = 0;
    negativeGap.minGap = -1;

    EXPECT_THROW(RD::constant(0), std::invalid_argument);
    EXPECT_THROW(RD::uniform(2, 1), std::invalid_argument);
    EXPECT_THROW(RD::normal(1, 0, 0.5, 1.5), std::invalid_argument);
    EXPECT_THROW(RD::normal(10, 1, 0.5, 1.5), std::invalid_argument);
    EXPECT_NO_THROW(RD::normal(10, 1, 0.5, 7.5));

    const RD one = RD::constant(1);
    EXPECT_THROW(emp::randomPacking(box, 0, one, ok), std::invalid_argument);
    EXPECT_THROW
    (
        emp::randomPacking(box, 1, one, noAttempts), std::invalid_argument
    );
    EXPECT_THROW
    (
        emp::randomPacking(box, 1, one, negativeGap), std::invalid_argument
    );
    EXPECT_THROW
    (
        emp::randomPacking(box, 1, RD::constant(5.1), ok),
        std::invalid_argument
    );
    EXPECT_THROW
    (
        emp::randomPacking(periodic, 1, RD::constant(2.6), ok),
        std::invalid_argument
    );
    EXPECT_NO_THROW(emp::randomPacking(periodic, 1, RD::constant(2.5), ok));
}

} // End namespace

// ************************************************************************* //
