/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Tests of exponentialUpdate.H and stepScheme.H: the exponential step
    against Eigen's matrix exponential of the augmented linear system
    (omega h 0 ... 1e4, beta h/m 0 ... 1e3, with and without fluid velocity
    and a force linear in time), its order for a nonlinear force, the
    relaxation of stiff drag and of gyration with drag, and the mean
    coupled force against the particle's momentum change.

\*---------------------------------------------------------------------------*/

#include "dragLaw.H"
#include "stepScheme.H"

#include <unsupported/Eigen/MatrixFunctions>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <limits>

using Eigen::Vector3d;

namespace
{

const double eps = std::numeric_limits<double>::epsilon();

const emp::StepScheme exponential{emp::StepScheme::type::exponential, 0.5};
const emp::StepScheme trapezoidal{emp::StepScheme::type::phi, 0.5};

//- The state (r, v)
emp::ParticleState state(const Vector3d& r, const Vector3d& v)
{
    emp::ParticleState s;
    s.r = r;
    s.v = v;
    return s;
}

//- One step of the scheme iterated to the fixed point of the new-time
//  linearization F1(state), as phiSchemeMotion iterates it
emp::ParticleState converged
(
    const emp::StepScheme& scheme,
    const emp::ParticleState& s0,
    const emp::LinearizedForce& F0,
    const std::function<emp::LinearizedForce(const emp::ParticleState&)>& F1,
    const double m,
    const double h
)
{
    emp::ParticleState s1 = s0;
    for (int iter = 0; iter < 200; ++iter)
    {
        const emp::ParticleState trial = scheme.step(s0, F0, F1(s1), m, h);
        const double change = (trial.v - s1.v).norm();
        s1 = trial;
        if (change <= 1e-15*std::max(s1.v.norm(), s0.v.norm()))
        {
            return s1;
        }
    }
    ADD_FAILURE() << "fixed-point iteration did not converge";
    return s1;
}

} // End anonymous namespace


