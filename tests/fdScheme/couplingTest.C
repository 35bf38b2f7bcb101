/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md)
-------------------------------------------------------------------------------
Description
    Particle-fluid coupling of the standalone scheme (fdParticles.H,
    fdScheme.H): exchange of momentum through drag, terminal velocity
    under a constant force, periodic re-insertion.

\*---------------------------------------------------------------------------*/

#include "fdScheme.H"
#include "testInput.H"

#include <gtest/gtest.h>
#include <cmath>
#include <string>

using namespace emp::fd;
using emp::fd::test::TestInput;

namespace
{

//- One particle of radius R at r with velocity v
ParticleInit oneParticle
(
    const Eigen::Vector3d& r,
    const double R,
    const Eigen::Vector3d& v
)
{
    ParticleInit p;
    p.r.push_back(r);
    p.R.push_back(R);
    p.v.push_back(v);
    return p;
}


//- Speed along x3 at t = 200 s of a particle (R = 0.01) pulled by
//  Q E = (0 0 1) N through resting, prescribed fluid (rho_f = 1000,
//  mu = 0.01), with the given drag law and C_D ("" if none)
double terminalRun(const std::string& dragLaw, const std::string& Cd)
{
    TestInput in;
    in.withParticles("1")
      .set("dragLaw", dragLaw)
      .set("flow", "prescribed")
      .set("rhoFluid", "1000")
      .set("mu", "0.01")
      .set("radius", "0.01")
      .set("rhoParticle", "2000")
      .set("charge", "1")
      .set("E", "0 0 1")
      .set("tol", "1e-8")
      .set("endTime", "200")
      .set("dt", "1e-3")
      .set("dtMax", "0.5");
    if (!Cd.empty())
    {
        in.set("Cd", Cd);
    }
    FDScheme scheme
    (
        in.settings(),
        oneParticle
        (
            Eigen::Vector3d(0.5, 0.5, 0.5), 0.01, Eigen::Vector3d::Zero()
        )
    );
    while (!scheme.finished())
    {
        scheme.step();
    }
    const Eigen::Vector3d& v = scheme.particles().v[0];
    EXPECT_NEAR(v[0], 0, 1e-12);
    EXPECT_NEAR(v[1], 0, 1e-12);
    return v[2];
}

} // End anonymous namespace


// One particle (Chow drag, R = 0.12: about 60 nodes inside) moving through
// resting fluid, no convection, no other force: in one converged step
// (tol = 1e-13) the fluid gains exactly the momentum the particle loses
// through drag, Eq. (6.6). The diffusion stays far from the walls within
// one step, so no momentum leaves through them. Tolerance 1e-11 of the
// momentum exchanged.
TEST(fdCoupling, fluidGainsWhatParticlesLoseThroughDrag)
{
    TestInput in;
    in.withParticles("1")
      .set("cells", "20 20 20")
      .set("mu", "1e-3")
      .set("rhoParticle", "50")
      .set("dragLaw", "Chow")
      .set("convection", "off")
      .set("tol", "1e-13")
      .set("Kd", "50")
      .set("dt", "1e-2");
    FDScheme scheme
    (
        in.settings(),
        oneParticle
        (
            Eigen::Vector3d(0.51, 0.49, 0.505), 0.12,
            Eigen::Vector3d(0.2, -0.1, 0.05)
        )
    );
    EXPECT_GT(scheme.particleProperties().nodes(0).size(), 50u);

    const Eigen::Vector3d Pf0 = scheme.fluidMomentum();
    const Eigen::Vector3d Pp0 = scheme.particleMomentum();
    const StepReport r = scheme.step();
    const Eigen::Vector3d dPf = scheme.fluidMomentum() - Pf0;
    const Eigen::Vector3d dPp = scheme.particleMomentum() - Pp0;

    EXPECT_EQ(r.restarts, 0);
    EXPECT_GT(r.K, 3);
    EXPECT_GT(dPp.norm(), 1e-4*Pp0.norm());
    EXPECT_LE((dPf + dPp).norm(), 1e-11*dPp.norm())
        << "dPf = " << dPf.transpose() << ", dPp = " << dPp.transpose();
}


