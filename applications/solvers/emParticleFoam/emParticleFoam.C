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
    iteration (SPEC.md Sec. 6), K = 1, 2, ...:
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
    particle solve at the fixed deltaT.

    The parity ratio L of Eqs. (3.4), (3.5) is printed at start.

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
    system/controlDict              as usual, plus
        logInterval  1;             // steps between log lines (>= 1)

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "incompressibleFluid.H"
#include "emParticleCloud.H"
#include "staggeredIteration.H"
#include "checkedRead.H"
#include "OFstream.H"
#include <chrono>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

typedef std::chrono::steady_clock wallClock;

double seconds(const wallClock::time_point& since)
{
    return std::chrono::duration<double>(wallClock::now() - since).count();
}

Foam::scalar relativeChange(const Foam::scalar change, const Foam::scalar mag)
{
    return change/Foam::max(mag, Foam::VSMALL);
}

void writeVector(Foam::OFstream& os, const Foam::vector& v)
{
    os  << ' ' << v.x() << ' ' << v.y() << ' ' << v.z();
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Charged and magnetizable particles carried by an incompressible"
        " fluid under electric and magnetic fields"
    );

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    incompressibleFluid fluid(mesh);
    emParticleCloud cloud(fluid);
    cloud.printParityRatio();

    const staggeredIteration staggered(mesh);
    const label logInterval =
        label(readInRange(runTime.controlDict(), "logInterval", 1, labelMax, 1));

    if (staggered.enabled)
    {
        Info<< "Staggered iteration: TOL " << staggered.coeffs.tol
            << ", K_d " << staggered.coeffs.Kd << ", p " << staggered.coeffs.p
            << ", wf " << staggered.wf << ", wp " << staggered.wp
            << ", dt in [" << staggered.coeffs.dtMin << ", "
            << staggered.coeffs.dtMax << "]" << nl;
    }
    else
    {
        Info<< "Sequential coupling: one fluid and one particle solve per"
            << " step, fixed deltaT (no 'staggered' in fvSolution)" << nl;
    }

    autoPtr<OFstream> series;
    if (Pstream::master())
    {
        const fileName dir
        (
            runTime.globalPath()/"postProcessing"/"emParticleFoam"
           /runTime.timeName()
        );
        mkDir(dir);
        series.reset(new OFstream(dir/"timeSeries.dat"));
        series().precision(17);
        series()
            << "# t dt K w restarts"
            << " Up_mean(3) Up_min(3) Up_max(3) Uf_mean(3) nParticles"
            << " momentumFluid(3) momentumParticles(3) Up_stepMean(3)" << nl;
    }

    const scalar tStart = runTime.value();
    const scalar tEnd = runTime.endTime().value();
    const wallClock::time_point runStarted = wallClock::now();
    double fluidTime = 0, particleTime = 0, pairTime = 0;
    label nSteps = 0, nFluidSolves = 0;
    scalar sumK = 0;

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        runTime++;
        const scalar t0 = runTime.value() - runTime.deltaTValue();
        fluid.beginStep();

        label K = 0;
        label restarts = 0;
        scalar w = 0;
        emp::StepVerdict verdict{emp::StepDecision::accept, 0, 1, 0};

        for (bool accepted = false; !accepted; )
        {
            wallClock::time_point t = wallClock::now();
            cloud.beginStep();
            particleTime += seconds(t);

            scalar w0 = 0;
            for (K = 1; ; ++K)
            {
                t = wallClock::now();
                if (fluid.solveIterate())
                {
                    ++nFluidSolves;
                }
                const std::pair<scalar, scalar> fc = fluid.iterateChange();
                fluidTime += seconds(t);

                t = wallClock::now();
                const emParticleCloud::iterationChange pc =
                    cloud.solveParticles();
                particleTime += seconds(t);

                if (!staggered.enabled)
                {
                    accepted = true;
                    break;
                }

                w = staggered.wf*relativeChange(fc.first, fc.second)
                  + staggered.wp*relativeChange(pc.change, pc.magnitude);
                if (K == 1)
                {
                    w0 = w;
                }
                verdict = emp::stepVerdict
                (
                    staggered.coeffs, w0, w, int(K), runTime.deltaTValue()
                );

                if (verdict.decision == emp::StepDecision::accept)
                {
                    accepted = true;
                    break;
                }
                if (verdict.decision == emp::StepDecision::iterate)
                {
                    continue;
                }
                if (verdict.decision == emp::StepDecision::fail)
                {
                    FatalErrorInFunction
                        << "The staggered iteration did not reach TOL "
                        << staggered.coeffs.tol << " in K_d = "
                        << staggered.coeffs.Kd << " iterations at t = " << t0
                        << " (w_K = " << w << ") and the next step "
                        << verdict.dt << " would be below minDeltaT "
                        << staggered.coeffs.dtMin << exit(FatalError);
                }

                // Restart from t with the smaller step
                ++restarts;
                fluid.restoreStepStart();
                runTime.setDeltaT(verdict.dt, false);
                runTime.setTime(t0 + verdict.dt, runTime.timeIndex());
                fluid.beginStep();
                break;
            }
        }

        const scalar dtTaken = runTime.deltaTValue();
        wallClock::time_point t = wallClock::now();
        cloud.endStep();
        particleTime += seconds(t);
        pairTime += cloud.pairTime();
        ++nSteps;
        sumK += K;

        runTime.write();

        const emParticleCloud::statistics s = cloud.stats();
        const vector Pf = fluid.momentum();
        const vector Uf = fluid.meanU();
        if (series.valid())
        {
            OFstream& os = series();
            os  << runTime.value() << ' ' << dtTaken << ' ' << K << ' ' << w
                << ' ' << restarts;
            writeVector(os, s.meanU);
            writeVector(os, s.minU);
            writeVector(os, s.maxU);
            writeVector(os, Uf);
            os  << ' ' << s.n;
            writeVector(os, Pf);
            writeVector(os, s.momentum);
            writeVector(os, s.meanUstep);
            os  << nl;
            os.flush();
        }

        if (nSteps % logInterval == 0 || runTime.writeTime() || !runTime.run())
        {
            const double elapsed = seconds(runStarted);
            const scalar done = (runTime.value() - tStart)/(tEnd - tStart);
            const double total = fluidTime + particleTime;
            Info<< "Time = " << runTime.timeName() << "  dt " << dtTaken
                << "  K " << K << "  w " << w << "  restarts " << restarts
                << "  Co " << fluid.CourantNumber() << nl
                << "    wall " << elapsed << " s: fluid "
                << label(100*fluidTime/max(total, VSMALL)) << "%, particles "
                << label(100*(particleTime - pairTime)/max(total, VSMALL))
                << "%, pairs " << label(100*pairTime/max(total, VSMALL))
                << "%;  " << label(100*done) << "% done, about "
                << label(done > 0 ? elapsed*(1 - done)/done : 0)
                << " s left" << nl;
            cloud.info();
        }

        if (staggered.enabled)
        {
            // Land on endTime rather than step past it
            // (after Time's own adjustment to the write times)
            runTime.setDeltaT(verdict.dt);
            const scalar left = tEnd - runTime.value();
            if (left > 0 && runTime.deltaTValue() > left*(1 - 1e-9))
            {
                runTime.setDeltaT(left, false);
            }
        }
    }

    Info<< nl << nSteps << " steps, mean K " << sumK/max(nSteps, 1)
        << ", wall " << seconds(runStarted) << " s (fluid " << fluidTime
        << " s in " << nFluidSolves << " solves, particles "
        << particleTime - pairTime << " s, pairs " << pairTime << " s)"
        << nl;
    runTime.printExecutionTime(Info);
    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
