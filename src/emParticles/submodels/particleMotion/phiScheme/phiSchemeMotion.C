/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "phiSchemeMotion.H"
#include "emParticleCloud.H"
#include "eigenVector.H"
#include "particleCells.H"
#include "checkedRead.H"
#include "addToRunTimeSelectionTable.H"
#include <cmath>
#include <limits>

namespace Foam
{
    defineTypeNameAndDebug(phiSchemeMotion, 0);
    addToRunTimeSelectionTable(particleMotion, phiSchemeMotion, dictionary);
}


const Foam::Enum<emp::StepScheme::type>
Foam::phiSchemeMotion::schemeNames
({
    { emp::StepScheme::type::phi, "phi" },
    { emp::StepScheme::type::exponential, "exponential" },
});


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::phiSchemeMotion::integrationControls
Foam::phiSchemeMotion::readControls(const dictionary& dict)
{
    // The exponential step has no weight phi to read (its ends are weighted
    // by the exact integral); nominally 0.5, the trapezoidal rule it tends to
    const emp::StepScheme::type scheme =
        readChoice(dict, "scheme", schemeNames, emp::StepScheme::type::phi);
    const bool exponential = scheme == emp::StepScheme::type::exponential;
    wordList keys
    {
        "scheme", "tolerance", "maxIterations", "desiredIterations",
        "subSteps", "errorInterval", "errorSamples"
    };
    if (!exponential)
    {
        keys.append("phi");
    }
    checkKeys(dict, keys);
    integrationControls c;
    c.scheme = {scheme, exponential ? 0.5 : readInRange(dict, "phi", 0, 1)};
    c.tolerance = readInRange(dict, "tolerance", SMALL*SMALL, 0.1);
    // One iterate cannot show that the iteration converged
    c.maxIterations = readWholeInRange(dict, "maxIterations", 2, labelMax);
    c.desiredIterations = readWholeInRange
    (
        dict, "desiredIterations", 2, c.maxIterations,
        min(10, c.maxIterations)
    );
    c.subSteps = readWholeInRange(dict, "subSteps", 1, 1000000, 1);
    c.errorInterval =
        readWholeInRange(dict, "errorInterval", 0, 1000000000, 10);
    c.errorSamples =
        readWholeInRange(dict, "errorSamples", 1, 1000000000, 8);
    return c;
}


void Foam::phiSchemeMotion::setTime(const scalar t)
{
    cloud_.fields.setTime(t);
    forces_.setTime(t);
}


bool Foam::phiSchemeMotion::setStrengths()
{
    scalar maxQ = 0;
    scalar maxGamma = 0;
    for (const emParticle& p : cloud_.particles)
    {
        maxQ = max(maxQ, mag(p.Q()));
        maxGamma = max(maxGamma, mag(p.gamma()));
    }
    return forces_.setStrengths(maxQ, maxGamma);
}


Foam::phiSchemeMotion::probeTrack Foam::phiSchemeMotion::track
(
    const label i,
    const emp::ParticleState& s,
    emParticle& probe
) const
{
    // Along the straight line from the step's start, as the cloud's move
    // will track the accepted end state (setTrackingVelocity): the same
    // displacement, the same patch rules, so the last iterate's probe
    // ends where the particle will
    const scalar dt = cloud_.fluid.mesh().time().deltaTValue();
    probe.U() = toFoam(s.v);
    probe.Ustep() = toFoam(s.r - start_[i].r)/dt;
    probe.stepFraction() = 0;
    emParticle::trackingData td(cloud_.particles, cloud_.patches, true);
    probe.move(cloud_.particles, td, dt);
    return {td.patchHits, td.switchProcessor};
}


inline Foam::vector Foam::phiSchemeMotion::meanFluidVelocity
(
    const label i,
    const scalar theta
) const
{
    // Uf1_ is set from the first solve on: not at theta = 0. At the
    // step's end (theta = 1, every one-sub-step solve) Uf0_ is not read:
    // 24 B per particle less of a pass whose cost is its memory traffic
    if (theta == 0)
    {
        return Uf0_[i];
    }
    if (theta == 1)
    {
        return Uf1_[i];
    }
    return (1 - theta)*Uf0_[i] + theta*Uf1_[i];
}


inline void Foam::phiSchemeMotion::linearizeAt
(
    const label i,
    const particleForceInput& in,
    emp::LinearizedForce& F,
    emp::LinearizedForce* Fcoupled
) const
{
    forces_.linearize(in, F, Fcoupled);
    if (pairs_.valid())
    {
        F.Fexplicit += pairs_->force(i);
    }
    if (breakdown_.active())
    {
        breakdown_.record(i, forces_, in, pairs_.get());
    }
}


