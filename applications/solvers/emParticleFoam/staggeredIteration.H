/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Settings of the staggered fluid-particle iteration (doc/numerics.md
    Sec. 4, 5), read from the 'staggered' dictionary of system/fvSolution.
    Without the dictionary each step is one fluid solve then one particle
    solve with the fixed deltaT of controlDict (sequential coupling), which
    only the particles' own iteration can shorten (a particle iteration that
    does not converge rejects the step; doc/numerics.md Sec. 5.3), down to
    1e-6 deltaT.

Usage
    \verbatim
    staggered
    {
        tolerance       1e-3;   // TOL of w_K, (0, 1)
        Kd              10;     // desired iterations K_d, >= 2
        p               2;      // order p of Eq. (7.14), > 0
        wf              1;      // weight of the fluid change, >= 0
        wp              1;      // weight of the particle change, >= 0
        maxDeltaT       0.05;   // dt_lim [s], default: controlDict deltaT
        minDeltaT       1e-9;   // floor: a restart below it stops the run
        maxGrowth       2;      // largest dt factor per step, > 1
        minShrink       0.2;    // smallest dt factor per decision, (0, 1)
        maxRestartRatio 0.9;    // a restart shrinks dt at least this much
        skipConfirmingSolve yes; // accept on the bound of the next
                                // iterate's w when it is <= TOL, without
                                // its fluid solve (doc/numerics.md
                                // Sec. 13); no: iterate until w_K <= TOL
        inexactInnerSolves no;  // yes: the iterates before the one the
                                // last step was accepted at solve the
                                // pressure to relTol inexactFactor
                                // min(w_(K-1), 1) at most, never accepted
                                // themselves (doc/numerics.md Sec. 15)
        inexactFactor   0.1;    // c of that relTol, (0, 1]
        dtLadder        8;      // rungs per factor 2 of the step sizes
                                // maxDeltaT 2^(-n/dtLadder) every step
                                // takes (doc/numerics.md Sec. 16), in
                                // [0, 1024]; 0: dt as Eq. (7.14) gives it
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef staggeredIteration_H
#define staggeredIteration_H

#include "stepControl.H"
#include "checkedRead.H"
#include "fvMesh.H"

namespace Foam
{

struct staggeredIteration
{
    bool enabled;
    emp::StepControlCoeffs coeffs;
    scalar wf;
    scalar wp;

    //- Accept an iterate whose next iterate's w is bounded by TOL without
    //  solving it (doc/numerics.md Sec. 13)
    bool skipConfirmingSolve;

    //- Solve the fluid of an inner iterate to a pressure relTol of
    //  inexactFactor min(w_(K-1), 1) (doc/numerics.md Sec. 15)
    bool inexactInnerSolves;
    scalar inexactFactor;

    explicit staggeredIteration(const fvMesh& mesh)
    :
        enabled(false),
        coeffs(),
        wf(1),
        wp(1),
        skipConfirmingSolve(true),
        inexactInnerSolves(false),
        inexactFactor(0.1)
    {
        // controlDict's deltaT, not the time's: a restart's time carries
        // the step the run had reached (uniform/time)
        const scalar deltaT =
            mesh.time().controlDict().get<scalar>("deltaT");
        coeffs.dtMax = deltaT;
        coeffs.dtMin = 1e-6*deltaT;
        coeffs.ladder = 8;
        const dictionary* dictPtr =
            mesh.solutionDict().findDict("staggered");
        if (!dictPtr)
        {
            // Sequential coupling: the fixed deltaT, shortened only when
            // the particles' iteration asks for it
            return;
        }
        const dictionary& dict = *dictPtr;
        checkKeys
        (
            dict,
            {
                "tolerance", "Kd", "p", "wf", "wp", "maxDeltaT", "minDeltaT",
                "maxGrowth", "minShrink", "maxRestartRatio",
                "skipConfirmingSolve", "inexactInnerSolves", "inexactFactor",
                "dtLadder"
            }
        );
        enabled = true;
        coeffs.tol = readInRange(dict, "tolerance", VSMALL, 1 - SMALL);
        coeffs.Kd = int(readWholeInRange(dict, "Kd", 2, 1000));
        coeffs.p = readInRange(dict, "p", SMALL, 100, 2);
        wf = readInRange(dict, "wf", 0, GREAT, 1);
        wp = readInRange(dict, "wp", 0, GREAT, 1);
        coeffs.dtMax = readInRange
        (
            dict, "maxDeltaT", VSMALL, GREAT, deltaT
        );
        coeffs.dtMin = readInRange(dict, "minDeltaT", 0, coeffs.dtMax, 1e-9);
        coeffs.growthMax = readInRange(dict, "maxGrowth", 1, 100, 2);
        coeffs.shrinkMin = readInRange(dict, "minShrink", SMALL, 1, 0.2);
        coeffs.restartMax = readInRange
        (
            dict, "maxRestartRatio", coeffs.shrinkMin, 1 - SMALL, 0.9
        );
        skipConfirmingSolve = readYesNo(dict, "skipConfirmingSolve", true);
        inexactInnerSolves = readYesNo(dict, "inexactInnerSolves", false);
        inexactFactor = readInRange(dict, "inexactFactor", SMALL, 1, 0.1);
        coeffs.ladder = int(readWholeInRange(dict, "dtLadder", 0, 1024, 8));
        if (!(wf + wp > 0))
        {
            FatalIOErrorInFunction(dict)
                << "wf and wp in " << dict.name() << " are both zero: the"
                << " iteration error would always vanish"
                << exit(FatalIOError);
        }
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //
