/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "coupledSolver.H"
#include "checkedRead.H"
#include "writeEveryDigit.H"
#include "OSspecific.H"
#include <cmath>
#include <cstdio>
#include <string>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

Foam::scalar relativeChange(const Foam::scalar change, const Foam::scalar mag)
{
    return change/Foam::max(mag, Foam::VSMALL);
}

//- Seconds to the millisecond, whatever the stream's precision
std::string seconds(const double t)
{
    char text[32];
    std::snprintf(text, sizeof(text), "%.3f", t);
    return text;
}

void writeVector(Foam::OFstream& os, const Foam::vector& v)
{
    os  << ' ' << v.x() << ' ' << v.y() << ' ' << v.z();
}

//- The time, its controlDict's deltaT checked > 0 first: a zero step would
//  divide by zero in the first step, and maxDeltaT defaults to it
Foam::Time& checkedDeltaT(Foam::Time& runTime)
{
    Foam::readPositive(runTime.controlDict(), "deltaT");
    return runTime;
}

//- The unregistered object 'name' of the current time's uniform/ folder
Foam::IOobject uniformIO
(
    const Foam::Time& runTime,
    const Foam::word& name,
    const Foam::IOobject::readOption r
)
{
    return Foam::IOobject
    (
        name,
        runTime.timeName(),
        "uniform",
        runTime,
        r,
        Foam::IOobject::NO_WRITE,
        false
    );
}

} // End anonymous namespace


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::scalar Foam::coupledSolver::innerTolerance
(
    const label K,
    const scalar wLast
) const
{
    // Sec. 15: an iterate before the one the last step accepted at is
    // solved only as accurately as the change it is to resolve, w_(K-1)
    // (the last step's w_1 for K = 1); the rest to the case's tolerances
    if (!staggered_.inexactInnerSolves || K >= lastK_ || !(wLast > 0))
    {
        return 0;
    }
    return staggered_.inexactFactor*min(wLast, scalar(1));
}


Foam::scalar Foam::coupledSolver::iterate(const scalar relTol)
{
    // 1. the fluid, with the particle force of iterate K-1; its change
    // only where the staggered iteration reads w (sequential coupling
    // takes one iterate)
    std::pair<scalar, scalar> fc(0, 0);
    {
        const scopedTimer timer(fluidTime_);
        if (fluid_.solveIterate(relTol))
        {
            ++nFluidSolves_;
            nInexactSolves_ += (relTol > 0);
        }
        if (staggered_.enabled)
        {
            fc = fluid_.iterateChange();
            fluidMagnitude_ = fc.second;
        }
    }

    // 2. the particles, with the fluid of iterate K
    {
        const scopedTimer timer(particleTime_);
        particles_ = cloud_.solveParticles();
    }

    // 3. the iteration error w_K
    return
        staggered_.wf*relativeChange(fc.first, fc.second)
      + staggered_.wp*relativeChange(particles_.change, particles_.magnitude);
}


Foam::scalar Foam::coupledSolver::confirmingBound() const
{
    // Sec. 13: sum_cells |dU| <= sqrt(n) ||dU||_2, and sum_p |dv_p| <=
    // response sum_p |du_p| <= response sqrt(N_p m) ||dU||_2, m the most
    // particles reading one cell
    const scalar e = fluid_.changeBound();
    if (!(e < GREAT))
    {
        return GREAT;
    }
    scalar bound =
        staggered_.wf
       *relativeChange(Foam::sqrt(scalar(nCellsTotal_))*e, fluidMagnitude_);
    const particleMotion::fluidResponse r = cloud_.motion().responseToFluid();
    if (r.sampling > 0)
    {
        bound += staggered_.wp*relativeChange
        (
            r.response*Foam::sqrt(scalar(cloud_.nTotal()*r.sampling))*e,
            particles_.magnitude
        );
    }
    return bound;
}


emp::StepVerdict Foam::coupledSolver::withoutConfirmingSolve
(
    const emp::StepVerdict& verdict,
    const scalar w0,
    stepReport& report
) const
{
    if (!staggered_.skipConfirmingSolve)
    {
        report.why = iterated::full;
        return verdict;
    }
    // Every rank has the same (reduced) bound: the same decision
    report.wBound = confirmingBound();
    if (report.wBound > staggered_.coeffs.tol)
    {
        report.why = iterated::bound;
        return verdict;
    }
    report.skipped = true;
    return emp::stepVerdict
    (
        staggered_.coeffs, w0, report.wBound, int(report.K + 1),
        runTime_.deltaTValue()
    );
}