void Foam::phiSchemeMotion::linearize
(
    const label i,
    const emp::ParticleState& s,
    const scalar theta,
    emp::LinearizedForce& F,
    emp::LinearizedForce* Fcoupled
) const
{
    const emParticle& p = *particles_[i];
    // Contact walls at the iterate's own (untracked) state: a centre
    // behind a contact wall is a failed iterate (wallInteraction.H), which
    // a probe stopped at the wall would hide
    const Eigen::Vector3d Fwall
    (
        walls_.valid()
      ? walls_->force(p, s.r, s.v)
      : Eigen::Vector3d::Zero()
    );
    if (!trackIterates_)
    {
        // Nothing depends on where the iterate is
        const vector x(toFoam(s.r));
        const vector v(toFoam(s.v));
        const vector Uf(meanFluidVelocity(i, theta));
        linearizeAt(i, {p, x, v, p.cell(), Uf, nullptr}, F, Fcoupled);
        F.Fexplicit += Fwall;
        return;
    }

    // The iterate located: the step's start is where the particle itself
    // is; any other iterate is where a copy of the particle tracked there
    // ends (its cell, tet and, after a patch: a rebound's reflection, a
    // cyclic's transform, a stop at a wall or a processor boundary, its
    // position and velocity)
    emParticle probe(p);
    const bool atStart = s.r == start_[i].r;
    const probeTrack t = atStart ? probeTrack{0, false} : track(i, s, probe);

    // A probe that left this processor through its first boundary face
    // stopped there: the iterate is evaluated at its own position, the
    // mesh fields extrapolated from the last cell here (at = nullptr);
    // analytic fields then see what they see in a serial run
    const bool beyond = t.leftProcessor && t.patchHits == 1;
    const bool moved = t.patchHits > 0 && !beyond;
    const particle* at =
        atStart ? static_cast<const particle*>(&p)
      : beyond ? nullptr
      : &probe;
    const label celli = atStart ? p.cell() : probe.cell();
    const vector x(moved ? probe.r() : toFoam(s.r));
    const vector v(moved ? probe.U() : toFoam(s.v));
    const vector Uf
    (
        pointwise_[i]
      ? fluidVelocity_.value(theta, x, celli, at)
      : meanFluidVelocity(i, theta)
    );
    linearizeAt(i, {p, x, v, celli, Uf, at}, F, Fcoupled);
    F.Fexplicit += Fwall;
}


inline Foam::scalar Foam::phiSchemeMotion::omegaH
(
    const emp::LinearizedForce& F,
    const label i,
    const scalar h
) const
{
    // No magnetic part: 0 without the norm and the division
    return F.Q == 0 ? 0 : mag(F.Q)*F.B.norm()*h/particles_[i]->mass();
}


inline Foam::scalar Foam::phiSchemeMotion::omegaH
(
    const label i,
    const scalar h
) const
{
    return omegaH(F1_[i], i, h);
}


inline Foam::scalar Foam::phiSchemeMotion::roundOff(const scalar omegaH)
{
    // The update's own round-off, relative to |v|: a few eps, times
    // 1 + omega h along B (particleUpdate.H), so that a tolerance near
    // machine precision is not asked of an iteration that cannot reach it
    return 16*std::numeric_limits<scalar>::epsilon()*(1 + omegaH);
}


inline void Foam::phiSchemeMotion::addToReport
(
    const label i,
    const label k,
    const scalar e1,
    const scalar ek,
    const scalar h
)
{
    // Eq. (7.14) on the particles' own iteration, in logs: for a particle
    // whose relative change fell from e_1 to e_k in k iterates, the dt
    // ratio that would reach the tolerance in desiredIterations iterates
    // if the contraction scales with h^2 (doc/numerics.md Sec. 5.3).
    // Only a particle that needed more than two iterates can ask for a
    // smaller step, so a scene whose particles converge in two pays one
    // comparison per particle
    const scalar tol = controls_.tolerance;
    const scalar Kd = controls_.desiredIterations;
    const scalar p = 2;
    report_.iterations = max(report_.iterations, k);
    const scalar m = particles_[i]->mass();
    report_.omegaH = max(report_.omegaH, omegaH(i, h));
    report_.hOverTau = max(report_.hOverTau, F1_[i].beta*h/m);
    if (k > 2 && e1 > tol && ek > 0)
    {
        const scalar logRatio =
            std::log(tol/e1)/(p*Kd) - std::log(ek/e1)/(p*k);
        report_.stepRatio = min(report_.stepRatio, std::exp(logRatio));
    }
}


inline void Foam::phiSchemeMotion::addChange(const label i)
{
    // Change from the previous iterate (the first solve's: the state at t)
    const std::vector<emp::ParticleState>& previous =
        firstSolve_ ? start_ : end_;
    report_.change += (next_[i].v - previous[i].v).norm();
    report_.magnitude += next_[i].v.norm();
}


