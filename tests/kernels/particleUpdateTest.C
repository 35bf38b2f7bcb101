/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Tests of particleUpdate.H, the phi-scheme of Eqs. (5.11), (5.12) with
    the Lorentz and drag parts solved exactly: the closed forms of Secs. 2
    and 3 (Eqs. 2.5, 2.7, 2.8, 3.12-3.14), observed orders of convergence,
    conservation and stability for omega dt up to 1e8, and the Picard
    iteration of a nonlinear drag law.

\*---------------------------------------------------------------------------*/

#include "dragLaw.H"
#include "lorentzForce.H"
#include "particleUpdate.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>

using Eigen::Vector3d;

namespace
{

typedef std::complex<double> complex;

const double eps = std::numeric_limits<double>::epsilon();

//- State at rest at the origin moving with v0
emp::ParticleState startAt(const Vector3d& v0)
{
    emp::ParticleState state;
    state.r = Vector3d::Zero();
    state.v = v0;
    return state;
}

//- Force Q (E + v x B) + beta (u - v), all coefficients uniform and steady
emp::LinearizedForce uniformForce
(
    const double Q,
    const Vector3d& E,
    const Vector3d& B,
    const double beta,
    const Vector3d& u
)
{
    return emp::LinearizedForce{Q, B, beta, u, Q*E};
}

//- nSteps phi-scheme steps under a steady linear force F. The force is
//  linear in v with frozen coefficients, so one exact solve per step is
//  the converged fixed point of F(t + dt).
emp::ParticleState integrate
(
    emp::ParticleState state,
    const emp::LinearizedForce& F,
    const double m,
    const double dt,
    const double phi,
    const long nSteps
)
{
    Vector3d F0 = emp::linearizedForce(F, state.v);
    for (long step = 0; step < nSteps; ++step)
    {
        state = emp::particleUpdate(state, F0, F, m, dt, phi);
        F0 = emp::linearizedForce(F, state.v);
    }
    return state;
}

//- Closed form (2.5): r(0) = 0, v(0) = v0 e1, B = B e3, E = E e3
emp::ParticleState helix
(
    const double Q,
    const double E,
    const double B,
    const double m,
    const double v0,
    const double t
)
{
    const double w = emp::cyclotronFrequency(Q, B, m);
    emp::ParticleState exact;
    exact.v =
        Vector3d(v0*std::cos(w*t), -v0*std::sin(w*t), Q*E*t/m);
    exact.r =
        Vector3d
        (
            v0/w*std::sin(w*t),
            v0/w*(std::cos(w*t) - 1),
            Q*E*t*t/(2*m)
        );
    return exact;
}

//- Closed form of dw/dt = p - lambda w, w(0) = w0, z(0) = 0, for a complex
//  velocity component w (w = v1 + i v2 across B = B e3, or the real
//  component along it) and its position z: the relaxation of Eqs. (3.12),
//  (3.14) and, for imaginary lambda, the gyration of Eq. (2.5)
void relaxation
(
    const complex w0,
    const complex p,
    const complex lambda,
    const double t,
    complex& w,
    complex& z
)
{
    const complex wInf = p/lambda;
    const complex decay = std::exp(-lambda*t);
    w = wInf + (w0 - wInf)*decay;
    z = wInf*t + (w0 - wInf)*(1.0 - decay)/lambda;
}

//- Closed form for the drifting helix: m dv/dt = Q (E + v x B) +
//  beta (u - v), B = B e3, r(0) = 0, beta > 0
emp::ParticleState driftingHelix
(
    const emp::LinearizedForce& F,
    const double m,
    const Vector3d& v0,
    const double t
)
{
    const double B = F.B.z();
    const Vector3d P(F.Fexplicit + F.beta*F.u);

    // Across B: v x B = -i B w for w = v1 + i v2
    complex w, z;
    relaxation
    (
        complex(v0.x(), v0.y()),
        complex(P.x(), P.y())/m,
        complex(F.beta, F.Q*B)/m,
        t, w, z
    );

    complex w3, z3;
    relaxation(v0.z(), P.z()/m, F.beta/m, t, w3, z3);

    emp::ParticleState exact;
    exact.v = Vector3d(w.real(), w.imag(), w3.real());
    exact.r = Vector3d(z.real(), z.imag(), z3.real());
    return exact;
}

//- Trapezoidal phase lag after n steps of rotation angle omega dt: the
//  Cayley transform turns by 2 atan(omega dt/2) a step
double phaseLag(const double omegaDt, const long n)
{
    return n*(omegaDt - 2*std::atan(0.5*omegaDt));
}

//- Observed orders log2(e(dt)/e(dt/2)), log2(e(dt/2)/e(dt/4)) of the
//  position and velocity errors of a run returned by error(dt)
struct Orders
{
    double r[2];
    double v[2];
};

Orders observedOrders
(
    const std::function<emp::ParticleState(double)>& error,
    const double dt
)
{
    const emp::ParticleState e[3] = {error(dt), error(dt/2), error(dt/4)};
    Orders orders;
    for (int i = 0; i < 2; ++i)
    {
        orders.r[i] = std::log2(e[i].r.norm()/e[i + 1].r.norm());
        orders.v[i] = std::log2(e[i].v.norm()/e[i + 1].v.norm());
    }
    return orders;
}

//- Difference of two states
emp::ParticleState difference
(
    const emp::ParticleState& a,
    const emp::ParticleState& b
)
{
    emp::ParticleState d;
    d.r = a.r - b.r;
    d.v = a.v - b.v;
    return d;
}

//- Number of steps for 1e4 gyrations at omega dt, at least 1000
long stepsFor1e4Gyrations(const double omegaDt)
{
    return std::max(1000L, std::lround(std::ceil(2e4*M_PI/omegaDt)));
}

} // End anonymous namespace


