/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Tests of dipoleForce.H: induced moments, the point-dipole force against
    its closed forms, its shifted-force cut-off, and the consistency of the
    induced magnetic moment with the magnetization force of Eq. (3.15).

\*---------------------------------------------------------------------------*/

#include "dipoleForce.H"
#include "magnetizationForce.H"

#include <gtest/gtest.h>
#include <cmath>
#include <limits>
#include <random>

namespace
{

const double eps = std::numeric_limits<double>::epsilon();
const double inf = std::numeric_limits<double>::infinity();

// A magnetic fluid of relative permeability 1: k = mu0
const emp::DipoleCoeffs exact{emp::vacuumPermeability, inf};

// The force on j of the pair (i, j) at separation r = r_j - r_i
Eigen::Vector3d forceOnJ
(
    const Eigen::Vector3d& r,
    const Eigen::Vector3d& mui,
    const Eigen::Vector3d& muj,
    const emp::DipoleCoeffs& coeffs
)
{
    const double d = r.norm();
    return -emp::dipoleForce(r/d, d, mui, muj, coeffs);
}

// The textbook point-dipole force on j (Jackson problem 5.13 form),
// written independently of the kernel's shifted-force arrangement
Eigen::Vector3d textbookForceOnJ
(
    const Eigen::Vector3d& r,
    const Eigen::Vector3d& m1,
    const Eigen::Vector3d& m2,
    const double k
)
{
    const double d = r.norm();
    const Eigen::Vector3d n = r/d;
    return 3*k/(4*M_PI*std::pow(d, 4))
       *(m1.dot(n)*m2 + m2.dot(n)*m1 + m1.dot(m2)*n
       - 5*m1.dot(n)*m2.dot(n)*n);
}

Eigen::Vector3d randomUnit(std::mt19937& gen)
{
    std::normal_distribution<double> g(0, 1);
    const Eigen::Vector3d v(g(gen), g(gen), g(gen));
    return v/v.norm();
}

} // End namespace


// Two equal moments m along the line of centres (head to tail): the force
// on j is -3 mu m^2/(2 pi d^4) n, an attraction. Tolerance 8 eps relative.
TEST(dipoleForce, headToTailAttracts)
{
    const double m = 2.5e-3;
    const double d = 3e-3;
    const Eigen::Vector3d n(0, 0, 1);
    const Eigen::Vector3d F = forceOnJ(d*n, m*n, m*n, exact);
    const double expected =
        -3*emp::vacuumPermeability*m*m/(2*M_PI*std::pow(d, 4));
    EXPECT_NEAR(F.z(), expected, 8*eps*std::abs(expected));
    EXPECT_EQ(F.x(), 0);
    EXPECT_EQ(F.y(), 0);
}


// Moments perpendicular to the line of centres (side by side): +3 mu m^2/
// (4 pi d^4) n on j, a repulsion half as strong.
TEST(dipoleForce, sideBySideRepels)
{
    const double m = 2.5e-3;
    const double d = 3e-3;
    const Eigen::Vector3d mu(0, 0, m);
    const Eigen::Vector3d F = forceOnJ(Eigen::Vector3d(d, 0, 0), mu, mu, exact);
    const double expected =
        3*emp::vacuumPermeability*m*m/(4*M_PI*std::pow(d, 4));
    EXPECT_NEAR(F.x(), expected, 8*eps*expected);
    EXPECT_EQ(F.y(), 0);
    EXPECT_EQ(F.z(), 0);
}


// Parallel moments at the magic angle cos^2 theta = 1/3 to the line of
// centres: no radial force (the torque-like tangential part remains),
// exact and with a cut-off. Tolerance: round-off of the two radial terms,
// 16 eps of the head-to-tail scale.
TEST(dipoleForce, noRadialForceAtTheMagicAngle)
{
    const double m = 1;
    const double d = 1;
    const double theta = std::acos(1/std::sqrt(3.0));
    const Eigen::Vector3d mu(m*std::sin(theta), 0, m*std::cos(theta));
    const Eigen::Vector3d n(0, 0, 1);
    const double scale = 3*emp::vacuumPermeability*m*m/(2*M_PI);
    for (const double rc : {inf, 4.0})
    {
        const emp::DipoleCoeffs coeffs{emp::vacuumPermeability, rc};
        const Eigen::Vector3d F = forceOnJ(d*n, mu, mu, coeffs);
        EXPECT_NEAR(F.dot(n), 0, 16*eps*scale) << "rc " << rc;
        EXPECT_GT(std::abs(F.x()), 0.1*scale) << "rc " << rc;
    }
}