inline Foam::phiSchemeMotion::particleIteration
Foam::phiSchemeMotion::iterate
(
    const label i,
    const label iter,
    const emp::ParticleState& s0,
    const emp::LinearizedForce& F0,
    const scalar theta,
    const scalar h
)
{
    // The force is built in a local and stored once: built in place, the
    // step would read back what it had just written into a line of the
    // list not yet in cache, and wait for it
    emp::LinearizedForce F1, P1;
    linearize(i, next_[i], theta, F1, coupledPart(P1));
    storeCoupled(coupled1_, i, P1);
    const emp::ParticleState trial = controls_.scheme.step
    (
        s0, F0, F1, particles_[i]->mass(), h
    );
    F1_[i] = F1;
    const scalar scale = max(trial.v.norm(), s0.v.norm());
    const scalar change = (trial.v - next_[i].v).norm();
    next_[i] = trial;
    return
    {
        (iter > 1 || !walls_.valid())
     && change <= max(controls_.tolerance, roundOff(omegaH(F1, i, h)))*scale,
        change/max(scale, VSMALL)
    };
}


inline bool Foam::phiSchemeMotion::exactIterate
(
    const label i,
    const emp::ParticleState& s0,
    const emp::LinearizedForce& F0,
    const scalar theta,
    const scalar h
)
{
    // The first iterate is the fixed point: the second would take the same
    // forces and return the same state with a change of 0, so it is
    // counted (k = 2), not computed, unless the first is already within
    // the tolerance of the start (k = 1), as iterate() would find. The
    // test in squares (no roots): it decides only the count reported
    // In a local, stored once (as in iterate)
    emp::LinearizedForce F1, P1;
    linearize(i, s0, theta, F1, coupledPart(P1));
    storeCoupled(coupled1_, i, P1);
    const scalar m = particles_[i]->mass();
    const emp::ParticleState trial =
        controls_.scheme.step(s0, F0, F1, m, h);
    F1_[i] = F1;
    const scalar change2 = (trial.v - s0.v).squaredNorm();
    const scalar scale2 = max(trial.v.squaredNorm(), s0.v.squaredNorm());
    const scalar omegaH = this->omegaH(F1, i, h);
    const scalar tol = max(controls_.tolerance, roundOff(omegaH));
    next_[i] = trial;
    report_.iterations =
        max(report_.iterations, change2 <= sqr(tol)*scale2 ? 1 : 2);
    report_.omegaH = max(report_.omegaH, omegaH);
    report_.hOverTau = max(report_.hOverTau, F1.beta*h/m);
    return true;
}


bool Foam::phiSchemeMotion::iterateParticle
(
    const label i,
    const emp::ParticleState& s0,
    const emp::LinearizedForce& F0,
    const scalar theta,
    const scalar h
)
{
    if (firstIterateExact_)
    {
        return exactIterate(i, s0, F0, theta, h);
    }

    // The particle's iterates one after the other, its data in cache; the
    // same iterates as a sweep over the cloud per iterate would take. The
    // first starts from the sub-step's start
    next_[i] = s0;
    scalar first = 0;
    scalar last = 0;
    label k = 0;
    bool converged = false;
    while (!converged && k < controls_.maxIterations)
    {
        const particleIteration it = iterate(i, ++k, s0, F0, theta, h);
        converged = it.converged;
        first = k == 1 ? it.relativeChange : first;
        last = it.relativeChange;
    }
    addToReport(i, k, first, last, h);
    return converged;
}


void Foam::phiSchemeMotion::iterateSubStep(const label sub, const scalar h)
{
    const label n = particles_.size();
    const scalar theta = scalar(sub + 1)/controls_.subSteps;
    const std::vector<emp::ParticleState>& s0 = subStart(sub);
    const std::vector<emp::LinearizedForce>& F0 = subStartForce(sub);
    label nUnconverged = 0;

    if (!pairs_.valid())
    {
        // Without pair forces each particle iterates on its own, in one
        // pass over the cloud: at the first sub-step its fluid velocity at
        // t + dt is taken there, at the last its change from the previous
        // solve's end (in cloud order, as a pass of their own would sum)
        const bool first = sub == 0;
        const bool last = sub + 1 == controls_.subSteps;
        for (label i = 0; i < n; ++i)
        {
            if (first)
            {
                Uf1_[i] =
                    cloud_.exchange.meanFluidVelocity(cloud_.fluid.U(), i);
            }
            if (!iterateParticle(i, s0[i], F0[i], theta, h))
            {
                ++nUnconverged;
            }
            if (last)
            {
                addChange(i);
            }
        }
        report_.notConverged += nUnconverged;
        return;
    }

    // With pair forces the whole cloud iterates, a pair evaluation per
    // iterate, every particle at every iterate (so all take the same
    // count). Per particle: its relative change at the first iterate (the
    // step's own increment) and at the last, for the step control
    firstChange_.assign(std::size_t(n), 0);
    lastChange_.assign(std::size_t(n), 0);
    label iter = 0;
    label done = 0;
    bool more = true;
    while (more && iter++ < controls_.maxIterations)
    {
        pairs_->evaluate(next_, h);
        nUnconverged = 0;
        for (label i = 0; i < n; ++i)
        {
            const particleIteration it =
                iterate(i, iter, s0[i], F0[i], theta, h);
            if (iter == 1)
            {
                firstChange_[i] = it.relativeChange;
            }
            lastChange_[i] = it.relativeChange;
            if (!it.converged)
            {
                ++nUnconverged;
            }
        }
        done = iter;
        // Every processor iterates alike (each evaluation exchanges the
        // particles), and at least twice: the first iterate is the start
        // state, so only the second sees the pair forces at the new
        // positions (a contact that begins within the sub-step)
        more = iter < 2 || returnReduce(nUnconverged, sumOp<label>()) > 0;
    }
    report_.notConverged += nUnconverged;
    for (label i = 0; i < n; ++i)
    {
        addToReport(i, done, firstChange_[i], lastChange_[i], h);
    }
}