// Closed form (2.5): uniform E = E e3 parallel to B = B e3. The particle
// gyrates at omega = Q B/m and accelerates uniformly along B: a helix.
// With phi = 0.5 the uniform acceleration along B is integrated exactly
// and the discrete orbit across B is the exact circle, traversed with the
// phase lag of the Cayley transform, 2 atan(omega dt/2) < omega dt a step.
TEST(particleUpdate, helixEq2_5)
{
    const double Q = 2, E = 0.25, B = 1.5, m = 0.5, v0 = 1.2;
    const double omega = emp::cyclotronFrequency(Q, B, m);
    const double dt = 1e-3;
    const long n = 1300;

    const emp::ParticleState state =
        integrate
        (
            startAt(Vector3d(v0, 0, 0)),
            uniformForce(Q, Vector3d(0, 0, E), Vector3d(0, 0, B), 0,
                Vector3d::Zero()),
            m, dt, 0.5, n
        );
    const emp::ParticleState exact = helix(Q, E, B, m, v0, n*dt);

    // Along B: exact up to round-off accumulated over n steps, n eps.
    EXPECT_NEAR(state.v.z(), exact.v.z(), n*eps*exact.v.z());
    EXPECT_NEAR(state.r.z(), exact.r.z(), n*eps*exact.r.z());

    // Across B: the error is the chord of the phase lag. Tolerance 1e-6
    // relative: the round-off of the run and of the closed form, ~1e-13
    // absolute, against a lag of ~3e-5.
    const double lag = 2*std::sin(0.5*phaseLag(omega*dt, n));
    const double errV = (state.v - exact.v).head<2>().norm();
    const double errR = (state.r - exact.r).head<2>().norm();
    EXPECT_NEAR(errV, v0*lag, 1e-6*v0*lag);
    EXPECT_NEAR(errR, v0/omega*lag, 1e-6*v0/omega*lag);
}


// Closed form (2.7): no magnetic field, uniform E = E e3 across the
// initial velocity: uniform acceleration, a parabola. The trapezoidal
// scheme integrates a constant force exactly.
TEST(particleUpdate, noMagneticFieldEq2_7)
{
    const double Q = -0.7, E = 3, m = 2, v0 = 0.4;
    const double dt = 0.01;
    const long n = 250;
    const double t = n*dt;

    const emp::ParticleState state =
        integrate
        (
            startAt(Vector3d(v0, 0, 0)),
            uniformForce(Q, Vector3d(0, 0, E), Vector3d::Zero(), 0,
                Vector3d::Zero()),
            m, dt, 0.5, n
        );

    // Tolerance: round-off accumulated over n steps, n eps relative.
    const Vector3d vExact(v0, 0, Q*E*t/m);
    const Vector3d rExact(v0*t, 0, Q*E*t*t/(2*m));
    EXPECT_LT((state.v - vExact).norm(), n*eps*vExact.norm());
    EXPECT_LT((state.r - rExact).norm(), n*eps*rExact.norm());
}