// Random orientations, lengths and separations: the kernel's force equals
// the textbook vector form to 64 eps of its scale, and is exactly
// antisymmetric (the pair evaluated as (j, i) gives the negative, bit for
// bit), with and without a cut-off.
TEST(dipoleForce, matchesTheVectorFormAndIsAntisymmetric)
{
    std::mt19937 gen(33);
    std::uniform_real_distribution<double> u(0.5, 2);
    for (int k = 0; k < 200; ++k)
    {
        const Eigen::Vector3d m1 = u(gen)*randomUnit(gen);
        const Eigen::Vector3d m2 = u(gen)*randomUnit(gen);
        const Eigen::Vector3d r = u(gen)*randomUnit(gen);
        const double d = r.norm();
        const Eigen::Vector3d F = forceOnJ(r, m1, m2, exact);
        const Eigen::Vector3d Fbook =
            textbookForceOnJ(r, m1, m2, emp::vacuumPermeability);
        const double scale =
            3*emp::vacuumPermeability*m1.norm()*m2.norm()
           /(4*M_PI*std::pow(d, 4));
        EXPECT_LT((F - Fbook).norm(), 64*eps*scale) << "config " << k;

        for (const double rc : {inf, 3.0})
        {
            const emp::DipoleCoeffs coeffs{emp::vacuumPermeability, rc};
            const Eigen::Vector3d Fi = emp::dipoleForce(r/d, d, m1, m2, coeffs);
            const Eigen::Vector3d Fj =
                emp::dipoleForce(-r/d, d, m2, m1, coeffs);
            for (int c = 0; c < 3; ++c)
            {
                EXPECT_EQ(Fi[c], -Fj[c]) << "config " << k << " rc " << rc;
            }
        }
    }
}


// The force is minus the gradient of dipoleEnergy (exact and shifted):
// central differences of the energy in r_j, step 1e-5 d, agree to 1e-7 of
// the force scale (the difference's error is O(h^2) ~ 1e-10, round-off
// eps/h ~ 1e-11).
TEST(dipoleForce, isTheGradientOfItsEnergy)
{
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(0.6, 1.4);
    for (const double rc : {inf, 2.0})
    {
        const emp::DipoleCoeffs coeffs{1, rc};
        for (int k = 0; k < 50; ++k)
        {
            const Eigen::Vector3d m1 = u(gen)*randomUnit(gen);
            const Eigen::Vector3d m2 = u(gen)*randomUnit(gen);
            const Eigen::Vector3d r = u(gen)*randomUnit(gen);
            const double h = 1e-5*r.norm();
            auto U = [&](const Eigen::Vector3d& x)
            {
                return emp::dipoleEnergy(x/x.norm(), x.norm(), m1, m2, coeffs);
            };
            Eigen::Vector3d grad;
            for (int c = 0; c < 3; ++c)
            {
                const Eigen::Vector3d e = h*Eigen::Vector3d::Unit(c);
                grad[c] = (U(r + e) - U(r - e))/(2*h);
            }
            const Eigen::Vector3d F = forceOnJ(r, m1, m2, coeffs);
            const double scale = 3/(4*M_PI*std::pow(r.norm(), 4));
            EXPECT_LT((F + grad).norm(), 1e-7*scale)
                << "rc " << rc << " config " << k;
        }
    }
}


// The shifted force and its energy vanish continuously at the cut-off:
// zero at and beyond rc, and at rc (1 - x) of order x (force) and x^2
// (energy) relative to the exact values there, every component (random
// orientations). The slope: s(d) = 6 x^2/rc^3 + O(x^3), s'(d) = -12 x/rc^4
// + O(x^2), so |F| <= 12 x (times the exact scale) and |U| <= 12 x^2.
TEST(dipoleForce, cutoffIsContinuous)
{
    const double rc = 4;
    const emp::DipoleCoeffs coeffs{1, rc};
    std::mt19937 gen(3);
    for (int k = 0; k < 20; ++k)
    {
        const Eigen::Vector3d m1 = randomUnit(gen);
        const Eigen::Vector3d m2 = randomUnit(gen);
        const Eigen::Vector3d n = randomUnit(gen);
        EXPECT_EQ(emp::dipoleForce(n, rc, m1, m2, coeffs).norm(), 0);
        EXPECT_EQ(emp::dipoleForce(n, 1.5*rc, m1, m2, coeffs).norm(), 0);
        EXPECT_EQ(emp::dipoleEnergy(n, rc, m1, m2, coeffs), 0);
        const double scaleF = 3*5/(4*M_PI*std::pow(rc, 4));
        const double scaleU = 4/(4*M_PI*std::pow(rc, 3));
        for (const double x : {1e-2, 1e-3, 1e-4})
        {
            const double d = rc*(1 - x);
            const Eigen::Vector3d F = forceOnJ(d*n, m1, m2, coeffs);
            EXPECT_LT(F.norm(), 13*x*scaleF) << "x " << x;
            EXPECT_LT
            (
                std::abs(emp::dipoleEnergy(n, d, m1, m2, coeffs)),
                13*x*x*scaleU
            ) << "x " << x;
        }
        // Well inside, the shifted radial force of head-to-tail moments is
        // the exact one times 1 - (d/rc)^4: 15/16 at d = rc/2
        const Eigen::Vector3d F =
            forceOnJ(0.5*rc*n, n, n, coeffs);
        const Eigen::Vector3d Fexact =
            forceOnJ(0.5*rc*n, n, n, {1, inf});
        EXPECT_NEAR(F.dot(n)/Fexact.dot(n), 15.0/16.0, 1e-14);
    }
}