// The linear ODE m dv/dt = Q v x B + beta (u - v) + f(t), dr/dt = v, with
// f linear in t from f0 to f1 over the step, is the linear system
// y' = M y of y = (v, r, 1, t): its exact step is expm(h M) y(0), taken
// from Eigen's matrix exponential. B oblique (along (1, 2, -2)/3), m = 2,
// h = 0.5. Cases: omega h in {0, 1e-8, 1e-3, 0.1, 1, 10, 100, 1e4},
// beta h/m in {0, 1e-8, 1e-3, 0.1, 1, 18, 1e3}, each with u and f zero, u
// only, u and a constant f, u and f linear in t. Errors of v1 - v0 and of
// r1 - r0 - h v0, relative to the scale |v0| + |u| + h |f|/m of the step
// (and h times it): at most 20 eps (1 + omega h + beta h/m). The factor
// is the reference's own error: a relative change eps of h turns the
// gyration's phase by eps omega h, and Eigen's scaling and squaring errs
// by about eps |h M| (at omega h = 0, beta h/m = 1e3 it is 170 times
// further from the closed form (1 - exp(-b h))/b in long double than the
// kernel, which is within 1 eps of it).
TEST(exponentialUpdate, matchesMatrixExponential)
{
    const double m = 2, h = 0.5, Q = 1.5;
    const Vector3d n(Vector3d(1, 2, -2)/3);
    const Vector3d v0(0.3, -0.7, 0.5), r0(0.1, 0.2, 0.3);
    const Vector3d uFluid(0.4, 0.1, -0.2);
    const Vector3d fConst(Vector3d(0.5, -0.3, 0.8)*m/h);
    const Vector3d fRate(Vector3d(-0.2, 0.6, 0.1)*m/h);

    double worst = 0;
    for (const double omegaH : {0.0, 1e-8, 1e-3, 0.1, 1.0, 10.0, 1e2, 1e4})
    {
        for (const double betaH : {0.0, 1e-8, 1e-3, 0.1, 1.0, 18.0, 1e3})
        {
            for (int forcing = 0; forcing < 4; ++forcing)
            {
                const Vector3d B(omegaH*m/(Q*h)*n);
                const double beta = betaH*m/h;
                const Vector3d u(forcing > 0 ? uFluid : Vector3d::Zero());
                const Vector3d f0(forcing > 1 ? fConst : Vector3d::Zero());
                const Vector3d f1(forcing > 2 ? Vector3d(f0 + fRate) : f0);

                // y' = M y, y = (v, r, 1, t)
                Eigen::Matrix<double, 8, 8> M;
                M.setZero();
                const Vector3d w(Q/m*B);
                Eigen::Matrix3d cross;
                cross << 0, w.z(), -w.y(), -w.z(), 0, w.x(), w.y(), -w.x(), 0;
                M.block<3, 3>(0, 0) =
                    cross - beta/m*Eigen::Matrix3d::Identity();
                M.block<3, 1>(0, 6) = (beta*u + f0)/m;
                M.block<3, 1>(0, 7) = (f1 - f0)/(m*h);
                M.block<3, 3>(3, 0) = Eigen::Matrix3d::Identity();
                M(7, 6) = 1;
                Eigen::Matrix<double, 8, 1> y0;
                y0 << v0, r0, 1, 0;
                const Eigen::Matrix<double, 8, 1> y1 = (h*M).exp()*y0;

                const emp::LinearizedForce F0{Q, B, beta, u, f0};
                const emp::LinearizedForce F1{Q, B, beta, u, f1};
                const emp::ExponentialIncrements d =
                    emp::exponentialIncrements(state(r0, v0), F0, F1, m, h);

                const double scale =
                    v0.norm() + u.norm() + h*std::max(f0.norm(), f1.norm())/m;
                const double errV =
                    (d.dv - (y1.segment<3>(0) - v0)).norm()/scale;
                const double errR =
                    (d.dr - (y1.segment<3>(3) - r0 - h*v0)).norm()/(h*scale);
                const double tol = 20*eps*(1 + omegaH + betaH);
                EXPECT_LE(errV, tol)
                    << "omega h " << omegaH << ", beta h/m " << betaH
                    << ", forcing " << forcing;
                EXPECT_LE(errR, tol)
                    << "omega h " << omegaH << ", beta h/m " << betaH
                    << ", forcing " << forcing;
                worst =
                    std::max(worst, std::max(errV, errR)/(1 + omegaH + betaH));
            }
        }
    }
    std::cout << "    largest error/(eps (1 + omega h + beta h/m)): "
        << worst/eps << '\n';
}


// phi_0 ... phi_3 against a long double evaluation (the Taylor series for
// |z| < 1, the recurrence from expl otherwise: 11 more bits than double),
// on rays from the negative real to the imaginary axis (Re z <= 0, as for
// any beta >= 0) at radii around the switch |z| = 2 and far from it:
// relative error at most 8 eps (e^z below 1e-300, which double cannot
// hold, counts as 0).
TEST(exponentialUpdate, phiFunctionsToRoundOff)
{
    typedef std::complex<long double> lcomplex;
    const auto reference = [](const lcomplex z, lcomplex phi[4])
    {
        if (std::abs(z) < 1)
        {
            lcomplex term(1.0L/6);
            phi[3] = term;
            for (int j = 1; j < 40; ++j)
            {
                term *= z/(long double)(j + 3);
                phi[3] += term;
            }
            phi[2] = 0.5L + z*phi[3];
            phi[1] = 1.0L + z*phi[2];
            phi[0] = 1.0L + z*phi[1];
            return;
        }
        phi[0] = std::exp(z);
        phi[1] = (phi[0] - 1.0L)/z;
        phi[2] = (phi[1] - 1.0L)/z;
        phi[3] = (phi[2] - 0.5L)/z;
    };

    double worst = 0;
    for (const double radius :
        {1e-9, 0.3, 1.0, 1.9, 1.9999999, 2.0, 2.0000001, 2.1, 5.0, 50.0, 1e4})
    {
        for (const double angle : {0.5, 0.6, 0.75, 0.9, 1.0})
        {
            const std::complex<double> z(std::polar(radius, angle*M_PI));
            std::complex<double> phi[4];
            lcomplex exact[4];
            emp::phiFunctions(z, phi);
            reference(lcomplex(z.real(), z.imag()), exact);
            for (int k = 0; k < 4; ++k)
            {
                const long double err =
                    std::abs(lcomplex(phi[k].real(), phi[k].imag()) - exact[k])
                   /std::max(std::abs(exact[k]), 1e-300L);
                EXPECT_LE(double(err), 8*eps)
                    << "k = " << k << ", z = " << z;
                worst = std::max(worst, double(err));
            }
        }
    }
    std::cout << "    largest relative error " << worst/eps << " eps\n";
}


