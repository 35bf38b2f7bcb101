/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Tests of parityRatio.H, Eqs. (3.4)-(3.8), (3.10).

\*---------------------------------------------------------------------------*/

#include "parityRatio.H"

#include <gtest/gtest.h>

#include <cmath>

using Eigen::Vector3d;

// Sec. 3.1 of the paper: q = 1 C/m^3, R = 1 mm, E = e3, B = 1000 e3,
// C_D = 0.0002, rho_f = 1000, v_f = 0.5 e1, evaluated at v_p = 0.5 v_f.
// By hand: v_p x B = 0.25 e1 x 1000 e3 = -250 e2, |E + v_p x B| =
// sqrt(1 + 250^2), |v_f - v_p|^2 = 0.0625, so
//     L     = 8e-3 sqrt(62501)/0.0375 = 53.3338,
//     bound = 8e-3 (1 + 250)/0.0375   = 53.5467.
// The paper's Eq. (3.10) states 26.88; its stated parameters do not give
// it. 26.88 = 8e-3 (1 + 125)/0.0375 exactly: the bound with |v_p| |B| =
// 125 instead of 250 (as if B = 500, or v_p = 0.25 v_f in the numerator
// only).
TEST(parityRatio, section3_1)
{
    const double q = 1;
    const double R = 0.001;
    const Vector3d E(0, 0, 1);
    const Vector3d B(0, 0, 1000);
    const double Cd = 0.0002;
    const double rhoF = 1000;
    const Vector3d vf(0.5, 0, 0);

    const double L =
        emp::parityRatioAtHalfFluidVelocity(q, R, E, B, vf, Cd, rhoF);
    const double bound =
        emp::parityRatioBoundAtHalfFluidVelocity(q, R, E, B, vf, Cd, rhoF);

    // Tolerance: a handful of roundings, 1e-14 relative.
    const double Lhand = 8e-3*std::sqrt(62501.0)/0.0375;
    const double boundHand = 8e-3*251/0.0375;
    EXPECT_NEAR(L, Lhand, 1e-14*Lhand);
    EXPECT_NEAR(bound, boundHand, 1e-14*boundHand);

    // The convenience form is the general one at v_p = 0.5 v_f.
    EXPECT_EQ(L, emp::parityRatio(q, R, E, B, vf, 0.5*vf, Cd, rhoF));
}


// L = 1 is parity: with B = 0 and |E| from Eq. (3.7),
// |E| = 3 C_D rho_f |v_f - v_p|^2/(8 |q| R), the forces balance.
TEST(parityRatio, parityWithoutMagneticField)
{
    const double q = -2.5;
    const double R = 0.003;
    const double Cd = 0.3;
    const double rhoF = 2200;
    const Vector3d vf(0.01, 0.02, 0);
    const Vector3d vp(0.005, -0.01, 0.003);
    const double Emag =
        3*Cd*rhoF*(vf - vp).squaredNorm()/(8*std::abs(q)*R);

    // Tolerance: a handful of roundings, 1e-14.
    EXPECT_NEAR
    (
        emp::parityRatio(q, R, Vector3d(0, Emag, 0), Vector3d::Zero(), vf,
            vp, Cd, rhoF),
        1.0,
        1e-14
    );
}


// The bound of Eq. (3.5) never lies below L, and equals it when E and
// v_p x B point the same way (equality in the triangle inequality).
TEST(parityRatio, boundIsSharp)
{
    const double q = 1;
    const double R = 0.001;
    const double Cd = 0.3;
    const double rhoF = 2200;
    const Vector3d vf(0.01, 0, 0);
    const Vector3d vp(0.005, 0, 0);
    const Vector3d B(0, 0, 100);

    // v_p x B = -0.5 e2, so E = -e2 is parallel to it.
    const double Lpar =
        emp::parityRatio(q, R, Vector3d(0, -1, 0), B, vf, vp, Cd, rhoF);
    const double boundPar =
        emp::parityRatioBound(q, R, Vector3d(0, -1, 0), B, vf, vp, Cd, rhoF);

    // Tolerance: both are (1 + 0.5) times the same factor, 1e-14 relative.
    EXPECT_NEAR(Lpar, boundPar, 1e-14*boundPar);

    for (const Vector3d& E :
            {Vector3d(0, 0, 1), Vector3d(0, 1, 0), Vector3d(0.3, -0.2, 1)})
    {
        EXPECT_LE
        (
            emp::parityRatio(q, R, E, B, vf, vp, Cd, rhoF),
            emp::parityRatioBound(q, R, E, B, vf, vp, Cd, rhoF)
        );
    }
}


// ************************************************************************* //
