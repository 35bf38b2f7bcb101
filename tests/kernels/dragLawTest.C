/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Tests of dragLaw.H: the laws of Sec. 6 and the drag force, Eq. (6.5).

\*---------------------------------------------------------------------------*/

#include "dragLaw.H"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

using Eigen::Vector3d;

namespace
{

// A 1 mm sphere in water-like fluid
const double R = 1e-3;
const double rhoF = 1000;
const double mu = 1e-3;

//- Slip speed |u - v| giving the Reynolds number Re
double slipAt(const double Re)
{
    return Re*mu/(2*R*rhoF);
}

//- Right neighbour of x
double above(const double x)
{
    return std::nextafter(x, std::numeric_limits<double>::infinity());
}

} // End anonymous namespace


// The three laws are found by their names; an unknown name is an error
// that lists the valid ones.
TEST(dragLaw, selectionByName)
{
    EXPECT_EQ(emp::dragLawType("constant"), emp::DragLawType::constant);
    EXPECT_EQ(emp::dragLawType("Chow"), emp::DragLawType::Chow);
    EXPECT_EQ(emp::dragLawType("Stokes"), emp::DragLawType::Stokes);

    try
    {
        emp::dragLawType("SchillerNaumann");
        FAIL() << "no exception for an unknown drag law";
    }
    catch (const std::invalid_argument& err)
    {
        const std::string msg(err.what());
        EXPECT_NE(msg.find("SchillerNaumann"), std::string::npos);
        EXPECT_NE(msg.find("constant"), std::string::npos);
        EXPECT_NE(msg.find("Chow"), std::string::npos);
        EXPECT_NE(msg.find("Stokes"), std::string::npos);
    }
}


// A physical coefficient is never defaulted: the constant law needs a
// finite Cd >= 0, and is not built from its type alone.
TEST(dragLaw, badConstructionFails)
{
    EXPECT_THROW(emp::DragLaw(-0.1), std::invalid_argument);
    EXPECT_THROW
    (
        emp::DragLaw(std::numeric_limits<double>::quiet_NaN()),
        std::invalid_argument
    );
    EXPECT_THROW
    (
        emp::DragLaw(emp::DragLawType::constant),
        std::invalid_argument
    );
}


// Re = 2 R rho_f |u - v|/mu: hand-computed value.
TEST(dragLaw, reynoldsNumber)
{
    // 2*1e-3*1000*0.5/1e-3 = 1000. Tolerance: a few roundings, 1e-15 rel.
    EXPECT_NEAR(emp::reynoldsNumber(R, rhoF, 0.5, mu), 1000, 1e-12);
}


// Chow law: the tabulated C_D inside each Re band (Sec. 6, Remark 2).
TEST(dragLaw, chowBands)
{
    const emp::DragLaw chow(emp::DragLawType::Chow);

    // Tolerance: C_D is computed as (C_D Re)/Re with one pow, against the
    // table's form with one pow: a few ulps, 1e-14 relative.
    const double tol = 1e-14;
    for (const double Re : {1e-6, 0.5, 1.0})
    {
        EXPECT_NEAR(chow.Cd(Re), 24/Re, tol*24/Re) << "Re = " << Re;
    }
    for (const double Re : {1.5, 20.0, 399.0, 400.0})
    {
        const double Cd = 24/std::pow(Re, 0.646);
        EXPECT_NEAR(chow.Cd(Re), Cd, tol*Cd) << "Re = " << Re;
    }
    for (const double Re : {above(400), 1e4, 3e5})
    {
        EXPECT_NEAR(chow.Cd(Re), 0.5, tol*0.5) << "Re = " << Re;
    }
    for (const double Re : {above(3e5), 1e6, 2e6})
    {
        const double Cd = 0.000366*std::pow(Re, 0.4275);
        EXPECT_NEAR(chow.Cd(Re), Cd, tol*Cd) << "Re = " << Re;
    }
    for (const double Re : {above(2e6), 1e8})
    {
        EXPECT_NEAR(chow.Cd(Re), 0.18, tol*0.18) << "Re = " << Re;
    }
}


