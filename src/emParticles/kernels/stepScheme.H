/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    The per-particle step a dynamic motion takes, chosen at run time: the
    phi-scheme of Eqs. (5.11)-(5.13) (particleUpdate.H) or the exponential
    step (exponentialUpdate.H), behind one interface. Both take the force
    linearized at the step's start, F0, and at the current iterate of its
    end, F1 (emp::LinearizedForce):

        step()       the new state;
        meanForce()  the mean over the step, on the step's own trajectory,
                     of a part P of the force (the coupled part, whose
                     impulse the fluid receives): phi P1(v1) + (1 - phi)
                     P0(v0) for the phi-scheme, the exact integral for the
                     exponential step. For P the total force it is
                     m (v1 - v0)/h in both, so the fluid gains exactly what
                     the particles lose.

Usage
    \verbatim
    const emp::StepScheme scheme{emp::StepScheme::type::exponential, 0.5};
    const emp::ParticleState s1 = scheme.step(s0, F0, F1, m, h);
    const Eigen::Vector3d mean =
        scheme.meanForce(s0, s1, F0, F1, P0, P1, m, h);
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef emp_stepScheme_H
#define emp_stepScheme_H

#include "particleUpdate.H"
#include "exponentialUpdate.H"

namespace emp
{

struct StepScheme
{
    enum class type { phi, exponential };

    //- Which step
    type scheme;

    //- The phi-scheme's weight (not used by the exponential step)
    double phi;

    //- The state at t + h
    ParticleState step
    (
        const ParticleState& state0,
        const LinearizedForce& F0,
        const LinearizedForce& F1,
        const double m,
        const double h
    ) const
    {
        return
            scheme == type::phi
          ? particleUpdate
            (
                state0, linearizedForce(F0, state0.v), F1, m, h, phi
            )
          : exponentialUpdate(state0, F0, F1, m, h);
    }

    //- Mean over the step from state0 to state1 (= step(state0, F0, F1,
    //  m, h)) of the part P of the force, P0 linearized at the start and
    //  P1 at the iterate
    Eigen::Vector3d meanForce
    (
        const ParticleState& state0,
        const ParticleState& state1,
        const LinearizedForce& F0,
        const LinearizedForce& F1,
        const LinearizedForce& P0,
        const LinearizedForce& P1,
        const double m,
        const double h
    ) const
    {
        if (scheme == type::phi)
        {
            return
                phi*linearizedForce(P1, state1.v)
              + (1 - phi)*linearizedForce(P0, state0.v);
        }
        return exponentialMeanForce
        (
            state0, state1, exponentialIncrements(state0, F0, F1, m, h),
            P0, P1, h
        );
    }
};

} // End namespace emp

#endif

// ************************************************************************* //
