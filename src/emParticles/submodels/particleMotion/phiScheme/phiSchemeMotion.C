/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "phiSchemeMotion.H"
#include "eigenVector.H"
#include "checkedRead.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(phiSchemeMotion, 0);
    addToRunTimeSelectionTable(particleMotion, phiSchemeMotion, dictionary);
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::phiSchemeMotion::integrationControls
Foam::phiSchemeMotion::readControls(const dictionary& dict)
{
    checkKeys(dict, {"phi", "tolerance", "maxIterations", "subSteps"});
    return
    {
        readInRange(dict, "phi", 0, 1),
        readInRange(dict, "tolerance", SMALL*SMALL, 0.1),
        label(readInRange(dict, "maxIterations", 1, labelMax)),
        label(readInRange(dict, "subSteps", 1, 1e6, 1))
    };
}


void Foam::phiSchemeMotion::setTime(const scalar t)
{
    cloud_.fields.setTime(t);
    forces_.setTime(t);
}


void Foam::phiSchemeMotion::linearize
(
    const label i,
    const emp::ParticleState& s,
    const vector& Uf,
    emp::LinearizedForce& F,
    emp::LinearizedForce& Fcoupled
) const
{
    const emParticle& p = *particles_[i];
    const vector x(toFoam(s.r));
    const vector v(toFoam(s.v));
    forces_.linearize({p, x, v, p.cell(), Uf}, F, Fcoupled);
    if (pairs_.valid())
    {
        F.Fexplicit += pairs_->force(i);
    }
}


void Foam::phiSchemeMotion::iterateSubStep(const label sub, const scalar h)
{
    const label n = particles_.size();
    const scalar theta = scalar(sub + 1)/controls_.subSteps;
    const bool withPairs = pairs_.valid();

    // Fixed-point iteration over the nonlinear forces: per particle without
    // pair forces, over the whole cloud with them
    std::vector<bool> converged(std::size_t(n), false);
    label nUnconverged = n;
    label iter = 0;
    bool iterate = true;
    while (iterate && iter++ < controls_.maxIterations)
    {
        if (withPairs)
        {
            pairs_->evaluate(next_, h);
        }
        nUnconverged = 0;
        for (label i = 0; i < n; ++i)
        {
            if (converged[i] && !withPairs)
            {
                continue;
            }
            const vector Uf = (1 - theta)*Uf0_[i] + theta*Uf1_[i];
            linearize(i, next_[i], Uf, F1_[i], coupled1_[i]);
            const emp::ParticleState trial = emp::particleUpdate
            (
                s_[i], F0sub_[i], F1_[i], particles_[i]->mass(), h,
                controls_.phi
            );
            converged[i] =
                (trial.v - next_[i].v).norm()
             <= controls_.tolerance*max(trial.v.norm(), s_[i].v.norm());
            next_[i] = trial;
            if (!converged[i])
            {
                ++nUnconverged;
            }
        }
        // With pair forces every processor iterates alike (each evaluation
        // exchanges the particles), and at least twice: the first iterate
        // is the start state, so only the second sees the pair forces at
        // the new positions (a contact that begins within the sub-step)
        iterate =
            withPairs
          ? iter < 2 || returnReduce(nUnconverged, sumOp<label>()) > 0
          : nUnconverged > 0;
    }
    maxIterationsUsed_ = max(maxIterationsUsed_, iter);
    nNotConverged_ = max(nNotConverged_, nUnconverged);
}