// Chow law at the band edges: continuous at Re = 1 (24/1 = 24/1^0.646);
// at 400, 3e5 and 2e6 the table itself jumps (see dragLaw.H), and the law
// reproduces the table's one-sided values there.
TEST(dragLaw, chowBandEdges)
{
    const emp::DragLaw chow(emp::DragLawType::Chow);

    // Tolerance: one ulp step in Re changes C_D by ~1e-16 relative; allow
    // 1e-14 for the roundings of pow.
    EXPECT_NEAR(chow.Cd(above(1)), chow.Cd(1), 1e-14*24);

    EXPECT_NEAR(chow.Cd(400), 0.500357584543842, 1e-14);
    EXPECT_NEAR(chow.Cd(above(400)), 0.5, 1e-14);
    EXPECT_NEAR(chow.Cd(3e5), 0.5, 1e-14);
    EXPECT_NEAR(chow.Cd(above(3e5)), 0.0803434398442741, 1e-14);
    EXPECT_NEAR(chow.Cd(2e6), 0.180788752724042, 1e-14);
    EXPECT_NEAR(chow.Cd(above(2e6)), 0.18, 1e-14);
}


// Stokes law: C_D = 24/Re, and so beta = 6 pi mu R at every slip.
TEST(dragLaw, stokesLaw)
{
    const emp::DragLaw stokes(emp::DragLawType::Stokes);
    const double betaStokes = 6*M_PI*mu*R;

    for (const double Re : {1e-3, 1.0, 50.0})
    {
        // Tolerance: one division, 1e-15 relative.
        EXPECT_NEAR(stokes.Cd(Re), 24/Re, 1e-15*24/Re);
        EXPECT_NEAR
        (
            emp::dragCoefficientBeta(stokes, R, rhoF, mu, slipAt(Re)),
            betaStokes,
            1e-15*betaStokes
        );
    }
}


// As the slip vanishes, the Chow and Stokes laws give Stokes' drag
// coefficient 6 pi mu R, finite and not NaN at exactly zero slip; the
// constant law gives zero drag there.
TEST(dragLaw, stokesLimitAtZeroSlip)
{
    const double betaStokes = 6*M_PI*mu*R;

    for (const emp::DragLawType type :
            {emp::DragLawType::Chow, emp::DragLawType::Stokes})
    {
        const emp::DragLaw law(type);
        for (const double slip : {0.0, 1e-300, 1e-12, slipAt(0.9)})
        {
            const double beta =
                emp::dragCoefficientBeta(law, R, rhoF, mu, slip);

            // Tolerance: pi/4 mu R 24 vs 6 pi mu R, a few ulps.
            EXPECT_NEAR(beta, betaStokes, 1e-15*betaStokes)
                << "slip = " << slip;
        }
    }

    const emp::DragLaw constant(0.44);

    // Tolerance 0: 0.44*Re = 0 exactly at Re = 0.
    EXPECT_EQ(emp::dragCoefficientBeta(constant, R, rhoF, mu, 0.0), 0.0);
    EXPECT_EQ(constant.Cd(0.0), 0.44);
}


// beta |u - v| is the drag magnitude of Eq. (6.5),
// 1/2 rho_f C_D |u - v|^2 pi R^2, for every law and every band.
TEST(dragLaw, betaMatchesEquation6_5)
{
    const emp::DragLaw laws[] =
    {
        emp::DragLaw(0.0002),
        emp::DragLaw(emp::DragLawType::Chow),
        emp::DragLaw(emp::DragLawType::Stokes)
    };

    for (const emp::DragLaw& law : laws)
    {
        for (const double Re : {0.3, 30.0, 3e3, 1e6, 1e7})
        {
            const double slip = slipAt(Re);
            const double direct =
                0.5*rhoF*law.Cd(Re)*slip*slip*M_PI*R*R;

            // Tolerance: two algebraically equal products of ~10
            // factors, 1e-14 relative.
            EXPECT_NEAR
            (
                emp::dragCoefficientBeta(law, R, rhoF, mu, slip)*slip,
                direct,
                1e-14*direct
            ) << "Re = " << Re;
        }
    }
}


// The drag force is beta (u - v): it pushes the particle towards the
// fluid velocity.
TEST(dragLaw, dragForce)
{
    // Tolerance 0: small integers, exact in floating point.
    EXPECT_EQ
    (
        emp::dragForce(2, Vector3d(1, 2, 3), Vector3d(0, 2, 5)),
        Vector3d(2, 0, -4)
    );
}


// ************************************************************************* //