emp::StepVerdict Foam::coupledSolver::attempt(stepReport& report)
{
    {
        const scopedTimer timer(particleTime_);
        cloud_.beginStep();
    }

    scalar w0 = 0;
    report.wBound = 0;
    report.skipped = false;
    report.why = iterated::no;
    for (report.K = 1; ; ++report.K)
    {
        const scalar relTol =
            innerTolerance(report.K, report.K == 1 ? lastW1_ : report.w);
        const scalar w = iterate(relTol);
        const scalar dt = runTime_.deltaTValue();

        // The fluid-particle iteration's verdict, Eq. (7.14); sequential
        // coupling: one iterate, accepted
        emp::StepVerdict verdict
        {
            emp::StepDecision::accept, 0, staggered_.coeffs.growthMax, dt
        };
        if (staggered_.enabled)
        {
            report.w = w;
            if (report.K == 1)
            {
                w0 = report.w;
                stepW1_ = w0;
            }
            verdict = emp::stepVerdict
            (
                staggered_.coeffs, w0, report.w, int(report.K), dt
            );
            if (relTol > 0)
            {
                // An inexact iterate is never accepted: the next one is
                // solved to the case's tolerances
                report.why = iterated::inexact;
                if (verdict.decision == emp::StepDecision::accept)
                {
                    verdict.decision = emp::StepDecision::iterate;
                    verdict.dt = dt;
                }
            }
            else if (verdict.decision == emp::StepDecision::iterate)
            {
                verdict = withoutConfirmingSolve(verdict, w0, report);
            }
        }

        // ... and the particles' own iteration's
        verdict = emp::withParticles
        (
            staggered_.coeffs, verdict, particles_.stepRatio,
            particles_.notConverged == 0, dt
        );
        if (verdict.decision != emp::StepDecision::iterate)
        {
            return verdict;
        }
    }
}


void Foam::coupledSolver::fail(const stepReport& report) const
{
    if (particles_.notConverged)
    {
        FatalErrorInFunction
            << "The particle iteration did not converge in maxIterations ("
            << particles_.notConverged << " particle sub-steps) at t = "
            << runTime_.value() - runTime_.deltaTValue()
            << " and the step it asks for, " << report.verdict.dt
            << ", is below the floor " << staggered_.coeffs.dtMin
            << " (minDeltaT; without 'staggered' 1e-6 deltaT). Check the"
            << " forces' stiffness (omega h " << particles_.omegaH
            << ", h/tau_p " << particles_.hOverTau << "), or raise"
            << " maxIterations or subSteps in the cloud's integration"
            << " dictionary" << exit(FatalError);
    }
    FatalErrorInFunction
        << "The staggered iteration did not reach TOL "
        << staggered_.coeffs.tol << " in K_d = " << staggered_.coeffs.Kd
        << " iterations at t = " << runTime_.value() - runTime_.deltaTValue()
        << " (w_K = " << report.w << ") and the next step "
        << report.verdict.dt << " would be below minDeltaT "
        << staggered_.coeffs.dtMin << exit(FatalError);
}


Foam::scalar Foam::coupledSolver::landed(const scalar dt) const
{
    const scalar t = runTime_.value();
    scalar target = runTime_.endTime().value();
    const dictionary& controls = runTime_.controlDict();
    if (controls.get<word>("writeControl") == "adjustableRunTime")
    {
        // The write times of Time: writeOrigin + k writeInterval
        const scalar interval = controls.get<scalar>("writeInterval");
        const scalar t0 = writeOrigin_;
        const scalar k = std::floor((t - t0)/interval + 1e-6);
        target = min(target, t0 + (k + 1)*interval);
    }
    const scalar left = target - t;
    if (left <= 0)
    {
        return dt;
    }
    if (dt >= left*(1 - 1e-9))
    {
        return left;
    }
    if (dt > 0.5*left)
    {
        return 0.5*left;    // two equal steps rather than one and a sliver
    }
    return dt;
}


