/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md)
-------------------------------------------------------------------------------
Description
    The finite-difference fluid of the standalone scheme (fdFluid.H): rest
    and uniform flow are exact solutions of the discrete equations, and a
    decaying sine mode converges to its closed form at the expected orders
    in dx and dt.

\*---------------------------------------------------------------------------*/

#include "fdScheme.H"
#include "testInput.H"

#include <gtest/gtest.h>
#include <cmath>

using namespace emp::fd;
using emp::fd::test::TestInput;

namespace
{

//- The mode sin(pi x1) sin(pi x2) sin(pi x3) on the unit box
double sineMode(const Eigen::Vector3d& x)
{
    return std::sin(M_PI*x[0])*std::sin(M_PI*x[1])*std::sin(M_PI*x[2]);
}


//- Amplitude of the x1 velocity of the sine mode at t = tEnd, nu = 1,
//  no convection; N cells per direction (even: a node at the centre)
double sineModeAmplitude
(
    const int N,
    const double dt,
    const double phi,
    const double tEnd
)
{
    TestInput in;
    const std::string n = std::to_string(N);
    in.set("cells", n + " " + n + " " + n)
      .set("mu", "1")
      .set("convection", "off")
      .set("phi", std::to_string(phi))
      .set("dt", std::to_string(dt))
      .set("dtMax", std::to_string(dt))
      .set("growthMax", "1")
      .set("tol", "1e-13")
      .set("Kd", "400")
      .set("endTime", std::to_string(tEnd));
    FDScheme scheme(in.settings(), ParticleInit());

    const NodeGrid& grid = scheme.grid();
    VectorField v(grid.nNodes(), Eigen::Vector3d::Zero());
    for (int node = 0; node < grid.nNodes(); ++node)
    {
        v[node][0] = sineMode(grid.position(node));
    }
    scheme.setFluidVelocity(v);

    while (!scheme.finished())
    {
        EXPECT_EQ(scheme.step().restarts, 0);
    }

    // The mode keeps its shape: every node is the centre value times the
    // mode, the other components stay zero
    const int centre = grid.index(N/2, N/2, N/2);
    const double A = scheme.fluidVelocity()[centre][0];
    for (int node = 0; node < grid.nNodes(); ++node)
    {
        const Eigen::Vector3d& u = scheme.fluidVelocity()[node];
        EXPECT_NEAR(u[0], A*sineMode(grid.position(node)), 1e-12);
        EXPECT_EQ(u[1], 0);
        EXPECT_EQ(u[2], 0);
    }
    return A;
}


//- Eigenvalue of the central Laplacian for the mode, N cells of 1/N
double discreteEigenvalue(const int N)
{
    const double s = std::sin(M_PI/(2.0*N));
    return 3*4.0*N*N*s*s;
}

} // End anonymous namespace


// A fluid at rest between resting walls, no particles: every iterate is
// exactly zero, w = 0, each step is accepted at K = 1 and dt grows to
// dtMax (the w = 0 guard of stepControl.H).
TEST(fdFluid, restStaysAtRestExactly)
{
    FDScheme scheme(TestInput().settings(), ParticleInit());
    for (int step = 0; step < 20; ++step)
    {
        const StepReport r = scheme.step();
        EXPECT_EQ(r.K, 1);
        EXPECT_EQ(r.w, 0);
        EXPECT_EQ(r.restarts, 0);
    }
    EXPECT_EQ(scheme.dt(), 1e-2);
    for (const Eigen::Vector3d& v : scheme.fluidVelocity())
    {
        EXPECT_EQ(v, Eigen::Vector3d::Zero());
    }
}