// Order in h for a nonlinear force: an anharmonic electric field
// E(r) = -k r - c |r|^2 r (position-dependent), a drag coefficient that
// grows with the slip, beta = beta0 (1 + |u - v|/s0) (velocity-dependent),
// and an oblique B. Reference: RK4 with h = 1e-4 (error ~1e-16 of the
// state). Each step iterated to its fixed point. Errors at T = 2 for
// h = 0.1, 0.05, 0.025, 0.0125: each halving divides them by 4 (observed
// order 2 within 0.1), in v and r.
TEST(exponentialUpdate, secondOrderForNonlinearForce)
{
    const double m = 1, Q = 1, k = 4, c = 2, beta0 = 0.5, s0 = 0.5, T = 2;
    const Vector3d B(1, 2, 4), u(0.2, -0.1, 0.3);
    const auto E = [&](const Vector3d& r)
    {
        return Vector3d(-k*r - c*r.squaredNorm()*r);
    };
    const auto beta = [&](const Vector3d& v)
    {
        return beta0*(1 + (u - v).norm()/s0);
    };
    const auto F1 = [&](const emp::ParticleState& s)
    {
        return emp::LinearizedForce{Q, B, beta(s.v), u, Q*E(s.r)};
    };
    const auto accel = [&](const emp::ParticleState& s)
    {
        return Vector3d(emp::linearizedForce(F1(s), s.v)/m);
    };
    const emp::ParticleState start(state(Vector3d(0.5, -0.2, 0.1),
        Vector3d(0.1, 0.4, -0.3)));

    // Reference
    emp::ParticleState ref = start;
    const double hRef = 1e-4;
    for (long i = 0; i < std::lround(T/hRef); ++i)
    {
        const auto deriv = [&](const emp::ParticleState& s)
        {
            return state(s.v, accel(s));
        };
        const auto add =
            [](const emp::ParticleState& s, const emp::ParticleState& d,
                const double a)
            {
                return state(s.r + a*d.r, s.v + a*d.v);
            };
        const emp::ParticleState k1 = deriv(ref);
        const emp::ParticleState k2 = deriv(add(ref, k1, hRef/2));
        const emp::ParticleState k3 = deriv(add(ref, k2, hRef/2));
        const emp::ParticleState k4 = deriv(add(ref, k3, hRef));
        ref.r += hRef/6*(k1.r + 2*k2.r + 2*k3.r + k4.r);
        ref.v += hRef/6*(k1.v + 2*k2.v + 2*k3.v + k4.v);
    }

    double errV[4], errR[4];
    for (int level = 0; level < 4; ++level)
    {
        const double h = 0.1/std::pow(2.0, level);
        emp::ParticleState s = start;
        for (long i = 0; i < std::lround(T/h); ++i)
        {
            s = converged(exponential, s, F1(s), F1, m, h);
        }
        errV[level] = (s.v - ref.v).norm();
        errR[level] = (s.r - ref.r).norm();
    }
    for (int level = 1; level < 4; ++level)
    {
        const double pV = std::log2(errV[level - 1]/errV[level]);
        const double pR = std::log2(errR[level - 1]/errR[level]);
        std::cout << "    h = " << 0.1/std::pow(2.0, level) << ": error v "
            << errV[level] << " (order " << pV << "), r " << errR[level]
            << " (order " << pR << ")\n";
        EXPECT_NEAR(pV, 2, 0.1);
        EXPECT_NEAR(pR, 2, 0.1);
    }
}


