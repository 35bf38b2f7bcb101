/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Tests of powerOf.H: x^p of the pair laws' exponents, by multiplication
    for a whole |p| <= 8, else std::pow.

\*---------------------------------------------------------------------------*/

#include "powerOf.H"
#include "nearFieldForce.H"

#include <gtest/gtest.h>
#include <cmath>
#include <limits>

namespace
{

const double eps = std::numeric_limits<double>::epsilon();

} // End anonymous namespace


// Whole exponents -8 ... 8 against std::pow over distances from 1e-4 to
// 1e3 (a pair's separations in m, and the overlap law's normalized
// overlaps): |p| + 1 roundings, so within (|p| + 2) eps relative; exactly
// 1 for p = 0, x itself for p = 1, x*x for p = 2
TEST(powerOf, wholeExponentsAgreeWithPow)
{
    for (double x = 1e-4; x < 1e3; x *= 1.37)
    {
        for (int k = -8; k <= 8; ++k)
        {
            const double exact = std::pow(x, k);
            EXPECT_NEAR(emp::powerOf(x, k), exact, (std::abs(k) + 2)*eps*exact)
                << "x " << x << " p " << k;
        }
        EXPECT_EQ(emp::powerOf(x, 0), 1.0);
        EXPECT_EQ(emp::powerOf(x, 1), x);
        EXPECT_EQ(emp::powerOf(x, 2), x*x);
        EXPECT_EQ(emp::powerOf(x, -2), 1/(x*x));
    }
}


// Any other exponent is std::pow's, bit for bit: fractional ones, whole
// ones beyond 8, and those too large for an int
TEST(powerOf, otherExponentsAreStdPow)
{
    for (const double x : {1e-3, 0.37, 1.0, 2.5, 40.0})
    {
        for (const double p : {0.5, -1.5, 2.000001, 9.0, -12.0, 1e12, -1e300})
        {
            EXPECT_EQ(emp::powerOf(x, p), std::pow(x, p))
                << "x " << x << " p " << p;
        }
    }
}


// The near field without repulsion (a2 = 0, the paper's RVE) is its
// attraction alone: the repulsion's term is not evaluated, and the value
// is what the formula with a2 = 0 gives, bit for bit
TEST(powerOf, nearFieldWithoutRepulsionIsItsAttraction)
{
    const emp::NearFieldCoeffs attractOnly{1e-9, 2, 0, 4, 0.05};
    for (double d = 1e-3; d < 0.05; d *= 1.21)
    {
        const double w = 0.7;
        const double a = 1e-9*emp::powerOf(d, -2);
        EXPECT_EQ(emp::nearFieldMagnitude(d, w, attractOnly), w*(a - 0*emp::powerOf(d, -4)));
        EXPECT_NEAR(emp::nearFieldMagnitude(d, w, attractOnly), w*1e-9/(d*d), 4*eps*w*1e-9/(d*d));
    }
}