emp::ParticleState
Foam::phiSchemeMotion::integrateAlone(const label i, const label n)
{
    const Time& time = cloud_.fluid.mesh().time();
    const scalar dt = time.deltaTValue();
    const scalar t0 = time.value() - dt;
    const scalar h = dt/n;
    const scalar m = particles_[i]->mass();
    emp::ParticleState s = start_[i];
    emp::LinearizedForce F0 = F0_[i];
    emp::LinearizedForce F1;
    for (label sub = 0; sub < n; ++sub)
    {
        const scalar theta = scalar(sub + 1)/n;
        setTime(t0 + (sub + 1)*h);
        emp::ParticleState next = s;
        for (label iter = 0; iter < controls_.maxIterations; ++iter)
        {
            linearize(i, next, theta, F1, nullptr);
            const emp::ParticleState trial =
                controls_.scheme.step(s, F0, F1, m, h);
            const scalar change = (trial.v - next.v).norm();
            next = trial;
            if (change <= controls_.tolerance*next.v.norm())
            {
                break;
            }
        }
        F0 = F1;
        s = next;
    }
    return s;
}


void Foam::phiSchemeMotion::estimateError()
{
    // Richardson: the step's error is (coarse - fine) 2^p/(2^p - 1) for a
    // method of order p (2 for phi = 0.5, else 1). Both runs freeze the
    // particle's pair force, so the estimate is the integration error of
    // its own forces (doc/numerics.md Sec. 5.4)
    stepError_ = errorEstimate();
    const label nSub = controls_.subSteps;
    const bool secondOrder =
        controls_.scheme.scheme == emp::StepScheme::type::exponential
     || mag(controls_.scheme.phi - 0.5) < SMALL;
    const scalar p = secondOrder ? 2 : 1;
    const scalar factor = std::pow(2.0, p)/(std::pow(2.0, p) - 1);
    const label n = min(controls_.errorSamples, particles_.size());
    for (label i = 0; i < n; ++i)
    {
        const emp::ParticleState coarse = integrateAlone(i, nSub);
        const emp::ParticleState fine = integrateAlone(i, 2*nSub);
        stepError_.position =
            max(stepError_.position, factor*(coarse.r - fine.r).norm());
        stepError_.velocity =
            max(stepError_.velocity, factor*(coarse.v - fine.v).norm());
    }
    stepError_.samples = returnReduce(n, sumOp<label>());
    reduce(stepError_.position, maxOp<scalar>());
    reduce(stepError_.velocity, maxOp<scalar>());

    // The fields back at the step's end, exactly as solve() left them
    const Time& time = cloud_.fluid.mesh().time();
    const scalar dt = time.deltaTValue();
    setTime(time.value() - dt + nSub*(dt/nSub));
}


void Foam::phiSchemeMotion::closeSubStep(const label sub, const scalar h)
{
    const label nSub = controls_.subSteps;
    const label n = particles_.size();
    const std::vector<emp::ParticleState>& s0 = subStart(sub);
    const std::vector<emp::LinearizedForce>& F0 = subStartForce(sub);
    const std::vector<emp::CoupledForce>& P0 =
        sub == 0 ? coupled0_ : coupled0sub_;
    // One-way: nothing is averaged for the fluid (the coupled lists are
    // empty)
    if (twoWay_)
    {
        for (label i = 0; i < n; ++i)
        {
            stepCoupled_[i] += controls_.scheme.meanForce
            (
                s0[i], next_[i], F0[i], F1_[i],
                emp::fromCoupled(P0[i]), emp::fromCoupled(coupled1_[i]),
                particles_[i]->mass(), h
            )/nSub;
        }
    }

    // The next sub-step starts here (none after the last: the step's end
    // is next_)
    if (sub + 1 < nSub)
    {
        s_.assign(next_.begin(), next_.end());
        F0sub_.assign(F1_.begin(), F1_.end());
        coupled0sub_.assign(coupled1_.begin(), coupled1_.end());
    }
    if (pairs_.valid())
    {
        pairs_->acceptSubStep();
    }
}