// Induced moments: 4 pi beta R^3 F/k. A magnetic sphere, beta_m = 0.5,
// R = 1e-3, B = 0.1 T in a fluid of mu_r 2: m = 4 pi 0.5 1e-9 0.1/(2 mu0).
// An electric one: p = 4 pi eps0 epsF beta R^3 E. The contrast stays in
// (-1/2, 1): -1/2 for a perfect dielectric hole (particle 0), 1 for a
// perfect conductor (particle -> infinity).
TEST(dipoleForce, inducedMomentsAndContrast)
{
    const Eigen::Vector3d B(0, 0, 0.1);
    const double k = emp::magneticCoupling(2);
    const Eigen::Vector3d m = emp::inducedMoment(0.5, 1e-3, B, k);
    const double expected =
        4*M_PI*0.5*1e-9*0.1/(2*emp::vacuumPermeability);
    EXPECT_NEAR(m.z(), expected, 4*eps*expected);

    const Eigen::Vector3d E(1e6, 0, 0);
    const double epsRF = 2.5;
    const Eigen::Vector3d p =
        emp::inducedMoment(0.3, 1e-3, E, emp::electricCoupling(epsRF));
    const double pExpected = 4*M_PI*emp::vacuumPermittivity*epsRF*0.3e-9*1e6;
    EXPECT_NEAR(p.x(), pExpected, 8*eps*pExpected);
    EXPECT_NEAR(emp::vacuumPermittivity, 8.8541878128e-12, 1e-20);

    EXPECT_DOUBLE_EQ(emp::contrastFactor(4, 1), 0.5);
    EXPECT_DOUBLE_EQ(emp::contrastFactor(0, 1), -0.5);
    EXPECT_NEAR(emp::contrastFactor(1e12, 1), 1, 1e-11);
}


// Eq. (3.15) consistency: a sphere (beta_m, R) in the field of a point
// dipole (a non-uniform applied field) carries the induced moment
// m = 4 pi beta_m R^3 B/mu0. The force on it from the source dipole by the
// pair kernel (exact point-dipole force) equals the magnetization force
// -gamma grad(B.B) of Eq. (3.15) with gamma = -2 pi beta_m R^3/mu0, both
// in closed form, to 64 eps; and (m.grad) B from the field's Jacobian by
// central differences agrees to 1e-7.
TEST(dipoleForce, inducedMomentGivesTheMagnetizationForce)
{
    const Eigen::Vector3d ms(0.3, -0.2, 1.0);
    const emp::DipoleField source(ms, Eigen::Vector3d::Zero());
    const double k = emp::magneticCoupling(1);
    std::mt19937 gen(15);
    std::uniform_real_distribution<double> u(0.05, 0.2);
    for (const double beta : {0.8, -0.4})
    {
        const double R = 2e-3;
        const double gamma = emp::magnetizationConstant(beta, R, k);
        for (int c = 0; c < 10; ++c)
        {
            const Eigen::Vector3d x = u(gen)*randomUnit(gen);
            const Eigen::Vector3d B = source.value(x);
            const Eigen::Vector3d m = emp::inducedMoment(beta, R, B, k);

            const Eigen::Vector3d Fmag =
                emp::magnetizationForce(gamma, source.gradMagSqr(x));
            const Eigen::Vector3d Fpair = forceOnJ(x, ms, m, exact);
            EXPECT_LT((Fpair - Fmag).norm(), 64*eps*Fmag.norm())
                << "beta " << beta << " x " << x.transpose();

            Eigen::Matrix3d G;
            const double h = 1e-6*x.norm();
            for (int j = 0; j < 3; ++j)
            {
                const Eigen::Vector3d e = h*Eigen::Vector3d::Unit(j);
                G.col(j) = (source.value(x + e) - source.value(x - e))/(2*h);
            }
            EXPECT_LT
            (
                (emp::dipoleFieldForce(m, G) - Fmag).norm(),
                1e-7*Fmag.norm()
            );
        }
        // The sign: beta > 0 is drawn to the stronger field (gamma < 0)
        EXPECT_EQ(gamma < 0, beta > 0);
    }
}


// ************************************************************************* //