// Uniform flow U with the boundary at U and particles moving with U (no
// slip, no charge): convection and diffusion of a uniform field vanish, so
// the fluid stays uniform and the particles keep U, while they cross the
// periodic faces. Tolerance: round-off of the mean over a particle's
// nodes, 1e-14 |U|.
TEST(fdFluid, uniformFlowStaysUniform)
{
    TestInput in;
    in.withParticles("5")
      .set("cells", "6 6 6")
      .set("radius", "0.15")
      .set("dragLaw", "Chow")
      .set("fluidVelocity", "0.3 -0.2 0.1")
      .set("boundaryVelocity", "0.3 -0.2 0.1")
      .set("particleVelocity", "0.3 -0.2 0.1")
      .set("dt", "0.05")
      .set("dtMax", "0.05")
      .set("endTime", "5");
    const FDSettings s = in.settings();
    FDScheme scheme(s, randomParticles(s));

    while (!scheme.finished())
    {
        scheme.step();
    }
    const Eigen::Vector3d U(0.3, -0.2, 0.1);
    for (const Eigen::Vector3d& v : scheme.fluidVelocity())
    {
        EXPECT_LE((v - U).norm(), 1e-14*U.norm());
    }
    for (const Eigen::Vector3d& v : scheme.particles().v)
    {
        EXPECT_LE((v - U).norm(), 1e-14*U.norm());
    }
    for (const Eigen::Vector3d& r : scheme.particles().r)
    {
        EXPECT_TRUE((r.array() >= 0).all() && (r.array() <= 1).all());
    }
}


// The discrete sine mode is an eigenvector of the central Laplacian with
// eigenvalue lambda_h = 12 N^2 sin^2(pi/(2N)); the phi-scheme multiplies
// it by g = (1 - (1 - phi) dt lambda_h)/(1 + phi dt lambda_h) per step.
// The converged fixed-point iteration must reproduce g^n to 1e-12
// (measured 5e-15).
TEST(fdFluid, sineModeIsTheDiscreteClosedForm)
{
    const int N = 8;
    const double dt = 1e-3;
    for (const double phi : {0.5, 1.0})
    {
        const double A = sineModeAmplitude(N, dt, phi, 0.05);
        const double l = discreteEigenvalue(N)*dt;
        const double g = (1 - (1 - phi)*l)/(1 + phi*l);
        EXPECT_NEAR(A, std::pow(g, 50), 1e-12) << "phi = " << phi;
    }
}


// Order in dx against the closed form exp(-3 pi^2 t) of the continuous
// problem (nu = 1, t = 0.05), dt = 1e-4 so that the time error (~1e-7)
// is far below the space error (~5e-3 at N = 8): observed order
// log2(e(N = 8)/e(N = 16)) = 2.00 +- 0.05 (measured 2.005).
TEST(fdFluid, sineModeSpaceOrderTwo)
{
    const double t = 0.05;
    const double exact = std::exp(-3*M_PI*M_PI*t);
    const double e8 = std::abs(sineModeAmplitude(8, 1e-4, 0.5, t) - exact);
    const double e16 = std::abs(sineModeAmplitude(16, 1e-4, 0.5, t) - exact);
    EXPECT_NEAR(std::log2(e8/e16), 2.0, 0.05);
}


// Order in dt against the closed form exp(-lambda_h t) of the semi-discrete
// problem (exact in space on the grid, N = 8, t = 0.05): phi = 0.5
// (trapezoidal) is of order 2, phi = 1 (backward Euler) of order 1;
// observed log2(e(dt)/e(dt/2)) within 0.05 of that (measured 2.00, 0.99).
TEST(fdFluid, sineModeTimeOrder)
{
    const double t = 0.05;
    const double exact = std::exp(-discreteEigenvalue(8)*t);
    for (const double phi : {0.5, 1.0})
    {
        const double e1 =
            std::abs(sineModeAmplitude(8, 1e-3, phi, t) - exact);
        const double e2 =
            std::abs(sineModeAmplitude(8, 5e-4, phi, t) - exact);
        EXPECT_NEAR(std::log2(e1/e2), phi == 0.5 ? 2.0 : 1.0, 0.05)
            << "phi = " << phi;
    }
}


// ************************************************************************* //