void Foam::coupledSolver::readState()
{
    IOobject io(uniformIO(runTime_, "emParticleFoam", IOobject::MUST_READ));
    if (io.typeHeaderOk<IOdictionary>(true))
    {
        const IOdictionary state(io);
        nextDeltaT_ = state.get<scalar>("nextDeltaT");
        lastK_ = state.getOrDefault<label>("lastK", 1);
        lastW1_ = state.getOrDefault<scalar>("lastW1", 0);
        if (staggered_.coeffs.ladder > 0)
        {
            // The rung written with the step, if it is the step's rung on
            // this ladder (dtLadder and maxDeltaT as then); else the rung
            // below the step
            const emp::StepControlCoeffs& c = staggered_.coeffs;
            label rung = -1;
            dtRung_ =
                state.readIfPresent("dtRung", rung)
             && rung >= 0 && emp::ladderValue(c, rung) == nextDeltaT_
              ? int(rung)
              : emp::rungBelow(c, nextDeltaT_);
        }
        const scalar interval =
            runTime_.controlDict().getOrDefault<scalar>("writeInterval", 0);
        if (state.getOrDefault<scalar>("writeInterval", -1) == interval)
        {
            writeOrigin_ = state.get<scalar>("writeOrigin");
        }
        readTimeValue();
        return;
    }
    if (returnReduce(isFile(runTime_.timePath()/"uniform"/"time"), orOp<bool>()))
    {
        FatalErrorInFunction
            << "Time " << runTime_.timeName() << " of "
            << runTime_.globalPath() << " was written by a run"
            << " (uniform/time) but has no uniform/emParticleFoam, which"
            << " emParticleFoam writes last: the run was interrupted while"
            << " writing it. Remove the time folder (in every processor*"
            << " folder of a decomposed case) and restart from the time"
            << " before it" << exit(FatalError);
    }
}


void Foam::coupledSolver::readTimeValue()
{
    // Time takes its value from the folder's name; uniform/time holds the
    // value itself (18 digits), which differs from the name in its last
    // bits when the steps adapt
    IOobject io(uniformIO(runTime_, "time", IOobject::MUST_READ));
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        return;
    }
    const IOdictionary timeDict(io);
    scalar userValue = 0;
    if
    (
        timeDict.readIfPresent("value", userValue)
     && runTime_.timeName(userValue) == runTime_.timeName()
    )
    {
        runTime_.setTime
        (
            runTime_.userTimeToTime(userValue), runTime_.timeIndex()
        );
    }
}


void Foam::coupledSolver::writeState() const
{
    IOdictionary state
    (
        uniformIO(runTime_, "emParticleFoam", IOobject::NO_READ)
    );
    state.add("nextDeltaT", nextDeltaT_);
    state.add("dtRung", label(dtRung_));
    state.add("writeOrigin", writeOrigin_);
    state.add("lastK", lastK_);
    state.add("lastW1", lastW1_);
    state.add
    (
        "writeInterval",
        runTime_.controlDict().getOrDefault<scalar>("writeInterval", 0)
    );

    // All digits: a restart continues with exactly this step
    writeEveryDigit(state);
}


void Foam::coupledSolver::restart(const emp::StepVerdict& verdict)
{
    const scalar t0 = runTime_.value() - runTime_.deltaTValue();
    fluid_.restoreStepStart();
    runTime_.setDeltaT(verdict.dt, false);
    runTime_.setTime(t0 + verdict.dt, runTime_.timeIndex());
    fluid_.beginStep();
}


void Foam::coupledSolver::writeSeries(const stepReport& report)
{
    const emParticleCloud::statistics s = cloud_.stats();
    const vector Pf = fluid_.momentum();
    const vector Uf = fluid_.meanU();
    if (!series_.valid())
    {
        return;
    }
    OFstream& os = series_();
    os  << runTime_.value() << ' ' << report.dt << ' ' << report.K << ' '
        << report.w << ' ' << report.restarts;
    writeVector(os, s.meanU);
    writeVector(os, s.minU);
    writeVector(os, s.maxU);
    writeVector(os, Uf);
    os  << ' ' << s.n;
    writeVector(os, Pf);
    writeVector(os, s.momentum);
    writeVector(os, s.meanUstep);
    os  << ' ' << report.fluidSolves << ' ' << label(report.skipped) << ' '
        << label(report.why) << ' ' << report.wBound << ' '
        << report.inexactSolves;
    os  << nl;
    os.flush();
}


