/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    The phi-scheme step of one particle of mass m from t to t + dt,
    0 <= phi <= 1 (phi = 0.5 trapezoidal), Eqs. (5.11)-(5.13):

        v1 = v0 + dt/m (phi F(t + dt) + (1 - phi) F(t)),     Eq. (5.11)
        r1 = r0 + dt (phi v1 + (1 - phi) v0).                Eq. (5.12)

    The new-time force is split into the parts linear in v1 and the rest,

        F(t + dt) = Q v1 x B + beta (u - v1) + Fexplicit,

    where B, beta (the drag coefficient of dragLaw.H), the fluid velocity u
    and Fexplicit (Q E, magnetization, pair forces, ...) are evaluated at
    the current iterate of the new state and do not depend on v1 (Picard
    linearization). v1 then solves the 3x3 linear system

        (m + dt phi beta) v1 + dt phi Q B x v1
            = m v0 + dt (1 - phi) F(t) + dt phi (beta u + Fexplicit),

    solved for the increment dv = v1 - v0, which keeps the round-off
    relative to dv rather than to v0:

        (a I + [c]x) dv = dt ((1 - phi) F(t) + phi F1(v0)),
        a = m + dt phi beta > 0 (m > 0, beta >= 0),  c = dt phi Q B,

    F1(v0) the split new-time force at the old velocity. The matrix is
    inverted in closed form: for a > 0 and s = c/a,

        (a I + [c]x)^-1 = (I - [s]x + s s^T) / (a (1 + s.s)),

    which exists for every c, so that stability does not depend on
    omega dt, doc/numerics.md Sec. 2. With phi = 0.5, uniform B and no
    other force the step is the Cayley transform of dt Q B/(2 m): it
    rotates v and conserves |v| exactly. In floating point the input F(t)
    carries a round-off of eps |F(t)| ~ eps omega m |v| in every direction;
    along B the solve passes it on undamped, so for large omega dt a step
    is accurate to eps omega dt relative, not eps (zero for B along a
    coordinate axis, where the cross product has no round-off along B).

    F(t), the total force at the old time, is an input; once the iteration
    over a step has converged, linearizedForce(F1, v1) is F(t) of the next.

Reference
    T. I. Zohdi, Embedded electromagnetically sensitive particle motion in
    functionalized fluids, Comp. Part. Mech. 1 (2014) 27-45.

\*---------------------------------------------------------------------------*/

#ifndef emp_particleUpdate_H
#define emp_particleUpdate_H

#include <Eigen/Dense>

namespace emp
{

//- Position and velocity of a particle
struct ParticleState
{
    Eigen::Vector3d r;
    Eigen::Vector3d v;
};


//- New-time force F(v1) = Q v1 x B + beta (u - v1) + Fexplicit, its
//  coefficients frozen at the current iterate
struct LinearizedForce
{
    //- Charge
    double Q;

    //- Magnetic flux density
    Eigen::Vector3d B;

    //- Drag coefficient, F_drag = beta (u - v)
    double beta;

    //- Fluid velocity at the particle
    Eigen::Vector3d u;

    //- The part of the force that does not depend on v1
    Eigen::Vector3d Fexplicit;
};


//- The zero force, to accumulate the parts into
inline LinearizedForce noForce()
{
    return
    {
        0, Eigen::Vector3d::Zero(), 0, Eigen::Vector3d::Zero(),
        Eigen::Vector3d::Zero()
    };
}


//- A linearized force without a magnetic part, F(v1) = beta (u - v1) +
//  Fexplicit: the coupled force, the part that reacts on the fluid
//  (Eq. 6.6; drag is the one coupled force). Two of them are kept per
//  particle in a two-way coupled step, 56 B each against 88
struct CoupledForce
{
    double beta;
    Eigen::Vector3d u;
    Eigen::Vector3d Fexplicit;
};


//- The coupled force of a linearization that has no magnetic part
//  (Q = 0, as noForce() plus drag parts leaves it); false if it has one
inline bool toCoupled(const LinearizedForce& F, CoupledForce& P)
{
    P = {F.beta, F.u, F.Fexplicit};
    return F.Q == 0;
}


//- The coupled force as a linearized force (Q = 0, B = 0)
inline LinearizedForce fromCoupled(const CoupledForce& P)
{
    return {0, Eigen::Vector3d::Zero(), P.beta, P.u, P.Fexplicit};
}


//- Add a drag-like part beta (u - v), beta >= 0: exactly (beta, u) when
//  it is the first such part, else the coefficients add and u becomes
//  their beta-weighted mean, so that the sum of the parts is kept
inline void addDrag
(
    LinearizedForce& F,
    const double beta,
    const Eigen::Vector3d& u
)
{
    if (F.beta == 0)
    {
        F.beta = beta;
        F.u = u;
        return;
    }
    const double sum = F.beta + beta;
    F.u = (F.beta*F.u + beta*u)/sum;
    F.beta = sum;
}


//- Value of the linearized force at velocity v
inline Eigen::Vector3d linearizedForce
(
    const LinearizedForce& F,
    const Eigen::Vector3d& v
)
{
    // Without a magnetic part (Q = 0) the cross product is not formed:
    // the same value, to the sign of a zero component
    if (F.Q == 0)
    {
        return F.beta*(F.u - v) + F.Fexplicit;
    }
    return F.Q*v.cross(F.B) + F.beta*(F.u - v) + F.Fexplicit;
}


//- Solution y of a y + c x y = rhs for a > 0, in closed form
inline Eigen::Vector3d solveShiftedCross
(
    const double a,
    const Eigen::Vector3d& c,
    const Eigen::Vector3d& rhs
)
{
    if (c[0] == 0 && c[1] == 0 && c[2] == 0)
    {
        // No cross term (no magnetic part): the same, to the sign of a
        // zero component, without the three divisions of c/a
        return rhs/a;
    }
    const Eigen::Vector3d s(c/a);

    return (rhs - s.cross(rhs) + s.dot(rhs)*s)/(a*(1.0 + s.squaredNorm()));
}


//- The phi-scheme step from state0 with old-time force F0 and the
//  linearized new-time force F1, Eqs. (5.11), (5.12)
inline ParticleState particleUpdate
(
    const ParticleState& state0,
    const Eigen::Vector3d& F0,
    const LinearizedForce& F1,
    const double m,
    const double dt,
    const double phi
)
{
    const Eigen::Vector3d rhs
    (
        dt*((1.0 - phi)*F0 + phi*linearizedForce(F1, state0.v))
    );
    const Eigen::Vector3d dv
    (
        solveShiftedCross(m + dt*phi*F1.beta, dt*phi*F1.Q*F1.B, rhs)
    );

    ParticleState state1;
    state1.v = state0.v + dv;                           // Eq. (5.11)
    state1.r = state0.r + dt*(state0.v + phi*dv);       // Eq. (5.12)

    return state1;
}

} // End namespace emp

#endif

// ************************************************************************* //