// A particle pulled by a constant force Q E through still (prescribed)
// fluid reaches the terminal velocity where the drag balances Q E:
//   Stokes:    6 pi mu R v = Q E,    v = QE/(6 pi mu R)
//   constant:  1/2 rho_f C_D pi R^2 v^2 = Q E,
//                                    v = sqrt(2 QE/(rho_f C_D pi R^2))
// After 200 s (>= 30 relaxation times) to 1e-8 relative.
TEST(fdCoupling, terminalVelocityStokes)
{
    const double v = terminalRun("Stokes", "");
    const double vt = 1/(6*M_PI*0.01*0.01);
    EXPECT_NEAR(v, vt, 1e-8*vt);
}


TEST(fdCoupling, terminalVelocityConstantCd)
{
    const double v = terminalRun("constant", "0.4");
    const double vt = std::sqrt(2/(1000*0.4*M_PI*0.01*0.01));
    EXPECT_NEAR(v, vt, 1e-8*vt);
}


// A particle without drag (C_D = 0), charge or contact leaves the box
// through three faces and is re-inserted at the opposite ones with its
// exit velocity (paper Sec. 8): its position is the free flight folded
// into the box, its velocity unchanged. Tolerance 1e-12.
TEST(fdCoupling, periodicReinsertion)
{
    TestInput in;
    in.withParticles("1")
      .set("flow", "prescribed")
      .set("dragLaw", "constant")
      .set("Cd", "0")
      .set("dt", "0.01")
      .set("dtMax", "0.01")
      .set("endTime", "1.3");
    const Eigen::Vector3d r0(0.5, 0.5, 0.5);
    const Eigen::Vector3d v0(1.0, 0.5, -2.0);
    FDScheme scheme(in.settings(), oneParticle(r0, 0.1, v0));
    while (!scheme.finished())
    {
        scheme.step();
    }
    const Eigen::Vector3d expected(0.8, 0.15, 0.9);     // r0 + 1.3 v0 folded
    EXPECT_LE((scheme.particles().r[0] - expected).norm(), 1e-12);
    EXPECT_EQ(scheme.particles().v[0], v0);
}


// Two equal particles without drag approach each other through the
// periodic face x1 = 0 (the neighbour search finds the pair by minimum
// image) and collide head on (overlap law, no friction): the pair forces
// are equal and opposite, so the total momentum is conserved (to 1e-12 of
// one particle's momentum), and, the law being elastic, the equal masses
// come apart with their velocities exchanged (to 1 %; measured 3e-4).
TEST(fdCoupling, periodicHeadOnContact)
{
    TestInput in;
    in.withParticles("2")
      .set("flow", "prescribed")
      .set("dragLaw", "constant")
      .set("Cd", "0")
      .set("contactModel", "overlap")
      .set("Kp", "1e6")
      .set("pp", "1")
      .set("dt", "1e-4")
      .set("dtMax", "5e-4")
      .set("tol", "1e-6")
      .set("endTime", "0.5");
    ParticleInit p;
    p.r = {Eigen::Vector3d(0.1, 0.5, 0.5), Eigen::Vector3d(0.9, 0.5, 0.5)};
    p.R = {0.08, 0.08};
    p.v = {Eigen::Vector3d(-0.5, 0, 0), Eigen::Vector3d(0.3, 0, 0)};
    FDScheme scheme(in.settings(), p);
    const double m = 100*4.0/3.0*M_PI*std::pow(0.08, 3);
    const Eigen::Vector3d P0 = scheme.particleMomentum();

    while (!scheme.finished())
    {
        scheme.step();
        EXPECT_LE((scheme.particleMomentum() - P0).norm(), 1e-12*m*0.5);
    }
    const VectorField& v = scheme.particles().v;
    EXPECT_NEAR(v[0][0], 0.3, 5e-3);
    EXPECT_NEAR(v[1][0], -0.5, 5e-3);
}


// ************************************************************************* //