namespace
{

//- How far past the last particle found the held forces are searched:
//  the particles removed in a row between two kept ones
const Foam::label heldWindow = 64;


//- Room for n entries and an eighth more. A processor's count grows by
//  the particles that arrive; a list that grows past its capacity
//  reallocates (std::vector and DynamicList to twice their size) and
//  copies into, so first touches, a new block: at 5e5 particles per
//  processor some 200 MB at each new high of the count. Room that is
//  reserved but not used is not touched, so it takes no memory
template<class T>
void reserveFor(std::vector<T>& list, const Foam::label n)
{
    if (Foam::label(list.capacity()) < n)
    {
        list.reserve(n + n/8 + 64);
    }
}

template<class T, int SizeMin>
void reserveFor(Foam::DynamicList<T, SizeMin>& list, const Foam::label n)
{
    if (list.capacity() < n)
    {
        list.setCapacity(n + n/8 + 64);
    }
}


bool sameVector(const Foam::vector& a, const Foam::vector& b)
{
    // Bit for bit (VectorSpace's == allows a difference of VSMALL)
    return a.x() == b.x() && a.y() == b.y() && a.z() == b.z();
}


bool sameForce(const emp::LinearizedForce& a, const emp::LinearizedForce& b)
{
    return
        a.Q == b.Q && a.B == b.B && a.beta == b.beta && a.u == b.u
     && a.Fexplicit == b.Fexplicit;
}

} // End anonymous namespace


void Foam::phiSchemeMotion::startForce
(
    const label i,
    const volVectorField& U0,
    const label from
)
{
    Uf0_[i] = cloud_.exchange.meanFluidVelocity(U0, i);
    ++nStartForces_;
    if (from >= 0 && sameVector(Uf0_[i], Uf1_[from]))
    {
        // Its inputs are those of the previous step's end force, which
        // F0_[from] holds: the particle, the fluid velocity, and fields
        // that do not change in time (holdEndForce_). from >= i: the
        // list only lost particles before it, so its entry moves down
        // (in place when no particle before it left: nothing to copy,
        // and its 88 bytes are not read here at all)
        if (from != i)
        {
            F0_[i] = F0_[from];
            if (twoWay_)
            {
                coupled0_[i] = coupled0_[from];
            }
        }
        ++nHeld_;
        if (emParticleCloud::debug)
        {
            checkHeldForce(i);
        }
        return;
    }
    // In a local, stored once (as in iterate)
    emp::LinearizedForce F, P;
    linearize(i, start_[i], 0, F, coupledPart(P));
    F0_[i] = F;
    storeCoupled(coupled0_, i, P);
}


void Foam::phiSchemeMotion::checkHeldForce(const label i) const
{
    emp::LinearizedForce F, Fcoupled;
    linearize(i, start_[i], 0, F, coupledPart(Fcoupled));
    if
    (
        !sameForce(F, F0_[i])
     || (twoWay_ && !sameForce(Fcoupled, emp::fromCoupled(coupled0_[i])))
    )
    {
        FatalErrorInFunction
            << "Particle " << particles_[i]->id() << " holds F(t) "
            << toFoam(F0_[i].Fexplicit) << " (beta " << F0_[i].beta
            << ", u " << toFoam(F0_[i].u) << ") from the step before; its"
            << " linearization gives " << toFoam(F.Fexplicit) << " (beta "
            << F.beta << ", u " << toFoam(F.u) << ")" << abort(FatalError);
    }
}