// Stiff Stokes drag: a light particle, rho_p/rho_f = 0.01 (R = 0.1 mm,
// rho_p = 10, mu = 1e-3), released at rest in a flow u, with
// dt/tau_p = 18. Physics: the slip decays as exp(-18) per step, without
// changing sign. The exponential step does exactly that (per step
// |slip1| <= exp(-18) |slip0| (1 + 1e-12) + 4 eps |u|, never of opposite
// sign), while the trapezoidal rule rings with the factor
// (1 - 9)/(1 + 9) = -0.8 (to 1e-12), the defect it replaces.
TEST(exponentialUpdate, stiffDragRelaxesMonotonically)
{
    const double R = 1e-4, rhoP = 10, rhoF = 1000, mu = 1e-3;
    const double m = rhoP*4.0/3.0*M_PI*R*R*R;
    const double beta = emp::dragCoefficientBeta
    (
        emp::DragLaw(emp::DragLawType::Stokes), R, rhoF, mu, 0
    );
    const double h = 18*m/beta;
    const Vector3d u(0.1, -0.05, 0.02);
    const emp::LinearizedForce F{0, Vector3d::Zero(), beta, u,
        Vector3d::Zero()};

    for (const emp::StepScheme& scheme : {exponential, trapezoidal})
    {
        emp::ParticleState s = state(Vector3d::Zero(), Vector3d::Zero());
        for (int step = 0; step < 4; ++step)
        {
            const Vector3d slip0(s.v - u);
            s = scheme.step(s, F, F, m, h);
            const Vector3d slip1(s.v - u);
            if (scheme.scheme == emp::StepScheme::type::exponential)
            {
                EXPECT_GE(slip1.dot(slip0), 0) << "step " << step;
                EXPECT_LE
                (
                    slip1.norm(),
                    std::exp(-18.0)*slip0.norm()*(1 + 1e-12) + 4*eps*u.norm()
                ) << "step " << step;
            }
            else
            {
                EXPECT_NEAR(slip1.dot(slip0)/slip0.squaredNorm(), -0.8, 1e-12);
            }
        }
    }
}


// The same light particle with the nonlinear Chow drag at Re = 20 at the
// start (u = 0.1 m/s), beta taken at the iterate and converged, for
// dt/tau_p = 3 and 18 (tau_p = m/(6 pi mu R), Stokes): Chow's beta is at
// least Stokes' and falls with the slip, so the slip decays at least as
// fast as exp(-dt/tau_p) per step and never changes sign:
// 0 <= slip1/slip0 <= exp(-dt/tau_p), down to the round-off of v,
// 4 eps |u|.
TEST(exponentialUpdate, stiffNonlinearDragRelaxes)
{
    const double R = 1e-4, rhoP = 10, rhoF = 1000, mu = 1e-3;
    const double m = rhoP*4.0/3.0*M_PI*R*R*R;
    const emp::DragLaw chow(emp::DragLawType::Chow);
    const double tau = m/(6*M_PI*mu*R);
    const Vector3d u(0.1, 0, 0);
    const auto F1 = [&](const emp::ParticleState& s)
    {
        const double beta =
            emp::dragCoefficientBeta(chow, R, rhoF, mu, (u - s.v).norm());
        return emp::LinearizedForce{0, Vector3d::Zero(), beta, u,
            Vector3d::Zero()};
    };
    ASSERT_NEAR(emp::reynoldsNumber(R, rhoF, u.norm(), mu), 20, 1e-12);

    for (const double dtByTau : {3.0, 18.0})
    {
        const double h = dtByTau*tau;
        emp::ParticleState s = state(Vector3d::Zero(), Vector3d::Zero());
        for (int step = 0; step < 4; ++step)
        {
            const double slip0 = s.v.x() - u.x();
            s = converged(exponential, s, F1(s), F1, m, h);
            const double slip1 = s.v.x() - u.x();
            std::cout << "    dt/tau " << dtByTau << ", step " << step
                << ": slip " << slip0 << " -> " << slip1 << '\n';
            const double floor = 4*eps*u.norm();
            EXPECT_GE(slip1/slip0, -floor/std::abs(slip0)) << "step " << step;
            EXPECT_LE
            (
                std::abs(slip1), std::exp(-dtByTau)*std::abs(slip0) + floor
            ) << "step " << step;
            if (std::abs(slip1) <= floor)
            {
                break;
            }
        }
    }
}


