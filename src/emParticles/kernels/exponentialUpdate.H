/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    The exponential step of one particle of mass m from t to t + h: the part
    of the force that is linear in v, L v = Q v x B - beta v, is integrated
    exactly, the rest as a force linear in time between the two ends of the
    step (an exponential trapezoidal rule, doc/numerics.md Sec. 7).

    The forces are linearized as for the phi-scheme (particleUpdate.H),
    F(v) = Q v x B + beta (u - v) + Fexplicit, at the step's start (F0,
    linear part L0) and at the current iterate of its end (F1, L1). Write
    m dv/dt = L0 v + N(t) and take N linear in time between
    N0 = F0(v0) - L0 v0 and N1 = F1(v1) - L0 v1 (implicit in v1 through
    L1 - L0, which vanishes for fixed fields). The exact solution of that
    ODE, with A = L0/m and the phi-functions phi_0(z) = e^z,
    phi_{k+1}(z) = (phi_k(z) - 1/k!)/z, is

        dv = v1 - v0 = h/m (phi_1(hA) F0(v0) + phi_2(hA) (N1 - N0)),
        dr = r1 - r0 - h v0 = h^2/m (phi_2(hA) F0(v0) + phi_3(hA) (N1 - N0)),
        N1 - N0 = F1(v0) - F0(v0) + (L1 - L0) dv,

    the first a 3x3 linear system for dv, I - h/m phi_2(hA) (L1 - L0),
    which is the identity for fixed fields and close to it otherwise.

    The step is exact for v x B and linear drag with B, beta and u constant
    and a remaining force linear in t, for any omega h and beta h/m: the
    gyration and the slip decay by exp(-beta h/m) per step and never change
    sign. It is second order in h for forces that depend smoothly on
    position, time or (through beta) on v, once iterated to the fixed point
    of the new-time linearization as the phi-scheme is; for h A -> 0 it is
    the trapezoidal rule. Freezing L at the start (not at the iterate) keeps
    a drag coefficient that falls as a stiff slip decays (Chow's law) from
    overshooting: the slip relaxes with exp(-beta(t) h/m), not through a
    linear interpolation of the stiff force.

    phi_k(hA) in closed form (Rodrigues): A has the real eigenvalue -b,
    b = beta/m, along e = omega/|omega|, omega = Q B/m, and acts on the
    plane across e as the complex number lambda = -b + i w, w = |omega|,
    with i the quarter turn y -> y x e. Hence, for any function f,

        f(hA) y = f(-hb) (e.y) e + Re f(h lambda) (y - (e.y) e)
                + Im f(h lambda) y x e,

    and for B = 0 simply f(-hb) y. The phi_k of a complex argument z are
    summed as their Taylor series for |z| < 2 (phi_3 to round-off in 24
    terms, phi_2, phi_1, phi_0 by the recurrence backwards), else by the
    recurrence forwards from e^z, which then cancels no leading digits: so
    the increments dv and dr are accurate to round-off for omega h and
    beta h/m from 0 to 1e4 and beyond. Like the phi-scheme, the step passes
    the round-off of F0 along B (eps omega m |v| at large omega) on
    undamped when beta = 0.

    The mean over the step of a part P of the force whose linear part is a
    part of L (e.g. the drag, which reacts on the fluid) follows from the
    same trajectory: integrating P = L0_P v + N_P(t) over the step,

        (1/h) int P dt = L0_P (dr - h dv/2)/h + (P0(v0) + P1(v1))/2,

    so that for drag with fixed beta and u it is beta (u - (r1 - r0)/h),
    and for the total force m dv/h: the fluid receives what the particle
    loses.

\*---------------------------------------------------------------------------*/

#ifndef emp_exponentialUpdate_H
#define emp_exponentialUpdate_H

#include "particleUpdate.H"
#include <complex>

namespace emp
{

//- phi_0 ... phi_3 of the complex argument z (see the header comment)
inline void phiFunctions
(
    const std::complex<double> z,
    std::complex<double> phi[4]
)
{
    if (std::abs(z) < 2)
    {
        // phi_3(z) = sum_j z^j/(j + 3)!: for |z| < 2 the terms after j = 23
        // add less than 2^24/27! = 1.5e-21, |phi_3| being above 0.1
        std::complex<double> term(1.0/6.0);
        phi[3] = term;
        for (int j = 1; j < 24; ++j)
        {
            term *= z/double(j + 3);
            phi[3] += term;
        }
        phi[2] = 0.5 + z*phi[3];
        phi[1] = 1.0 + z*phi[2];
        phi[0] = 1.0 + z*phi[1];
        return;
    }
    phi[0] = std::exp(z);
    phi[1] = (phi[0] - 1.0)/z;
    phi[2] = (phi[1] - 1.0)/z;
    phi[3] = (phi[2] - 0.5)/z;
}


//- phi_k(h A), k = 0 ... 3, for A y = (Q y x B - beta y)/m, to apply to
//  vectors
class LinearPropagator
{
    //- phi_k(-h beta/m): along B
    std::complex<double> along_[4];

    //- phi_k(h (-beta/m + i |omega|)): across B
    std::complex<double> across_[4];

    //- Unit vector of omega = Q B/m, zero for Q B = 0
    Eigen::Vector3d e_;

public:

    LinearPropagator
    (
        const double Q,
        const Eigen::Vector3d& B,
        const double beta,
        const double m,
        const double h
    )
    {
        const Eigen::Vector3d omega(Q/m*B);
        const double w = omega.norm();
        e_ = w > 0 ? Eigen::Vector3d(omega/w) : Eigen::Vector3d::Zero();
        phiFunctions(-h*beta/m, along_);
        phiFunctions(std::complex<double>(-h*beta/m, h*w), across_);
    }

    //- phi_k(h A) y
    Eigen::Vector3d apply(const int k, const Eigen::Vector3d& y) const
    {
        const double yAlong = e_.dot(y);
        return
            along_[k].real()*yAlong*e_
          + across_[k].real()*(y - yAlong*e_)
          + across_[k].imag()*y.cross(e_);
    }

    //- phi_k(h A) as a matrix
    Eigen::Matrix3d matrix(const int k) const
    {
        const Eigen::Matrix3d ee(e_*e_.transpose());
        Eigen::Matrix3d crossE;             // y -> y x e
        crossE <<
                0,  e_.z(), -e_.y(),
          -e_.z(),       0,  e_.x(),
           e_.y(), -e_.x(),       0;
        return
            along_[k].real()*ee
          + across_[k].real()*(Eigen::Matrix3d::Identity() - ee)
          + across_[k].imag()*crossE;
    }
};


//- The matrix of the linear part v -> Q v x B - beta v of F
inline Eigen::Matrix3d linearPart(const LinearizedForce& F)
{
    const Eigen::Vector3d c(F.Q*F.B);
    Eigen::Matrix3d L;                      // v -> v x c - beta v
    L <<
        -F.beta,     c.z(),    -c.y(),
         -c.z(),   -F.beta,     c.x(),
          c.y(),    -c.x(),   -F.beta;
    return L;
}


//- The increments of an exponential step: dv = v1 - v0 and the
//  displacement beyond the old velocity's, dr = r1 - r0 - h v0
struct ExponentialIncrements
{
    Eigen::Vector3d dv;
    Eigen::Vector3d dr;
};


//- The increments of the exponential step from state0 with the force F0
//  linearized at the start and F1 at the iterate
inline ExponentialIncrements exponentialIncrements
(
    const ParticleState& state0,
    const LinearizedForce& F0,
    const LinearizedForce& F1,
    const double m,
    const double h
)
{
    const LinearPropagator P(F0.Q, F0.B, F0.beta, m, h);
    const Eigen::Vector3d F00(linearizedForce(F0, state0.v));
    const Eigen::Vector3d dF(linearizedForce(F1, state0.v) - F00);
    const Eigen::Matrix3d dL(linearPart(F1) - linearPart(F0));

    ExponentialIncrements d;
    d.dv = h/m*(P.apply(1, F00) + P.apply(2, dF));
    if (!dL.isZero(0))
    {
        const Eigen::Matrix3d M
        (
            Eigen::Matrix3d::Identity() - h/m*P.matrix(2)*dL
        );
        d.dv = M.partialPivLu().solve(d.dv);
    }
    d.dr = h*h/m*(P.apply(2, F00) + P.apply(3, dF + dL*d.dv));

    return d;
}


//- The exponential step from state0 with the force F0 linearized at the
//  start and F1 at the iterate (see the header comment)
inline ParticleState exponentialUpdate
(
    const ParticleState& state0,
    const LinearizedForce& F0,
    const LinearizedForce& F1,
    const double m,
    const double h
)
{
    const ExponentialIncrements d(exponentialIncrements(state0, F0, F1, m, h));

    ParticleState state1;
    state1.v = state0.v + d.dv;
    state1.r = state0.r + (h*state0.v + d.dr);

    return state1;
}


//- Mean over the exponential step from state0 to state1 of a part P of
//  the force, P0 linearized at the start and P1 at the iterate, whose
//  linear parts are parts of F0's and F1's; d the step's increments
inline Eigen::Vector3d exponentialMeanForce
(
    const ParticleState& state0,
    const ParticleState& state1,
    const ExponentialIncrements& d,
    const LinearizedForce& P0,
    const LinearizedForce& P1,
    const double h
)
{
    return
        linearPart(P0)*(d.dr - 0.5*h*d.dv)/h
      + 0.5*(linearizedForce(P0, state0.v) + linearizedForce(P1, state1.v));
}

} // End namespace emp

#endif

// ************************************************************************* //