// Closed form (2.8): no electric field: a circle of radius v0/omega in the
// plane across B, at constant speed. phi = 0.5 keeps the speed and the
// plane exactly and lags in phase only.
TEST(particleUpdate, circleEq2_8)
{
    const double Q = 1, B = 4, m = 0.25, v0 = 2;
    const double omega = emp::cyclotronFrequency(Q, B, m);
    const double dt = 2e-4;
    const long n = 5000;

    const emp::ParticleState state =
        integrate
        (
            startAt(Vector3d(v0, 0, 0)),
            uniformForce(Q, Vector3d::Zero(), Vector3d(0, 0, B), 0,
                Vector3d::Zero()),
            m, dt, 0.5, n
        );
    const emp::ParticleState exact = helix(Q, 0, B, m, v0, n*dt);

    // Tolerance 0: nothing drives motion along B.
    EXPECT_EQ(state.v.z(), 0);
    EXPECT_EQ(state.r.z(), 0);

    // Speed: round-off random walk over n steps, sqrt(n) eps ~ 2e-14;
    // tolerance 1e-13.
    EXPECT_NEAR(state.v.norm(), v0, 1e-13*v0);

    // Phase lag only, with the tolerance of helixEq2_5.
    const double lag = 2*std::sin(0.5*phaseLag(omega*dt, n));
    EXPECT_NEAR((state.v - exact.v).norm(), v0*lag, 1e-6*v0*lag);
    EXPECT_NEAR((state.r - exact.r).norm(), v0/omega*lag, 1e-6*v0/omega*lag);
}


// Closed forms (3.12)-(3.14): Stokes drag only. The particle relaxes to
// the fluid velocity with time constant tau = m/c, c = 6 pi mu R. The
// Chow law at Re <= 1 and the Stokes law both give exactly this c.
// The trapezoidal amplification (1 - h/2)/(1 + h/2), h = dt/tau, differs
// from exp(-h) by a factor exp(-h^3/12) a step; the discrete position
// is vf t + (v0 - vf) tau (1 - g^n), so its error is tau times that of v.
TEST(particleUpdate, stokesRelaxationEq3_12)
{
    const double R = 1e-4, rhoP = 2000, rhoF = 1000, mu = 1e-3;
    const double m = rhoP*4.0/3.0*M_PI*R*R*R;
    const double c = 6*M_PI*mu*R;
    const double tau = m/c;
    const Vector3d vf(0.003, -0.001, 0.002);
    const Vector3d v0(-0.001, 0.0005, 0);
    const double dt = tau/100;
    const long n = 300;
    const double t = n*dt;

    for (const emp::DragLawType type :
            {emp::DragLawType::Stokes, emp::DragLawType::Chow})
    {
        const emp::DragLaw law(type);
        const double slip = (vf - v0).norm();

        // Re = 2e-4*1000*0.0046/1e-3 = 0.9: the Chow law is in its
        // Stokes band for the whole run (the slip only decreases).
        ASSERT_LT(emp::reynoldsNumber(R, rhoF, slip, mu), 1.0);
        const double beta = emp::dragCoefficientBeta(law, R, rhoF, mu, slip);

        // Tolerance: a few ulps of pi/4 mu R 24 against 6 pi mu R.
        EXPECT_NEAR(beta, c, 1e-15*c);

        const emp::ParticleState state =
            integrate
            (
                startAt(v0),
                uniformForce(0, Vector3d::Zero(), Vector3d::Zero(), beta,
                    vf),
                m, dt, 0.5, n
            );

        const double decay = std::exp(-t/tau);
        const Vector3d vExact((v0 - vf)*decay + vf);
        const Vector3d rExact(vf*t + (v0 - vf)*tau*(1 - decay));

        // Leading-order error |v0 - vf| e^(-t/tau) n h^3/12; the next
        // order is smaller by O(h^2) = 1e-4: tolerance 1e-3 of it.
        const double h = dt/tau;
        const double errV = (v0 - vf).norm()*decay*n*h*h*h/12;
        EXPECT_NEAR((state.v - vExact).norm(), errV, 1e-3*errV);
        EXPECT_NEAR((state.r - rExact).norm(), tau*errV, 1e-3*tau*errV);
    }
}