void Foam::phiSchemeMotion::closeSubStep()
{
    const scalar phi = controls_.phi;
    const label nSub = controls_.subSteps;
    forAll(particles_, i)
    {
        const Eigen::Vector3d coupled1 =
            emp::linearizedForce(coupled1_[i], next_[i].v);
        stepCoupled_[i] += (phi*coupled1 + (1 - phi)*coupled0sub_[i])/nSub;
        F0sub_[i] = emp::linearizedForce(F1_[i], next_[i].v);
        coupled0sub_[i] = coupled1;
        s_[i] = next_[i];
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
            cloud.patches.periodicDirections(),
            cloud.particles
        )
    ),
    maxIterationsUsed_(0),
    nNotConverged_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::phiSchemeMotion::beginStep()
{
    const Time& time = cloud_.fluid.mesh().time();
    const scalar dt = time.deltaTValue();
    const volVectorField& U0 = cloud_.fluid.U().oldTime();
    const label n = cloud_.particles.size();

    particles_.setSize(n);
    start_.resize(n);
    F0_.resize(n);
    coupled0_.resize(n);
    Uf0_.setSize(n);
    x0_.setSize(n);

    // One barycentric-to-Cartesian conversion per particle and step
    label i = 0;
    for (const emParticle& p : cloud_.particles)
    {
        particles_[i] = &p;
        x0_[i] = p.position();
        start_[i] = {toEigen(x0_[i]), toEigen(p.U())};
        ++i;
    }
    end_ = start_;
    cloud_.exchange.findCells(cloud_.particles, x0_);

    // Old-time force F(t) of every particle, Eq. (5.11)
    setTime(time.value() - dt);
    if (pairs_.valid())
    {
        pairs_->beginStep(cloud_.particles);
        pairs_->evaluate(start_, dt/controls_.subSteps);
    }
    for (i = 0; i < n; ++i)
    {
        Uf0_[i] = cloud_.exchange.meanFluidVelocity(U0, i);
        emp::LinearizedForce F, Fcoupled;
        linearize(i, start_[i], Uf0_[i], F, Fcoupled);
        F0_[i] = emp::linearizedForce(F, start_[i].v);
        coupled0_[i] = emp::linearizedForce(Fcoupled, start_[i].v);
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
    Uf1_.setSize(n);
    for (label i = 0; i < n; ++i)
    {
        Uf1_[i] = cloud_.exchange.meanFluidVelocity(cloud_.fluid.U(), i);
    }

    s_ = start_;
    next_ = start_;
    F0sub_ = F0_;
    coupled0sub_ = coupled0_;
    F1_.resize(n);
    coupled1_.resize(n);
    stepCoupled_.assign(n, Eigen::Vector3d::Zero());
    maxIterationsUsed_ = 0;
    nNotConverged_ = 0;

    for (label sub = 0; sub < nSub; ++sub)
    {
        setTime(t0 + (sub + 1)*h);
        iterateSubStep(sub, h);
        closeSubStep();
    }

    // Change from the previous iterate (iterate 0: the state at t)
    iterationChange change{0, 0};
    for (label i = 0; i < n; ++i)
    {
        change.change += (s_[i].v - end_[i].v).norm();
        change.magnitude += s_[i].v.norm();
    }
    end_ = s_;

    if (cloud_.exchange.twoWay())
    {
        cloud_.exchange.setReverseForce(stepCoupled_);
    }

    reduce(change.change, sumOp<scalar>());
    reduce(change.magnitude, sumOp<scalar>());
    return change;
}


void Foam::phiSchemeMotion::setTrackingVelocities()
{
    const scalar dt = cloud_.fluid.mesh().time().deltaTValue();
    label i = 0;
    for (emParticle& p : cloud_.particles)
    {
        p.U() = toFoam(end_[i].v);
        p.Ustep() = toFoam(end_[i].r - start_[i].r)/dt;
        ++i;
    }
}


void Foam::phiSchemeMotion::describe(Ostream& os) const
{
    os  << "motion dynamic, phi-scheme phi = " << controls_.phi
        << ", tolerance " << controls_.tolerance << ", at most "
        << controls_.maxIterations << " iterations";
    if (controls_.subSteps > 1)
    {
        os  << ", " << controls_.subSteps << " sub-steps per fluid step";
    }
}


void Foam::phiSchemeMotion::describeEffects(Ostream& os) const
{
    forces_.describe(os);
    cloud_.fields.describe(os);
    if (pairs_.valid())
    {
        os  << "    ";
        pairs_->describe(os);
        os  << nl;
    }
    wordList inactive(forces_.inactive());
    if (!pairs_.valid())
    {
        inactive.append("pairInteractions");
    }
    os  << "    not simulated:";
    for (const word& name : inactive)
    {
        os  << ' ' << name;
    }
    os  << (inactive.empty() ? " -" : "") << nl;
}


void Foam::phiSchemeMotion::info(Ostream& os) const
{
    os  << ", iterations <= "
        << returnReduce(maxIterationsUsed_, maxOp<label>());
    const label nBad = returnReduce(nNotConverged_, sumOp<label>());
    if (nBad)
    {
        os  << ", " << nBad << " NOT CONVERGED";
    }
}


// ************************************************************************* //
