/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    The adaptive time-step control of the staggered fluid-particle iteration,
    Sec. 4.1 and 7.3 (doc/numerics.md Sec. 5). After iterate K of a step of
    size dt, with w_K the iteration error and w_0 the error of the first
    iterate:

        Z_K      = w_K/TOL
        Lambda_K = (TOL/w_0)^(1/(p K_d)) / (w_K/w_0)^(1/(p K))    Eq. (7.14)

        Z_K <= 1            accept; next dt = min(Lambda_K dt, dtMax)
        Z_K > 1, K < K_d    iterate again
        Z_K > 1, K = K_d    restart the step from t with Lambda_K dt

    Lambda_K is the step-size ratio that, for a contraction
    w_K = w_0 rho^(K-1) whose constant scales with dt^p, would reach TOL
    in exactly K_d iterates.

    Guards the paper leaves open (all documented, none gives a NaN):
      - w_0 = 0 or w_K = 0 (an exact iterate, e.g. nothing moves): the
        step is accepted and Lambda = growthMax;
      - Lambda is clipped to [shrinkMin, growthMax] (defaults 0.2, 2):
        an early, lucky iterate cannot blow dt up, nor a single bad one
        collapse it; a restart shrinks dt by at least restartMax (0.9), so
        restarts cannot crawl towards Z = 1 in tiny steps;
      - a w_K that is not finite (a diverged iterate) restarts with
        shrinkMin;
      - a restart whose new dt would fall below dtMin fails: decision
        'fail', for the caller to stop with a clear error instead of
        grinding.

    The ladder (onLadder, doc/numerics.md Sec. 16): with ladder = N > 0
    every step size is a rung dtMax 2^(-n/N), so that the round-off of w_K
    (a parallel sum's order) cannot reach dt: the verdict's dt is replaced
    by the largest rung at or below it, and a step grows only when that dt
    clears the next rung up by ladderHysteresis of a rung. A step is at
    most 2^((1 + ladderHysteresis)/N) below the one Eq. (7.14) asked for,
    never above it.

Usage
    \verbatim
    emp::StepControlCoeffs c;   // tol, Kd, p, dtMax, dtMin, ladder, ...
    int rung = emp::rungBelow(c, dt);   // with c.ladder > 0
    emp::StepVerdict v = emp::stepVerdict(c, w0, wK, K, dt);
    v = emp::onLadder(c, v, rung);  // c.ladder > 0: dt on the ladder
    switch (v.decision) { case emp::StepDecision::accept: ... }
    \endverbatim

Reference
    T. I. Zohdi, Embedded electromagnetically sensitive particle motion in
    functionalized fluids, Comp. Part. Mech. 1 (2014) 27-45, Eq. (7.14).

\*---------------------------------------------------------------------------*/

#ifndef emp_stepControl_H
#define emp_stepControl_H

#include <algorithm>
#include <cmath>

namespace emp
{

struct StepControlCoeffs
{
    //- Tolerance TOL of the iteration error w_K, > 0
    double tol = 1e-3;

    //- Desired number of iterates K_d, >= 1
    int Kd = 10;

    //- Order p of the error's dependence on dt, > 0
    double p = 2;

    //- Upper bound dt_lim of the time step
    double dtMax = 1;

    //- Floor of the time step: a restart below it fails
    double dtMin = 1e-12;

    //- Largest and smallest factor applied to dt per decision
    double growthMax = 2;
    double shrinkMin = 0.2;

    //- Largest factor of a restart: a restart shrinks dt at least this much
    double restartMax = 0.9;

    //- Rungs of the step-size ladder per factor 2: every step a rung
    //  dtMax 2^(-n/ladder), n = 0, 1, ... (onLadder); 0: dt as Eq. (7.14)
    //  gives it
    int ladder = 0;

    //- The fraction of a rung a step must clear before it grows a rung
    double ladderHysteresis = 0.25;
};


enum class StepDecision { accept, iterate, restart, fail };


struct StepVerdict
{
    StepDecision decision;

    //- Z_K = w_K/TOL
    double Z;

    //- Lambda_K of Eq. (7.14) after the guards
    double Lambda;

    //- The next step size (accept), the new size (restart, fail), or dt
    double dt;
};


//- Lambda_K of Eq. (7.14) for w0, wK > 0, unclipped
inline double stepRatio
(
    const double tol,
    const double w0,
    const double wK,
    const int K,
    const int Kd,
    const double p
)
{
    return
        std::pow(tol/w0, 1/(p*Kd))/std::pow(wK/w0, 1/(p*K));
}


//- The decision after iterate K (1-based) of a step of size dt
inline StepVerdict stepVerdict
(
    const StepControlCoeffs& c,
    const double w0,
    const double wK,
    const int K,
    const double dt
)
{
    StepVerdict v{StepDecision::iterate, wK/c.tol, c.growthMax, dt};

    if (!std::isfinite(wK) || !std::isfinite(w0))
    {
        v.Z = HUGE_VAL;
        v.Lambda = c.shrinkMin;
    }
    else if (w0 > 0 && wK > 0)
    {
        v.Lambda = std::min
        (
            c.growthMax,
            std::max(c.shrinkMin, stepRatio(c.tol, w0, wK, K, c.Kd, c.p))
        );
    }

    if (v.Z <= 1)
    {
        v.decision = StepDecision::accept;
        v.dt = std::min(v.Lambda*dt, c.dtMax);
    }
    else if (K < c.Kd && std::isfinite(v.Z))
    {
        v.decision = StepDecision::iterate;
        v.dt = dt;
    }
    else
    {
        // Eq. (7.14) gives Lambda < 1 here (w_K > TOL), but as w_K/TOL -> 1
        // it tends to 1: without restartMax a w_K that falls more slowly
        // with dt than dt^p approaches Z = 1 in many tiny restarts
        v.Lambda = std::min(v.Lambda, c.restartMax);
        v.dt = std::min(v.Lambda*dt, c.dtMax);
        v.decision =
            v.dt < c.dtMin ? StepDecision::fail : StepDecision::restart;
    }
    return v;
}

//- The verdict on a step once the particles' own iteration is heard
//  (doc/numerics.md Sec. 5.3): particleRatio is the dt ratio their
//  iteration asks for (Eq. 7.14 on the slowest particle), converged
//  whether every particle converged. A particle iteration that did not
//  converge rejects the step at once (iterating the fluid again cannot
//  help it); otherwise the next or restarted step is the smaller of the
//  two ratios. Without the staggered iteration pass the fluid verdict as
//  an accept at dt with Lambda = growthMax.
inline StepVerdict withParticles
(
    const StepControlCoeffs& c,
    StepVerdict v,
    const double particleRatio,
    const bool converged,
    const double dt
)
{
    const double ratio =
        std::isfinite(particleRatio)
      ? std::min(c.growthMax, std::max(c.shrinkMin, particleRatio))
      : c.shrinkMin;
    if (!converged)
    {
        v.decision = StepDecision::restart;
        v.Lambda = std::min(ratio, c.restartMax);
    }
    else if (v.decision == StepDecision::iterate)
    {
        return v;
    }
    else
    {
        v.Lambda = std::min(v.Lambda, ratio);
    }
    v.dt = std::min(v.Lambda*dt, c.dtMax);
    if (v.decision != StepDecision::accept)
    {
        v.decision =
            v.dt < c.dtMin ? StepDecision::fail : StepDecision::restart;
    }
    return v;
}


//- Rung n of the ladder: dtMax 2^(-n/ladder)
inline double ladderValue(const StepControlCoeffs& c, const int n)
{
    return c.dtMax*std::exp2(-double(n)/c.ladder);
}


//- The rung of the largest ladder value at or below dt (a dt within 1e-9
//  of a rung of it, e.g. a growth by exactly 2, is that rung); 0 for dt >=
//  dtMax
inline int rungBelow(const StepControlCoeffs& c, const double dt)
{
    const double x =
        dt > 0 ? c.ladder*std::log2(c.dtMax/dt) : double(c.ladder)*2048;
    return int(std::max(0.0, std::ceil(std::min(x, 1e6) - 1e-9)));
}


//- The rung of a step asking for dt, from the rung 'current' of the step
//  before: the rung at or below dt when that is current or smaller (the
//  accuracy Eq. 7.14 asks for); a larger one only when dt clears the rung
//  above current by the hysteresis (or reaches dtMax, to which the verdict
//  clips it), so that a dt hovering at that rung settles on one side of it
inline int nextRung
(
    const StepControlCoeffs& c,
    const double dt,
    const int current
)
{
    const int below = rungBelow(c, dt);
    if (below >= current)
    {
        return below;
    }
    // At the top the verdict's dt is clipped to dtMax: reaching it is
    // clearing rung 0
    const double threshold = std::min
    (
        ladderValue(c, current - 1)*std::exp2(c.ladderHysteresis/c.ladder),
        c.dtMax
    );
    return dt >= threshold ? below : current;
}


//- The verdict with its step on the ladder, for ladder > 0 (accept,
//  restart; iterate and fail unchanged); 'rung' the rung of the step before,
//  updated. A restarted step on the ladder below dtMin fails.
inline StepVerdict onLadder
(
    const StepControlCoeffs& c,
    StepVerdict v,
    int& rung
)
{
    if
    (
        c.ladder <= 0
     || v.decision == StepDecision::iterate
     || v.decision == StepDecision::fail
    )
    {
        return v;
    }
    const int n = nextRung(c, v.dt, rung);
    v.dt = ladderValue(c, n);
    if (v.decision == StepDecision::restart && v.dt < c.dtMin)
    {
        v.decision = StepDecision::fail;
        return v;
    }
    rung = n;
    return v;
}

} // End namespace emp

#endif

// ************************************************************************* //
