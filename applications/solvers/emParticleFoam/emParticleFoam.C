/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Application
    emParticleFoam

Description
    Transient solver for small charged and magnetizable particles carried by
    an incompressible Newtonian fluid, after T. I. Zohdi, "Embedded
    electromagnetically sensitive particle motion in functionalized fluids",
    Comp. Part. Mech. (2014) 1:27-45.

    Each time step t -> t + dt is the paper's staggered fixed-point
    iteration (doc/numerics.md Sec. 4, 5), K = 1, 2, ...:
      1. the fluid (incompressibleFluid: PISO, or a prescribed flow) with
         the particles' reverse drag frozen at iterate K-1 (skipped when
         that force has not changed: the solve would repeat itself);
      2. the particles (emParticleCloud: the forces the case names, the
         phi-scheme, optional sub-steps) with the fluid frozen at iterate K;
      3. w_K = wf sum|U^K - U^(K-1)|/sum|U^K| + wp sum|v^K - v^(K-1)|/sum|v^K|
         and the decision of Eq. (7.14) (kernels/stepControl.H): accept and
         adapt dt, iterate again, or restart from t with a smaller dt. A
         restart restores the fluid and the particles exactly.
    Without a 'staggered' dictionary each step is one fluid then one
    particle solve at the fixed deltaT. The phases of a step are the member
    functions of coupledSolver.

    The parity ratio L of Eqs. (3.4), (3.5) is printed at start (the
    cloud's parityRatio function object).

    Output besides fields and lagrangian/<cloud>/: the time series
    postProcessing/emParticleFoam/<startTime>/timeSeries.dat, one row per
    step: t dt K w_K restarts, mean/min/max particle velocity, mean fluid
    velocity, particle count, fluid and particle momentum, and the mean
    particle velocity over the step (displacement/dt: free of the aliasing
    of fast gyration sampled once per step).

Case files
    constant/transportProperties    nu, rho, flow (incompressibleFluid.H)
    constant/emCloudProperties      the cloud (emParticleCloud.H)
    0/U, 0/p                        fluid fields
    system/fvSolution               PISO {...}; staggered {...}
                                    (staggeredIteration.H: keys, defaults)
    system/controlDict              as usual (deltaT > 0), plus
        logInterval  1;             // steps between log lines (>= 1)
        timeSeriesInterval 1;       // steps between timeSeries.dat rows
        moveIncompleteTime yes;     // startFrom latestTime: move an
                                    // incomplete latest time aside
                                    // (incompleteTimes.H)

    Every input is checked (unknown keys in the project's dictionaries,
    ranges, models, patches) before the first file is written: the cloud,
    the fluid and coupledSolver's constructor check, solver.start() opens
    the first output.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "incompressibleFluid.H"
#include "emParticleCloud.H"
#include "coupledSolver.H"
#include "incompleteTimes.H"
#include "cloudFunctionsCheck.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Charged and magnetizable particles carried by an incompressible"
        " fluid under electric and magnetic fields"
    );

    #include "setRootCase.H"

    // startFrom latestTime resumes from the last complete time: a latest
    // time a killed run did not finish writing is moved aside first
    moveIncompleteTimes(args);

    #include "createTime.H"
    checkCloudFunctions(runTime);
    #include "createMesh.H"

    incompressibleFluid fluid(mesh);
    emParticleCloud cloud(fluid);

    coupledSolver solver(runTime, fluid, cloud);

    // Every input is checked: the first file is written from here on
    solver.start();

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        runTime++;
        const coupledSolver::stepReport report = solver.advance();
        solver.setNextDeltaT(report);
        solver.write();
        solver.record(report);
    }

    solver.summary();
    runTime.printExecutionTime(Info);
    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