// Observed order of convergence in dt: 2 for phi = 0.5, 1 for phi = 0 and
// phi = 1, for the helix (2.5) and for a helix with drag drifting with the
// fluid (E oblique to B, drag and fluid velocity). Runs with dt, dt/2,
// dt/4, omega dt <= 0.02, so that the error is in its asymptotic regime;
// the observed orders must lie within 0.15 of the scheme's.
TEST(particleUpdate, convergenceOrder)
{
    const double m = 0.5, Q = 2, B = 0.75;
    const double omega = emp::cyclotronFrequency(Q, B, m);
    const double T = 8/omega;
    const double dt = 0.02/omega;

    const Vector3d v0(1, 0, 0);
    const emp::LinearizedForce helixForce =
        uniformForce(Q, Vector3d(0, 0, 0.3), Vector3d(0, 0, B), 0,
            Vector3d::Zero());
    const emp::LinearizedForce driftForce =
        uniformForce(Q, Vector3d(0.2, -0.4, 0.3), Vector3d(0, 0, B), 0.6,
            Vector3d(0.5, 0.1, -0.2));

    for (const double phi : {0.0, 0.5, 1.0})
    {
        const double p = (phi == 0.5 ? 2 : 1);

        for (const emp::LinearizedForce& F : {helixForce, driftForce})
        {
            SCOPED_TRACE
            (
                "phi = " + std::to_string(phi)
              + (F.beta > 0 ? ", drifting helix" : ", helix (2.5)")
            );

            const std::function<emp::ParticleState(double)> error =
                [&](const double h)
                {
                    const long n = std::lround(T/h);
                    const emp::ParticleState exact =
                        F.beta > 0
                      ? driftingHelix(F, m, v0, n*h)
                      : helix(Q, F.Fexplicit.z()/Q, B, m, v0.x(), n*h);
                    return
                        difference
                        (
                            integrate(startAt(v0), F, m, h, phi, n),
                            exact
                        );
                };

            const Orders orders = observedOrders(error, dt);
            for (int i = 0; i < 2; ++i)
            {
                EXPECT_NEAR(orders.r[i], p, 0.15);
                EXPECT_NEAR(orders.v[i], p, 0.15);
            }
        }
    }
}


// phi = 0.5 with a uniform B and no other force: each step is a Cayley
// rotation, so the speed and the velocity along B are conserved for any
// omega dt, here over 1e4 gyrations (at least 1000 steps) for omega dt
// from 0.1 to 1e8. With B = B e3 the cross products have no round-off
// along B, so what is left is the rounding of v0 + dv.
TEST(particleUpdate, trapezoidalConservesSpeed)
{
    const double m = 1, Q = 1;
    const Vector3d B(0, 0, 1);
    const Vector3d v0(1, -0.5, 0.3);

    for (const double omegaDt : {0.1, 1.0, 10.0, 100.0, 1e4, 1e8})
    {
        SCOPED_TRACE("omega dt = " + std::to_string(omegaDt));
        const long n = stepsFor1e4Gyrations(omegaDt);

        const emp::ParticleState state =
            integrate
            (
                startAt(v0),
                uniformForce(Q, Vector3d::Zero(), B, 0, Vector3d::Zero()),
                m, omegaDt, 0.5, n
            );

        // Tolerance 1e-12: an unbiased rounding of ~eps a step walks to
        // sqrt(n) eps = 2e-13 for the longest run, n = 6.3e5.
        EXPECT_NEAR(state.v.norm(), v0.norm(), 1e-12*v0.norm());
        EXPECT_EQ(state.v.z(), v0.z());
    }
}


// As above with B oblique to the axes. The old-time force F(t) = Q v x B
// is an input with a round-off of eps |F| in every direction; along B the
// step passes dt/m of it on undamped, eps omega dt |v| a step (see
// particleUpdate.H). The speed stays bounded for any omega dt and is
// conserved to round-off of that size.
TEST(particleUpdate, trapezoidalConservesSpeedObliqueB)
{
    const double m = 1, Q = 1;
    const Vector3d B(Vector3d(1, 2, 2)/3);
    const Vector3d v0(1, -0.5, 0.3);

    for (const double omegaDt : {0.1, 1.0, 10.0, 100.0, 1e4, 1e8})
    {
        SCOPED_TRACE("omega dt = " + std::to_string(omegaDt));
        const long n = stepsFor1e4Gyrations(omegaDt);

        const emp::ParticleState state =
            integrate
            (
                startAt(v0),
                uniformForce(Q, Vector3d::Zero(), B, 0, Vector3d::Zero()),
                m, omegaDt, 0.5, n
            );

        // Tolerance: the per-step round-off eps (1 + omega dt) added up
        // linearly over n steps, the worst case; the observed drift is
        // 10-1000 times smaller (a random walk).
        const double tol = n*eps*(1 + omegaDt)*v0.norm();
        EXPECT_NEAR(state.v.norm(), v0.norm(), tol);
        EXPECT_NEAR(state.v.dot(B), v0.dot(B), tol);
    }
}


