/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "forceBreakdown.H"
#include "checkedRead.H"
#include "eigenVector.H"
#include "IOField.H"

namespace
{

Foam::wordList modelNames
(
    const Foam::particleForceList& forces,
    const Foam::pairInteraction* pairs
)
{
    Foam::wordList names(forces.names());
    if (pairs)
    {
        names.append(pairs->lawNames());
    }
    return names;
}

} // End anonymous namespace


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::forceBreakdown::evaluate
(
    const std::vector<emp::ParticleState>& s,
    std::vector<Eigen::Vector3d>& F
) const
{
    const label nM = nModels();
    F.resize(std::size_t(n_*nM));
    for (label i = 0; i < n_; ++i)
    {
        for (label k = 0; k < nM; ++k)
        {
            F[i*nM + k] = emp::linearizedForce(lin_[i*nM + k], s[i].v);
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::forceBreakdown::forceBreakdown
(
    const dictionary& cloudProperties,
    const particleForceList& forces,
    const pairInteraction* pairs,
    const scalar phi,
    const label nSubSteps
)
:
    enabled_(readYesNo(cloudProperties, "writeForces", false)),
    names_(modelNames(forces, pairs)),
    nForces_(forces.size()),
    phi_(phi),
    nSub_(nSubSteps),
    active_(false),
    n_(0),
    acceptedTime_(-GREAT)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::forceBreakdown::beginStep(const label n, const bool writeTime)
{
    active_ = enabled_ && writeTime;
    n_ = n;
    if (active_)
    {
        lin_.assign(std::size_t(n*nModels()), emp::noForce());
    }
}


void Foam::forceBreakdown::record
(
    const label i,
    const particleForceList& forces,
    const particleForceInput& in,
    const pairInteraction* pairs
)
{
    const label nM = nModels();
    std::vector<emp::LinearizedForce> each;
    forces.linearizeEach(in, each);
    for (label k = 0; k < nForces_; ++k)
    {
        lin_[i*nM + k] = each[k];
    }
    for (label k = nForces_; k < nM; ++k)
    {
        emp::LinearizedForce F = emp::noForce();
        F.Fexplicit = pairs->lawForce(k - nForces_, i);
        lin_[i*nM + k] = F;
    }
}


void Foam::forceBreakdown::start(const std::vector<emp::ParticleState>& s)
{
    evaluate(s, Fstart_);
}


void Foam::forceBreakdown::beginSolve()
{
    F0_ = Fstart_;
    mean_.assign(Fstart_.size(), Eigen::Vector3d::Zero());
}


void Foam::forceBreakdown::closeSubStep
(
    const std::vector<emp::ParticleState>& s
)
{
    std::vector<Eigen::Vector3d> F1;
    evaluate(s, F1);
    for (std::size_t j = 0; j < F1.size(); ++j)
    {
        mean_[j] += (phi_*F1[j] + (1 - phi_)*F0_[j])/nSub_;
    }
    F0_.swap(F1);
}


void Foam::forceBreakdown::accept
(
    const List<const emParticle*>& particles,
    const scalar t
)
{
    row_.clear();
    forAll(particles, i)
    {
        row_.set(particles[i]->id(), i);
    }
    accepted_ = mean_;
    acceptedTime_ = t;
}


void Foam::forceBreakdown::write(const Cloud<emParticle>& c) const
{
    const scalar t = c.time().value();
    if (!enabled_ || mag(t - acceptedTime_) > 1e-9*max(mag(t), 1))
    {
        return;     // e.g. the start time: no step ended here
    }

    const label nM = nModels();
    const label np = c.size();
    List<vectorField> fields(nM, vectorField(np, Zero));

    // This processor's particles; those tracked in from another one later
    DynamicList<label> missingIds, missingAt;
    label i = 0;
    for (const emParticle& p : c)
    {
        const auto iter = row_.cfind(p.id());
        if (iter.found())
        {
            for (label k = 0; k < nM; ++k)
            {
                fields[k][i] = toFoam(accepted_[*iter*nM + k]);
            }
        }
        else
        {
            missingIds.append(p.id());
            missingAt.append(i);
        }
        ++i;
    }

    label nMissing = missingIds.size();
    if (Pstream::parRun())
    {
        List<labelList> ids(Pstream::nProcs());
        ids[Pstream::myProcNo()] = missingIds;
        Pstream::gatherList(ids);
        Pstream::scatterList(ids);

        // Each missing particle is answered by the processor that had it
        label nAll = 0, offset = 0;
        forAll(ids, proci)
        {
            if (proci == Pstream::myProcNo())
            {
                offset = nAll;
            }
            nAll += ids[proci].size();
        }
        List<vector> values(nAll*nM, Zero);
        labelList found(nAll, 0);
        label j = 0;
        for (const labelList& procIds : ids)
        {
            for (const label id : procIds)
            {
                const auto iter = row_.cfind(id);
                if (iter.found())
                {
                    found[j] = 1;
                    for (label k = 0; k < nM; ++k)
                    {
                        values[j*nM + k] = toFoam(accepted_[*iter*nM + k]);
                    }
                }
                ++j;
            }
        }
        Pstream::listCombineGather(values, plusEqOp<vector>());
        Pstream::listCombineScatter(values);
        Pstream::listCombineGather(found, plusEqOp<label>());
        Pstream::listCombineScatter(found);

        nMissing = 0;
        forAll(missingAt, m)
        {
            nMissing += found[offset + m] != 1;
            for (label k = 0; k < nM; ++k)
            {
                fields[k][missingAt[m]] = values[(offset + m)*nM + k];
            }
        }
    }
    reduce(nMissing, sumOp<label>());
    if (nMissing)
    {
        WarningInFunction
            << nMissing << " particles of " << c.name() << " at t = " << t
            << " were not in the step that ended there: their forces are"
            << " written as zero" << endl;
    }

    forAll(names_, k)
    {
        IOField<vector> f(c.fieldIOobject(names_[k], IOobject::NO_READ));
        f.transfer(fields[k]);
        f.write(np > 0);
    }
}


// ************************************************************************* //