void Foam::coupledSolver::log(const stepReport& report) const
{
    const double elapsed = wallSeconds(started_);
    const scalar tEnd = runTime_.endTime().value();
    const scalar done = (runTime_.value() - tStart_)/(tEnd - tStart_);
    const double total = max(fluidTime_ + particleTime_, VSMALL);
    Info<< "Time = " << runTime_.timeName() << "  dt " << report.dt
        << "  K " << report.K << "  w " << report.w << "  restarts "
        << report.restarts << "  Co " << fluid_.CourantNumber() << nl
        << "    fluid solves " << report.fluidSolves;
    if (report.inexactSolves)
    {
        Info<< " (" << report.inexactSolves << " inexact)";
    }
    if (report.skipped)
    {
        Info<< ", the confirming one skipped (bound of w_K+1 "
            << report.wBound << " <= TOL)";
    }
    else if (report.why == iterated::bound)
    {
        Info<< ", iterated: the bound of w_K was " << report.wBound
            << " > TOL";
    }
    else if (report.why == iterated::full)
    {
        Info<< ", iterated (skipConfirmingSolve no)";
    }
    else if (report.why == iterated::inexact)
    {
        Info<< ", iterated: the iterate before was inexact";
    }
    Info<< nl
        << "    wall " << seconds(elapsed).c_str() << " s: fluid "
        << label(100*fluidTime_/total) << "%, particles "
        << label(100*(particleTime_ - pairTime_)/total) << "%, pairs "
        << label(100*pairTime_/total) << "%;  " << label(100*done)
        << "% done, about " << label(done > 0 ? elapsed*(1 - done)/done : 0)
        << " s left" << nl;
    cloud_.info();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::coupledSolver::coupledSolver
(
    Time& runTime,
    incompressibleFluid& fluid,
    emParticleCloud& cloud
)
:
    runTime_(checkedDeltaT(runTime)),
    fluid_(fluid),
    cloud_(cloud),
    staggered_(fluid.mesh()),
    logInterval_
    (
        readWholeInRange(runTime.controlDict(), "logInterval", 1, labelMax, 1)
    ),
    seriesInterval_
    (
        readWholeInRange
        (
            runTime.controlDict(), "timeSeriesInterval", 1, labelMax, 1
        )
    ),
    series_(),
    tStart_(runTime.value()),
    nextDeltaT_(runTime.deltaTValue()),
    dtRung_(0),
    writeOrigin_(runTime.startTime().value()),
    started_(wallClock::now()),
    cpuStarted_(runTime.elapsedCpuTime()),
    fluidTime_(0),
    particleTime_(0),
    pairTime_(0),
    outputTime_(0),
    firstStepParticleTime_(0),
    nSteps_(0),
    nFluidSolves_(0),
    sumK_(0),
    nSkipped_(0),
    nIteratedByBound_(0),
    nIteratedFull_(0),
    nInexactSolves_(0),
    lastK_(1),
    lastW1_(0),
    stepW1_(0),
    nCellsTotal_(returnReduce(fluid.mesh().nCells(), sumOp<label>())),
    fluidMagnitude_(0),
    particles_(),
    stats_(),
    warnedOmegaH_(false),
    warnedKd_(false),
    warnedReject_(false)
{
    if (staggered_.coeffs.ladder > 0)
    {
        dtRung_ = emp::rungBelow(staggered_.coeffs, nextDeltaT_);
    }
    readState();
    if (staggered_.enabled || nextDeltaT_ < staggered_.coeffs.dtMax)
    {
        runTime_.setDeltaT(landed(nextDeltaT_), false);
    }
    if (staggered_.enabled)
    {
        Info<< "Staggered iteration: TOL " << staggered_.coeffs.tol
            << ", K_d " << staggered_.coeffs.Kd << ", p "
            << staggered_.coeffs.p << ", wf " << staggered_.wf << ", wp "
            << staggered_.wp << ", dt in [" << staggered_.coeffs.dtMin
            << ", " << staggered_.coeffs.dtMax << "]";
        if (staggered_.coeffs.ladder > 0)
        {
            Info<< " on the ladder maxDeltaT 2^(-n/"
                << staggered_.coeffs.ladder << ")";
        }
        Info<< nl
            << "    confirming fluid solve "
            << (
                   staggered_.skipConfirmingSolve
                 ? "skipped where the bound of the next w_K is <= TOL"
                 : "always solved (skipConfirmingSolve no)"
               )
            << nl;
        if (staggered_.inexactInnerSolves)
        {
            Info<< "    inexact inner fluid solves: the iterates before the"
                << " last step's last, pressure relTol "
                << staggered_.inexactFactor << " min(w_(K-1), 1)" << nl;
        }
    }
    else
    {
        Info<< "Sequential coupling: one fluid and one particle solve per"
            << " step, fixed deltaT (no 'staggered' in fvSolution)" << nl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::coupledSolver::start()
{
    if (Pstream::master())
    {
        const fileName dir
        (
            runTime_.globalPath()/"postProcessing"/"emParticleFoam"
           /runTime_.timeName()
        );
        mkDir(dir);
        series_.reset(new OFstream(dir/"timeSeries.dat"));
        series_().precision(17);
        series_()
            << "# t dt K w restarts"
            << " Up_mean(3) Up_min(3) Up_max(3) Uf_mean(3) nParticles"
            << " momentumFluid(3) momentumParticles(3) Up_stepMean(3)"
            << " fluidSolves skipped iterated(0 no, 1 bound > TOL,"
            << " 2 skipConfirmingSolve no, 3 inexact iterate) wBound"
            << " inexactSolves" << nl;
    }
    cloud_.start();
}


Foam::coupledSolver::stepReport Foam::coupledSolver::advance()
{
    stepReport report
    {
        0, 0, 0, 0, {emp::StepDecision::accept, 0, 1, 0}, 0, 0, false,
        iterated::no, 0
    };
    const label solvesBefore = nFluidSolves_;
    const label inexactBefore = nInexactSolves_;
    fluid_.beginStep();
    for (;;)
    {
        // On the ladder (dtLadder > 0): the step no longer follows the
        // round-off of w_K
        report.verdict =
            emp::onLadder(staggered_.coeffs, attempt(report), dtRung_);
        if (report.verdict.decision == emp::StepDecision::accept)
        {
            break;
        }
        if (report.verdict.decision == emp::StepDecision::fail)
        {
            fail(report);
        }
        if (particles_.notConverged)
        {
            ++stats_.particleRejects;
            if (!warnedReject_)
            {
                warnedReject_ = true;
                Info<< "Warning: the particle iteration did not converge in"
                    << " maxIterations at t = "
                    << runTime_.value() - runTime_.deltaTValue() << " ("
                    << particles_.notConverged << " particle sub-steps):"
                    << " the step is rejected and retried with dt "
                    << report.verdict.dt << " (this warning once; the"
                    << " summary counts them)" << nl;
            }
        }
        restart(report.verdict);
        ++report.restarts;
    }

    report.dt = runTime_.deltaTValue();
    report.fluidSolves = nFluidSolves_ - solvesBefore;
    report.inexactSolves = nInexactSolves_ - inexactBefore;
    lastK_ = report.K;
    lastW1_ = stepW1_;
    {
        const scopedTimer timer(particleTime_);
        cloud_.endStep();
    }
    pairTime_ += cloud_.pairTime();
    if (++nSteps_ == 1)
    {
        firstStepParticleTime_ = particleTime_;
    }
    sumK_ += report.K;
    addToStatistics(report);
    return report;
}


void Foam::coupledSolver::addToStatistics(const stepReport& report)
{
    runStatistics& s = stats_;
    s.maxK = max(s.maxK, report.K);
    nSkipped_ += report.skipped;
    nIteratedByBound_ += (report.why == iterated::bound);
    nIteratedFull_ += (report.why == iterated::full);
    s.restarts += report.restarts;
    s.dtMin = min(s.dtMin, report.dt);
    s.dtMax = max(s.dtMax, report.dt);
    s.omegaH = max(s.omegaH, particles_.omegaH);
    s.hOverTau = max(s.hOverTau, particles_.hOverTau);
    s.particleIterations = max(s.particleIterations, particles_.iterations);
    const particleMotion::errorEstimate e = cloud_.motion().stepError();
    if (e.samples)
    {
        ++s.errorEstimates;
        s.positionError = max(s.positionError, e.position);
        s.velocityError = max(s.velocityError, e.velocity);
        const label covered = nSteps_ - s.lastEstimateStep;
        s.positionErrorSum += covered*e.position;
        s.velocityErrorSum += covered*e.velocity;
        s.lastPositionError = e.position;
        s.lastVelocityError = e.velocity;
        s.lastEstimateStep = nSteps_;
    }
    const scalar t = runTime_.value();
    if (staggered_.enabled && report.K >= staggered_.coeffs.Kd)
    {
        ++s.acceptedAtKd;
        if (!warnedKd_)
        {
            warnedKd_ = true;
            Info<< "Warning: the step to t = " << t << " was accepted at the"
                << " iteration limit K_d = " << staggered_.coeffs.Kd
                << " (w_K " << report.w << "): the step control is at its"
                << " edge; a smaller maxDeltaT or a larger K_d gives margin"
                << " (this warning once; the summary counts them)" << nl;
        }
    }
    if (particles_.omegaH > 1 && !particles_.exactGyration && !warnedOmegaH_)
    {
        warnedOmegaH_ = true;
        const scalar wh = particles_.omegaH;
        Info<< "Warning: omega h = " << wh << " > 1 at t = " << t
            << ": the phi-scheme (phi 0.5) turns a gyration by "
            << 2*std::atan(0.5*wh) << " rad per sub-step instead of " << wh
            << " (a phase error of "
            << label(100*(1 - 2*std::atan(0.5*wh)/wh)) << "%); raise subSteps"
            << " for omega h < 0.3 (phase error < 1%) if the gyration"
            << " matters (doc/numerics.md Sec. 2)" << nl;
    }
}


void Foam::coupledSolver::record(const stepReport& report)
{
    const scopedTimer timer(outputTime_);
    // The last step: Time::run()'s own test, without calling run(), which
    // executes the function objects (a second time in the step: forces
    // and probes wrote each step twice)
    const bool last =
        runTime_.value()
     >= runTime_.endTime().value() - 0.5*runTime_.deltaTValue();
    const bool due = runTime_.writeTime() || last;
    if (due || nSteps_ % seriesInterval_ == 0)
    {
        writeSeries(report);
    }
    if (due || nSteps_ % logInterval_ == 0)
    {
        log(report);
    }
}


void Foam::coupledSolver::setNextDeltaT(const stepReport& report)
{
    nextDeltaT_ = report.verdict.dt;
    if
    (
        !staggered_.enabled
     && nextDeltaT_ >= staggered_.coeffs.dtMax
     && runTime_.deltaTValue() == staggered_.coeffs.dtMax
    )
    {
        return;     // sequential coupling at its fixed deltaT, as given
    }
    runTime_.setDeltaT(landed(nextDeltaT_), false);
}


void Foam::coupledSolver::write()
{
    const scopedTimer timer(outputTime_);
    runTime_.write();
    if (runTime_.writeTime())
    {
        writeState();
        writeSummary();
    }
}


std::pair<Foam::scalar, Foam::scalar>
Foam::coupledSolver::summedErrors() const
{
    // The steps after the last sample are counted at the last sample
    const runStatistics& s = stats_;
    const label tail = nSteps_ - s.lastEstimateStep;
    return
    {
        s.positionErrorSum + tail*s.lastPositionError,
        s.velocityErrorSum + tail*s.lastVelocityError
    };
}


void Foam::coupledSolver::writeSummary() const
{
    if (!series_.valid())
    {
        return;
    }
    const runStatistics& s = stats_;
    const double wall = wallSeconds(started_);
    const double particles = particleTime_ - pairTime_;
    const double other =
        max(0.0, wall - fluidTime_ - particleTime_ - outputTime_);
    const std::pair<scalar, scalar> sums = summedErrors();
    OFstream os(series_().name().path()/"runSummary");
    os.precision(9);
    os  << "// emParticleFoam run summary: t = " << tStart_ << " to "
        << runTime_.value() << " (rewritten at every write time and at the"
        << " end; read it with foamDictionary)" << nl
        << "startTime           " << tStart_ << ';' << nl
        << "time                " << runTime_.value() << ';' << nl
        << "steps               " << nSteps_ << ';' << nl
        << "meanK               " << sumK_/max(nSteps_, 1) << ';' << nl
        << "maxK                " << s.maxK << ';' << nl
        << "acceptedAtKd        " << s.acceptedAtKd << ';' << nl
        << "restarts            " << s.restarts << ';' << nl
        << "particleRejects     " << s.particleRejects << ';' << nl
        << "dtMin               " << (nSteps_ ? s.dtMin : 0) << ';' << nl
        << "dtMax               " << s.dtMax << ';' << nl
        << "maxOmegaH           " << s.omegaH << ';' << nl
        << "maxHOverTau         " << s.hOverTau << ';' << nl
        << "maxParticleIterations " << s.particleIterations << ';' << nl
        << "fluidSolves         " << nFluidSolves_ << ';' << nl
        << "fluidSolvesPerStep  "
        << scalar(nFluidSolves_)/max(nSteps_, 1) << ';' << nl
        << "fluidSolvesSkipped  " << nSkipped_ << ';' << nl
        << "iteratedByBound     " << nIteratedByBound_ << ';' << nl
        << "iteratedFull        " << nIteratedFull_ << ';' << nl
        << "fluidSolvesInexact  " << nInexactSolves_ << ';' << nl
        << "errorEstimates      " << s.errorEstimates << ';' << nl
        << "maxPositionError    " << s.positionError << ';' << nl
        << "maxVelocityError    " << s.velocityError << ';' << nl
        << "sumPositionError    " << sums.first << ';' << nl
        << "sumVelocityError    " << sums.second << ';' << nl
        << "wallTime" << nl << '{' << nl
        << "    total           " << wall << ';' << nl
        << "    fluid           " << fluidTime_ << ';' << nl
        << "    particles       " << particles << ';' << nl
        << "    pairs           " << pairTime_ << ';' << nl
        << "    firstStepParticles " << firstStepParticleTime_ << ';' << nl
        << "    output          " << outputTime_ << ';' << nl
        << "    other           " << other << ';' << nl
        << '}' << nl
        << "cpuTime             " << runTime_.elapsedCpuTime() - cpuStarted_
        << ';' << nl;
}


void Foam::coupledSolver::summary() const
{
    const runStatistics& s = stats_;
    const double wall = wallSeconds(started_);
    Info<< nl << nSteps_ << " steps, mean K " << sumK_/max(nSteps_, 1)
        << ", max K " << s.maxK << ", " << s.restarts << " restarts ("
        << s.particleRejects << " by the particle iteration), dt in ["
        << (nSteps_ ? s.dtMin : 0) << ", " << s.dtMax << "]" << nl
        << "particles: iterations <= " << s.particleIterations
        << ", omega h <= " << s.omegaH << ", h/tau_p <= " << s.hOverTau
        << nl;
    if (s.errorEstimates)
    {
        Info<< "error per step (step doubling, " << s.errorEstimates
            << " sampled steps): position <= " << s.positionError
            << " m, velocity <= " << s.velocityError << " m/s; summed"
            << " over the steps: position " << summedErrors().first
            << " m, velocity " << summedErrors().second << " m/s" << nl;
    }
    Info
        << "wall " << seconds(wall).c_str() << " s (fluid "
        << seconds(fluidTime_).c_str()
        << " s in " << nFluidSolves_ << " solves, particles "
        << seconds(particleTime_ - pairTime_).c_str() << " s, pairs "
        << seconds(pairTime_).c_str() << " s, output "
        << seconds(outputTime_).c_str() << " s)" << nl
        << "first step: particle phase "
        << seconds(firstStepParticleTime_).c_str()
        << " s (it allocates and first touches the per-particle arrays)"
        << nl;
    if (staggered_.enabled)
    {
        Info<< "fluid solves per step "
            << scalar(nFluidSolves_)/max(nSteps_, 1) << ": " << nSkipped_
            << " confirming solves skipped (bound <= TOL), "
            << nIteratedByBound_ << " steps iterated (bound > TOL), "
            << nIteratedFull_ << " (skipConfirmingSolve no), "
            << nInexactSolves_ << " solves inexact" << nl;
    }
    if (s.acceptedAtKd)
    {
        Info<< "Warning: " << s.acceptedAtKd << " steps were accepted at the"
            << " iteration limit K_d" << nl;
    }
    writeSummary();
}


// ************************************************************************* //