// phi = 1 (backward Euler) damps the gyration by 1/sqrt(1 + (omega dt)^2)
// a step and keeps the motion along B: the speed never grows, stays
// bounded, and tends to the speed along B.
TEST(particleUpdate, backwardEulerDamps)
{
    const double m = 1, Q = 1;
    const Vector3d B(Vector3d(1, 2, 2)/3);
    const Vector3d v0(1, -0.5, 0.3);
    const emp::LinearizedForce F =
        uniformForce(Q, Vector3d::Zero(), B, 0, Vector3d::Zero());

    for (const double omegaDt : {0.1, 1.0, 10.0, 100.0, 1e4, 1e8})
    {
        SCOPED_TRACE("omega dt = " + std::to_string(omegaDt));
        const long n = stepsFor1e4Gyrations(omegaDt);

        emp::ParticleState state = startAt(v0);
        Vector3d F0 = emp::linearizedForce(F, state.v);
        bool nonIncreasing = true;
        for (long step = 0; step < n; ++step)
        {
            const double speed0 = state.v.norm();
            state = emp::particleUpdate(state, F0, F, m, omegaDt, 1.0);
            F0 = emp::linearizedForce(F, state.v);

            // Tolerance: once the gyration has died out the speed is
            // constant up to round-off, a few ulps a step.
            nonIncreasing =
                nonIncreasing && state.v.norm() <= speed0*(1 + 4*eps);
        }

        EXPECT_TRUE(nonIncreasing);
        EXPECT_TRUE(std::isfinite(state.r.norm()));

        // After n steps the gyration has decayed by
        // (1 + (omega dt)^2)^(-n/2) < 1e-300, to nothing: the speed is
        // that along B up to round-off. Tolerance: a few ulps a step,
        // 4 n eps, plus the round-off of F along B while the gyration
        // lives, ~eps omega dt |v0| (see trapezoidalConservesSpeedObliqueB).
        EXPECT_NEAR
        (
            state.v.norm(),
            std::abs(v0.dot(B)),
            4*(n + omegaDt)*eps*v0.norm()
        );
    }
}


// phi = 0 (forward Euler) amplifies the gyration by sqrt(1 + (omega dt)^2)
// a step: unstable for every omega dt. Recorded, not wished away.
TEST(particleUpdate, forwardEulerGrows)
{
    const double m = 1, Q = 1;
    const Vector3d B(0, 0, 1);
    const Vector3d v0(0.6, 0.8, 0);
    const long n = 50;

    for (const double omegaDt : {0.1, 1.0, 10.0, 100.0})
    {
        SCOPED_TRACE("omega dt = " + std::to_string(omegaDt));

        const emp::ParticleState state =
            integrate
            (
                startAt(v0),
                uniformForce(Q, Vector3d::Zero(), B, 0, Vector3d::Zero()),
                m, omegaDt, 0.0, n
            );
        const double growth =
            std::pow(1 + omegaDt*omegaDt, 0.5*n);

        // Tolerance: a few ulps a step over n steps, 4 n eps relative.
        EXPECT_NEAR(state.v.norm(), growth, 4*n*eps*growth);
    }
}


// The closed-form solve of a y + c x y = rhs is exact for any |c|/a,
// including omega dt far beyond 1e4: its residual is round-off.
TEST(particleUpdate, shiftedCrossSolveIsExact)
{
    const double a = 0.7;
    const Vector3d dir(Vector3d(0.3, -0.8, 0.5).normalized());
    const Vector3d rhs(1.5, 0.2, -0.9);

    for (const double ratio : {0.0, 1e-3, 1.0, 1e4, 1e8, 1e12})
    {
        const Vector3d c(ratio*a*dir);
        const Vector3d y = emp::solveShiftedCross(a, c, rhs);
        const Vector3d residual(a*y + c.cross(y) - rhs);

        // Tolerance: 1e-14 of the size of the terms summed.
        EXPECT_LT
        (
            residual.norm(),
            1e-14*(a*y.norm() + c.norm()*y.norm() + rhs.norm())
        ) << "|c|/a = " << ratio;
    }
}