void Foam::phiSchemeMotion::storeCoupled
(
    std::vector<emp::CoupledForce>& list,
    const label i,
    const emp::LinearizedForce& P
) const
{
    if (twoWay_ && !emp::toCoupled(P, list[i]))
    {
        FatalErrorInFunction
            << "Particle " << particles_[i]->id() << ": its coupled force"
            << " (the forces that react on the fluid) has a magnetic part"
            << " Q v x B, which the two-way coupling does not keep; only"
            << " drag is coupled" << abort(FatalError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::phiSchemeMotion::phiSchemeMotion
(
    const dictionary& cloudProperties,
    const context& cloud
)
:
    particleMotion(cloud),
    controls_(readControls(cloudProperties.subDict("integration"))),
    forces_
    (
        cloudProperties.subDict("forces"),
        cloud.fields,
        cloud.fluid
    ),
    pairs_
    (
        pairInteraction::New
        (
            cloud.fluid.mesh(),
            cloudProperties,
            cloud.patches.periodicTranslations(),
            cloud.particles,
            &cloud.fields
        )
    ),
    walls_
    (
        wallInteraction::New(cloud.fluid.mesh(), cloud.patches, cloud.particles)
    ),
    breakdown_
    (
        cloudProperties, forces_, pairs_.get(), controls_.scheme.phi,
        controls_.subSteps
    ),
    fluidVelocity_(cloud.fluid.mesh(), cloudProperties),
    usesFluid_(forces_.find("drag") != nullptr),
    trackIterates_
    (
        (usesFluid_ && fluidVelocity_.interpolated())
     || !cloud.fields.uniformInSpace()
    ),
    firstIterateExact_
    (
        !trackIterates_ && !pairs_.valid() && !walls_.valid()
     && forces_.velocityIndependentLinearization()
    ),
    twoWay_(cloud.exchange.twoWay()),
    holdEndForce_
    (
        // The force breakdown records each evaluation
        firstIterateExact_ && cloud.fields.steady() && !breakdown_.enabled()
    ),
    endForceHeld_(false),
    firstSolve_(true),
    nHeld_(0),
    nStartForces_(0),
    report_(),
    nAccepted_(0),
    stepError_(),
    trackingDt_(0)
{
    if
    (
        breakdown_.enabled()
     && controls_.scheme.scheme == emp::StepScheme::type::exponential
    )
    {
        // The breakdown weights each model's force at the sub-step's ends
        // by phi; the exponential step weights them by its exact integral
        FatalIOErrorInFunction(cloudProperties)
            << "writeForces yes in " << cloudProperties.name()
            << " is available with integration { scheme phi; } only, not"
            << " with scheme exponential" << exit(FatalIOError);
    }
    if (breakdown_.enabled() && walls_.valid())
    {
        FatalIOErrorInFunction(cloudProperties)
            << "writeForces yes in " << cloudProperties.name()
            << " does not record the force of contact walls yet: use"
            << " writeForces no with patches of type contact"
            << exit(FatalIOError);
    }
    setStrengths();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::phiSchemeMotion::beginStep()
{
    const Time& time = cloud_.fluid.mesh().time();
    const scalar dt = time.deltaTValue();
    const volVectorField& U0 = cloud_.fluid.U().oldTime();
    const scalarField& V = cloud_.fluid.mesh().V();
    const label n = cloud_.particles.size();

    // The last solve's end forces (F0_ takes them) and the ids of their
    // particles (ids_), in the list's order then: the move removes
    // particles and appends arrivals, so a particle kept is found at or
    // after its new place, within a few entries past the previous one
    // found (startForce then compares its fluid velocity). The lists keep
    // the old entries until the pass has read them
    const label nHeld =
        endForceHeld_
      ? min(min(label(F1_.size()), Uf1_.size()), ids_.size())
      : 0;
    endForceHeld_ = false;
    firstSolve_ = true;
    if (nHeld > 0)
    {
        std::swap(F0_, F1_);
        std::swap(coupled0_, coupled1_);
    }
    const label nRead = max(n, nHeld);

    // Room for the step's lists (those of the solve too, and the two
    // that swap with them), so that a count that grows does not
    // reallocate them
    reserveFor(particles_, n);
    reserveFor(start_, n);
    reserveFor(end_, n);
    reserveFor(next_, n);
    reserveFor(Uf0_, n);
    reserveFor(Uf1_, nRead);
    reserveFor(F0_, nRead);
    reserveFor(F1_, nRead);
    if (holdEndForce_)
    {
        reserveFor(ids_, nRead);
    }
    if (twoWay_)
    {
        reserveFor(coupled0_, nRead);
        reserveFor(coupled1_, nRead);
        reserveFor(stepCoupled_, n);
    }
    ids_.setSize(holdEndForce_ ? nRead : 0);

    particles_.setSize(n);
    start_.resize(n);
    F0_.resize(nRead);
    coupled0_.resize(twoWay_ ? nRead : 0);
    end_.resize(n);
    Uf0_.setSize(n);
    pointwise_.assign(n, false);
    const bool interpolated = usesFluid_ && fluidVelocity_.interpolated();
    if (interpolated)
    {
        fluidVelocity_.setOld(U0);
    }

    // A force named at zero strength stays so until a particle gives it
    // one (an injection): only then is the cloud scanned each step
    if (!forces_.zeroStrength().empty() && setStrengths())
    {
        Info<< "Cloud " << cloud_.particles.name() << " at t = "
            << time.value() - dt << ": a particle gave a force strength;"
            << " named at zero strength, not evaluated now:";
        describeZeroStrength(Info);
    }

    // The fields and forces at t, for the old-time force F(t), Eq. (5.11)
    setTime(time.value() - dt);
    if (walls_.valid())
    {
        walls_->setSubStep(dt/controls_.subSteps);
    }
    breakdown_.beginStep(n, time.writeTime());

    // The positions are the particles' own (no barycentric-to-Cartesian
    // conversion). Where the iterates are located, the evaluation at the
    // step's start uses the particle's tet and barycentric coordinates:
    // a particle that lags (lazy tracking) is tracked to its position.
    // One pass over the cloud: its state at t (also the previous iterate
    // of the first solve), the cells inside it and, without pair forces,
    // F(t) of a particle whose cells are all on this processor (the
    // others' once the processors have shared their parts)
    const bool withPairs = pairs_.valid();
    deferred_.clear();
    cloud_.exchange.beginFindCells(n);
    label i = 0;
    label nextHeld = 0;
    for (emParticle& p : cloud_.particles)
    {
        particles_[i] = &p;
        if (trackIterates_)
        {
            p.catchUp(cloud_.fastCells);
        }
        if (interpolated)
        {
            pointwise_[i] = fluidVelocity_.pointwise(p, V[p.cell()]);
        }
        const point& x0 = p.r();
        start_[i] = {toEigen(x0), toEigen(p.U())};
        cloud_.exchange.findCells(i, p, x0);
        label from = -1;
        if (holdEndForce_)
        {
            // Ids are unique over the run; a particle not found within
            // the window (arrived, or the list was sorted) is linearized
            const label id = p.id();
            const label end = min(nextHeld + heldWindow, nHeld);
            for (label k = nextHeld; k < end; ++k)
            {
                if (ids_[k] == id)
                {
                    from = k;
                    nextHeld = k + 1;
                    break;
                }
            }
            ids_[i] = id;
        }
        if (!withPairs)
        {
            if (cloud_.exchange.allCellsHere(i))
            {
                startForce(i, U0, from);
            }
            else
            {
                deferred_.append(i);
            }
        }
        ++i;
    }
    F0_.resize(n);
    coupled0_.resize(twoWay_ ? n : 0);
    ids_.setSize(holdEndForce_ ? n : 0);
    cloud_.exchange.endFindCells();

    // With pair forces, F(t) of every particle after their evaluation
    if (withPairs)
    {
        pairs_->recordLaws(breakdown_.active());
        pairs_->beginStep(cloud_.particles);
        pairs_->evaluate(start_, dt/controls_.subSteps, true);
    }
    cloud_.exchange.shareFluidVelocity(U0);
    if (withPairs)
    {
        for (i = 0; i < n; ++i)
        {
            startForce(i, U0);
        }
    }
    for (const label j : deferred_)
    {
        startForce(j, U0);
    }
    if (breakdown_.active())
    {
        breakdown_.start(start_);
    }
}


Foam::particleMotion::iterationChange Foam::phiSchemeMotion::solve()
{
    const Time& time = cloud_.fluid.mesh().time();
    const scalar dt = time.deltaTValue();
    const scalar t0 = time.value() - dt;
    const label nSub = controls_.subSteps;
    const scalar h = dt/nSub;
    const label n = particles_.size();

    // Fluid velocity over each particle at t + dt (frozen fluid iterate)
    if (usesFluid_ && fluidVelocity_.interpolated())
    {
        fluidVelocity_.setNew(cloud_.fluid.U());
    }
    Uf1_.setSize(n);
    cloud_.exchange.shareFluidVelocity(cloud_.fluid.U());
    if (pairs_.valid())
    {
        // Without pair forces taken in the first sub-step's pass
        for (label i = 0; i < n; ++i)
        {
            Uf1_[i] = cloud_.exchange.meanFluidVelocity(cloud_.fluid.U(), i);
        }
    }

    // The iterates start from the state at t: without pair forces each
    // particle's own pass sets its first (iterateParticle)
    if (pairs_.valid())
    {
        next_.assign(start_.begin(), start_.end());
        pairs_->restoreStepStart();
    }
    else
    {
        next_.resize(n);
    }
    F1_.resize(n);
    coupled1_.resize(twoWay_ ? n : 0);
    stepCoupled_.assign(twoWay_ ? n : 0, Eigen::Vector3d::Zero());
    report_ = iterationChange();
    if (walls_.valid())
    {
        walls_->clearCrossings();
    }
    report_.exactGyration =
        controls_.scheme.scheme == emp::StepScheme::type::exponential;

    if (breakdown_.active())
    {
        breakdown_.beginSolve();
    }
    for (label sub = 0; sub < nSub; ++sub)
    {
        setTime(t0 + (sub + 1)*h);
        iterateSubStep(sub, h);
        closeSubStep(sub, h);
        if (breakdown_.active())
        {
            breakdown_.closeSubStep(next_);
        }
    }

    // Change from the previous iterate (without pair forces summed in the
    // last sub-step's pass); the step's end is next_, which the next solve
    // starts again from start_
    if (pairs_.valid())
    {
        for (label i = 0; i < n; ++i)
        {
            addChange(i);
        }
    }
    std::swap(end_, next_);
    firstSolve_ = false;

    if (cloud_.exchange.twoWay())
    {
        cloud_.exchange.setReverseForce(stepCoupled_);
    }

    // F1_, coupled1_ and Uf1_ hold the end of this solve, the particles
    // those of ids_
    endForceHeld_ = holdEndForce_;

    reduce(report_.change, sumOp<scalar>());
    reduce(report_.magnitude, sumOp<scalar>());
    reduce(report_.stepRatio, minOp<scalar>());
    reduce(report_.notConverged, sumOp<label>());
    if (walls_.valid())
    {
        // A centre on or behind a contact wall: the step is rejected
        report_.notConverged += walls_->takeCrossings();
    }
    reduce(report_.iterations, maxOp<label>());
    reduce(report_.omegaH, maxOp<scalar>());
    reduce(report_.hOverTau, maxOp<scalar>());
    return report_;
}


void Foam::phiSchemeMotion::setTrackingVelocity
(
    const label i,
    emParticle& p
) const
{
    p.U() = toFoam(end_[i].v);
    p.Ustep() = toFoam(end_[i].r - start_[i].r)/trackingDt_;
}


void Foam::phiSchemeMotion::acceptStep()
{
    // The particles' tracking velocities are set after this (nothing here
    // reads them)
    trackingDt_ = cloud_.fluid.mesh().time().deltaTValue();
    if (breakdown_.active())
    {
        breakdown_.accept(particles_, cloud_.fluid.mesh().time().value());
    }
    if (pairs_.valid())
    {
        pairs_->endStep();
    }

    // The step is accepted: estimate its error every errorInterval steps
    // (last: its runs must not enter the force breakdown's record)
    ++nAccepted_;
    stepError_ = errorEstimate();
    if
    (
        controls_.errorInterval > 0
     && nAccepted_ % controls_.errorInterval == 0
    )
    {
        estimateError();
    }
}


void Foam::phiSchemeMotion::describe(Ostream& os) const
{
    os  << "motion dynamic, ";
    if (controls_.scheme.scheme == emp::StepScheme::type::exponential)
    {
        os  << "exponential step (v x B and drag exact)";
    }
    else
    {
        os  << "phi-scheme phi = " << controls_.scheme.phi;
    }
    os  << ", tolerance " << controls_.tolerance << ", at most "
        << controls_.maxIterations << " iterations";
    if (controls_.subSteps > 1)
    {
        os  << ", " << controls_.subSteps << " sub-steps per fluid step";
    }
    if (trackIterates_)
    {
        os  << ", iterates tracked for the fields at their positions";
    }
}


Foam::particleMotion::fluidResponse
Foam::phiSchemeMotion::responseToFluid() const
{
    const label nTotal =
        returnReduce(cloud_.particles.size(), sumOp<label>());
    if (!usesFluid_ || nTotal == 0)
    {
        return {0, 0};
    }
    // d|dv|/dt <= (|J| |du| - beta |dv|)/m with |J| <= 2 beta (v x B does
    // no work on dv): |dv| <= 2 min(1, beta dt/m) |du|
    const scalar response =
        2*min(scalar(1), report_.hOverTau*controls_.subSteps);
    const scalarField& V = cloud_.fluid.mesh().V();
    bool cellwise = !fluidVelocity_.interpolated();
    perCell_.setSize(V.size(), 0);
    label most = 0;
    for (const emParticle& p : cloud_.particles)
    {
        if (!cellwise || !smallerThanCell(p.R(), V[p.cell()]))
        {
            cellwise = false;
            break;
        }
        most = max(most, ++perCell_[p.cell()]);
    }
    for (const emParticle& p : cloud_.particles)
    {
        perCell_[p.cell()] = 0;
    }
    if (!returnReduce(cellwise, andOp<bool>()))
    {
        return {nTotal, response};
    }
    return {returnReduce(most, maxOp<label>()), response};
}


void Foam::phiSchemeMotion::describeEffects(Ostream& os) const
{
    forces_.describe(os);
    if (usesFluid_)
    {
        os  << "    ";
        fluidVelocity_.describe(os);
        os  << nl;
    }
    cloud_.fields.describe(os);
    if (pairs_.valid())
    {
        os  << "    ";
        pairs_->describe(os);
        os  << nl;
    }
    if (walls_.valid())
    {
        os  << "    ";
        walls_->describe(os);
        os  << nl;
    }
    wordList inactive(forces_.inactive());
    if (!pairs_.valid())
    {
        inactive.append("pairInteractions");
    }
    os  << "    named at zero strength, not evaluated:";
    describeZeroStrength(os);
    os  << "    not simulated:";
    for (const word& name : inactive)
    {
        os  << ' ' << name;
    }
    os  << (inactive.empty() ? " -" : "") << nl;
}


void Foam::phiSchemeMotion::describeZeroStrength(Ostream& os) const
{
    const wordList names(forces_.zeroStrength());
    for (const word& name : names)
    {
        os  << ' ' << name;
    }
    os  << (names.empty() ? " -" : "") << nl;
}


void Foam::phiSchemeMotion::info(Ostream& os) const
{
    // report_ is already reduced: this prints what the accepted solve did
    os  << ", iterations <= " << report_.iterations << ", omega h <= "
        << report_.omegaH << ", h/tau_p <= " << report_.hOverTau;
    if (holdEndForce_)
    {
        os  << ", F(t) of " << returnReduce(nHeld_, sumOp<label>())
            << " of " << returnReduce(nStartForces_, sumOp<label>())
            << " particle-steps held from the step before";
        if (emParticleCloud::debug)
        {
            os  << " (checked)";
        }
    }
    if (pairs_.valid())
    {
        pairs_->info(os);
    }
}


// ************************************************************************* //