// Gyration with drag at omega h = 1e4 (B oblique). Physics: the velocity
// across and along B decays by exp(-beta h/m) per step. With beta h/m =
// 0.01 over 10 steps the exponential step keeps |v| = exp(-0.01 n) |v0|
// to 1e-11 relative (the round-off of the input force along B, eps omega h
// |v|); with beta h/m = 45, where the trapezoidal rule keeps
// |1 - (beta + i omega) h/2m|/|1 + (beta + i omega) h/2m| = 0.9999982 of
// the gyration per step (checked to 1e-12), one step leaves at most
// exp(-45) |v0| + 4 eps (1 + omega/b) |v0|, b = beta/m: the round-off
// eps omega m |v0| of the force along B, damped by phi_1(-45) = 1/45.
TEST(exponentialUpdate, gyrationWithDragDecaysAtAnyOmegaH)
{
    const double m = 1, Q = 1, h = 1;
    const Vector3d B(Vector3d(2, -1, 2)/3*1e4);
    const Vector3d v0(0.6, 0.8, -0.3);

    for (const double betaH : {0.01, 45.0})
    {
        const emp::LinearizedForce F{Q, B, betaH*m/h, Vector3d::Zero(),
            Vector3d::Zero()};
        emp::ParticleState s = state(Vector3d::Zero(), v0);
        const int nSteps = betaH < 1 ? 10 : 1;
        for (int step = 0; step < nSteps; ++step)
        {
            s = exponential.step(s, F, F, m, h);
        }
        if (betaH < 1)
        {
            EXPECT_NEAR
            (
                s.v.norm(), std::exp(-betaH*nSteps)*v0.norm(),
                1e-11*v0.norm()
            );
        }
        else
        {
            EXPECT_LE
            (
                s.v.norm(),
                (std::exp(-45.0) + 4*eps*(1 + 1e4/45))*v0.norm()
            );
            std::cout << "    omega h 1e4, beta h/m 45: |v1|/|v0| = "
                << s.v.norm()/v0.norm() << '\n';

            const Vector3d e(B.normalized());
            const Vector3d across0(v0 - e.dot(v0)*e);
            const emp::ParticleState t =
                trapezoidal.step(state(Vector3d::Zero(), v0), F, F, m, h);
            const Vector3d across1(t.v - e.dot(t.v)*e);
            const std::complex<double> z(45, 1e4);
            EXPECT_NEAR
            (
                across1.norm()/across0.norm(),
                std::abs(1.0 - 0.5*z)/std::abs(1.0 + 0.5*z), 1e-12
            );
        }
    }
}