// A nonlinear drag law (Chow, 1 < Re <= 400) with a strong magnetic field:
// freezing beta at the current iterate (Picard) and solving the linear
// part exactly converges to the solution of Eq. (5.11) with the full
// nonlinear force at t + dt. The contraction factor is at most the
// exponent 0.354 of C_D Re, so 1e-14 takes some 30 iterations.
TEST(particleUpdate, picardIterationOfDragLaw)
{
    const double R = 1e-3, rhoP = 3000, rhoF = 1000, mu = 1e-3;
    const double m = rhoP*4.0/3.0*M_PI*R*R*R;
    const double Q = 1e-6;
    const Vector3d E(0, 0.5, 1);
    const Vector3d B(0, 0, 50);
    const Vector3d u(0.05, 0, 0);
    const double phi = 0.5;
    const emp::DragLaw chow(emp::DragLawType::Chow);
    const double omegaDt = 10;
    const double dt = omegaDt/emp::cyclotronFrequency(Q, B.norm(), m);

    const std::function<emp::LinearizedForce(const Vector3d&)> forceAt =
        [&](const Vector3d& v)
        {
            const double beta =
                emp::dragCoefficientBeta(chow, R, rhoF, mu, (u - v).norm());
            return uniformForce(Q, E, B, beta, u);
        };

    const emp::ParticleState state0 = startAt(Vector3d(-0.1, 0.05, 0));
    const Vector3d F0 = emp::linearizedForce(forceAt(state0.v), state0.v);

    emp::ParticleState state1 = state0;
    int iter = 0;
    double change = 1;
    while (change > 1e-14*state0.v.norm() && iter < 100)
    {
        const emp::ParticleState next =
            emp::particleUpdate(state0, F0, forceAt(state1.v), m, dt, phi);
        change = (next.v - state1.v).norm();
        state1 = next;
        ++iter;
    }

    // 0.354^30 ~ 3e-14: 40 iterations leave margin.
    EXPECT_LE(iter, 40);

    const double Re0 =
        emp::reynoldsNumber(R, rhoF, (u - state0.v).norm(), mu);
    const double Re1 =
        emp::reynoldsNumber(R, rhoF, (u - state1.v).norm(), mu);
    EXPECT_GT(std::min(Re0, Re1), 1);
    EXPECT_LT(std::max(Re0, Re1), 400);

    // Residual of Eq. (5.11) with the nonlinear force at v1. Tolerance:
    // the iteration's last change (1e-14 relative) plus round-off.
    const Vector3d F1 = emp::linearizedForce(forceAt(state1.v), state1.v);
    const Vector3d residual
    (
        m*(state1.v - state0.v) - dt*(phi*F1 + (1 - phi)*F0)
    );
    EXPECT_LT(residual.norm(), 1e-12*m*state0.v.norm());
}


// The two-way step keeps the coupled force (drag, Eq. 6.6) in 56 B
// (CoupledForce) instead of a LinearizedForce's 88: the round trip must
// give the same force bit for bit at any velocity, and a part with
// Q v x B must be refused, since the compact form cannot hold it.
TEST(particleUpdate, coupledForceRoundTripIsExact)
{
    emp::LinearizedForce F = emp::noForce();
    emp::addDrag(F, 2.5e-4, Vector3d(0.01, -0.003, 0.2));
    emp::addDrag(F, 1.0e-5, Vector3d(-0.4, 0.1, 0));
    F.Fexplicit = Vector3d(1e-7, -3e-8, 2e-6);

    emp::CoupledForce P;
    ASSERT_TRUE(emp::toCoupled(F, P));
    const emp::LinearizedForce back = emp::fromCoupled(P);
    for (const Vector3d& v :
        {Vector3d(0, 0, 0), Vector3d(0.3, -0.2, 1e-3), Vector3d(-1e3, 5, 7)})
    {
        const Vector3d a = emp::linearizedForce(F, v);
        const Vector3d b = emp::linearizedForce(back, v);
        for (int c = 0; c < 3; ++c)
        {
            EXPECT_EQ(a[c], b[c]) << "component " << c;
        }
    }
    EXPECT_EQ(back.Q, 0);
    EXPECT_EQ(back.B, Vector3d::Zero());

    emp::LinearizedForce magnetic = F;
    emp::addMagnetic(magnetic, 1e-6, Vector3d(0, 0, 1));
    EXPECT_FALSE(emp::toCoupled(magnetic, P));
}


// ************************************************************************* //