// Momentum exchanged with the fluid (Eq. 6.6): over one step the mean of
// the coupled force (drag), times h, plus the mean of the rest (Lorentz)
// is the particle's momentum change m (v1 - v0), to round-off; with drag
// alone the drag's mean is m (v1 - v0)/h. For beta and u fixed the drag's
// mean is beta (u - (r1 - r0)/h), the closed-form impulse. Both schemes,
// stiff and gentle cases, with the coefficients fixed and with the end's
// differing from the start's (beta x 1.3, B x 0.8 turned, E and u
// changed: the implicit L1 - L0 path); tolerance 8 eps (1 + beta h/m +
// omega h) of the momentum scale m (|v0| + |u| + h |Q E|/m).
TEST(exponentialUpdate, meanCoupledForceIsTheMomentumChange)
{
    const double m = 0.7, Q = 1.3, h = 0.2;
    const Vector3d v0(0.3, -0.2, 0.6), u(-0.1, 0.5, 0.2), E(0.4, -0.3, 1);
    const Vector3d e(Vector3d(1, 3, -2).normalized());
    const Vector3d e1(Vector3d(1, 2, -2).normalized());

    for (const emp::StepScheme& scheme : {exponential, trapezoidal})
    {
        for (const double omegaH : {0.0, 0.5, 1e3})
        {
            for (const double betaH : {0.1, 18.0})
            {
                for (const bool varying : {false, true})
                {
                    const Vector3d B(omegaH*m/(Q*h)*e);
                    const double beta = betaH*m/h;
                    const emp::LinearizedForce drag0{0, Vector3d::Zero(), beta,
                        u, Vector3d::Zero()};
                    const emp::LinearizedForce lorentz0{Q, B, 0,
                        Vector3d::Zero(), Q*E};
                    const emp::LinearizedForce drag1
                    (
                        varying
                      ? emp::LinearizedForce{0, Vector3d::Zero(), 1.3*beta,
                            Vector3d(u + Vector3d(0.1, 0, -0.1)),
                            Vector3d::Zero()}
                      : drag0
                    );
                    const emp::LinearizedForce lorentz1
                    (
                        varying
                      ? emp::LinearizedForce{Q, Vector3d(0.8*B.norm()*e1), 0,
                            Vector3d::Zero(), Q*Vector3d(E + Vector3d(0, 1, 0))}
                      : lorentz0
                    );
                    emp::LinearizedForce total0(lorentz0), total1(lorentz1);
                    emp::addDrag(total0, drag0.beta, drag0.u);
                    emp::addDrag(total1, drag1.beta, drag1.u);

                    const emp::ParticleState s0 = state(Vector3d(1, 2, 3), v0);
                    const emp::ParticleState s1 =
                        scheme.step(s0, total0, total1, m, h);
                    const Vector3d meanDrag = scheme.meanForce
                    (
                        s0, s1, total0, total1, drag0, drag1, m, h
                    );
                    const Vector3d meanRest = scheme.meanForce
                    (
                        s0, s1, total0, total1, lorentz0, lorentz1, m, h
                    );
                    const double scale =
                        m*(v0.norm() + u.norm() + h*Q*E.norm()/m);
                    const double tol = 8*eps*(1 + betaH + omegaH)*scale;
                    const std::string what =
                        (scheme.scheme == emp::StepScheme::type::phi
                            ? "phi" : "exponential")
                      + std::string(", omega h ") + std::to_string(omegaH)
                      + ", beta h/m " + std::to_string(betaH)
                      + (varying ? ", varying" : ", fixed");
                    EXPECT_LE
                    (
                        (h*(meanDrag + meanRest) - m*(s1.v - v0)).norm(), tol
                    ) << what;

                    // Drag alone
                    const emp::ParticleState d1 =
                        scheme.step(s0, drag0, drag1, m, h);
                    const Vector3d dragAlone = scheme.meanForce
                    (
                        s0, d1, drag0, drag1, drag0, drag1, m, h
                    );
                    EXPECT_LE
                    (
                        (h*dragAlone - m*(d1.v - v0)).norm(), tol
                    ) << what;
                    if
                    (
                        scheme.scheme == emp::StepScheme::type::exponential
                     && !varying
                    )
                    {
                        EXPECT_LE
                        (
                            (meanDrag - beta*(u - (s1.r - s0.r)/h)).norm(),
                            tol/h + beta*8*eps*s0.r.norm()/h
                        ) << what;
                    }
                }
            }
        }
    }
}


// The phi choice of StepScheme is the phi-scheme itself, bit for bit (the
// default of the dynamic motion must not change its results).
TEST(exponentialUpdate, phiChoiceIsParticleUpdate)
{
    const emp::LinearizedForce F{1.2, Vector3d(0.3, -2, 5), 0.8,
        Vector3d(0.1, 0.2, 0.3), Vector3d(-1, 0.5, 2)};
    const emp::ParticleState s0 = state(Vector3d(1, 2, 3), Vector3d(4, 5, 6));
    const emp::LinearizedForce F0{0.5, Vector3d(0.2, 1, -3), 0.4,
        Vector3d(0, 0.1, 0.2), Vector3d(0.7, -0.3, 0.2)};
    for (const double phi : {0.0, 0.5, 0.8, 1.0})
    {
        const emp::StepScheme scheme{emp::StepScheme::type::phi, phi};
        const emp::ParticleState a = scheme.step(s0, F0, F, 1.5, 0.1);
        const emp::ParticleState b = emp::particleUpdate
        (
            s0, emp::linearizedForce(F0, s0.v), F, 1.5, 0.1, phi
        );
        for (int d = 0; d < 3; ++d)
        {
            EXPECT_EQ(a.v[d], b.v[d]);
            EXPECT_EQ(a.r[d], b.r[d]);
        }
    }
}


// ************************************************************************* //
