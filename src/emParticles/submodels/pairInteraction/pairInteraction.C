/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "pairInteraction.H"
#include "contactLaw.H"
#include "eigenVector.H"
#include "gatherAll.H"
#include "checkedRead.H"
#include "volMesh.H"
#include "scopedTimer.H"
#include <algorithm>

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::pairInteraction::readLaws(const dictionary& dict)
{
    checkKeys
    (
        dict, {"contact", "friction", "nearField", "skin", "refreshInterval"}
    );
    const dictionary& contact = dict.subDict("contact");
    if (contact.get<word>("model") != "none")
    {
        laws_.append(contactLaw::New(contact).ptr());
        lawNames_.append("contact");
    }
    else
    {
        checkKeys(contact, {"model"});
    }
    if (const dictionary* friction = dict.findDict("friction"))
    {
        // The paper's Eq. (5.6) unless 'model' names the spring
        const word model =
            friction->getOrDefault<word>("model", "stickSlip");
        const wordList models({"stickSlip", "tangentialSpring"});
        if (!models.found(model))
        {
            FatalIOErrorInFunction(*friction)
                << "Unknown friction model '" << model << "' in "
                << friction->name() << ", valid models are "
                << flatOutput(models) << exit(FatalIOError);
        }
        laws_.append
        (
            pairLaw::New
            (
                model == "stickSlip" ? word("friction") : model,
                *friction,
                "pair law"
            )
        );
        lawNames_.append("friction");
    }
    if (const dictionary* nearField = dict.findDict("nearField"))
    {
        laws_.append(pairLaw::New("nearField", *nearField, "pair law"));
        lawNames_.append("nearField");
    }
}


void Foam::pairInteraction::exchange
(
    const std::vector<emp::ParticleState>& s
)
{
    const label n = label(s.size());
    if (!Pstream::parRun())
    {
        x_.resize(n);
        v_.resize(n);
        for (label i = 0; i < n; ++i)
        {
            x_[i] = s[i].r;
            v_[i] = s[i].v;
        }
        return;
    }
    List<vector> x(n), v(n);
    for (label i = 0; i < n; ++i)
    {
        x[i] = toFoam(s[i].r);
        v[i] = toFoam(s[i].v);
    }
    const List<vector> xAll(allGather(x, offset_));
    const List<vector> vAll(allGather(v, offset_));
    x_.resize(xAll.size());
    v_.resize(vAll.size());
    forAll(xAll, i)
    {
        x_[i] = toEigen(xAll[i]);
        v_[i] = toEigen(vAll[i]);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::pairInteraction::pairInteraction
(
    const fvMesh& mesh,
    const dictionary& dict,
    const Vector<bool>& periodic,
    const scalar Rmax,
    const word& cloudName
)
:
    laws_(),
    lawNames_(),
    search_(),
    periodic_(periodic),
    offset_(0),
    recordLaws_(false),
    lawF_(),
    rebuild_(true),
    time_(0),
    historyIO_()
{
    readLaws(dict);

    bool withHistory = false;
    for (const pairLaw& law : laws_)
    {
        withHistory = withHistory || law.hasHistory();
    }
    if (withHistory)
    {
        if (contactHistoryIO::read(mesh, cloudName, laws_))
        {
            Info<< "Pair interactions: read the contact history of time "
                << mesh.time().timeName() << endl;
        }
        historyIO_.reset(new contactHistoryIO(mesh, cloudName, laws_));
    }

    const boundBox& bb = mesh.bounds();
    if (mag(gSum(mesh.V()) - bb.volume()) > 1e-9*bb.volume())
    {
        FatalIOErrorInFunction(dict)
            << "pairInteractions (" << dict.name() << ") need a mesh that"
            << " fills an axis-aligned box: the cell volumes sum to "
            << gSum(mesh.V()) << ", the bounding box " << bb << " holds "
            << bb.volume() << exit(FatalIOError);
    }

    scalar range = 0;
    for (const pairLaw& law : laws_)
    {
        range = max(range, law.range(Rmax));
    }
    const scalar skin = readInRange(dict, "skin", 0, 10, 0.2)*Rmax;
    const label refresh =
        label(readInRange(dict, "refreshInterval", 0, labelMax, 0));
    try
    {
        search_.reset
        (
            new emp::NeighbourSearch
            (
                emp::Box
                (
                    toEigen(bb.min()),
                    toEigen(bb.max()),
                    {periodic.x(), periodic.y(), periodic.z()}
                ),
                max(range, SMALL),
                skin,
                int(refresh)
            )
        );
    }
    catch (const std::invalid_argument& err)
    {
        FatalIOErrorInFunction(dict)
            << "pairInteractions (" << dict.name() << "): " << err.what()
            << exit(FatalIOError);
    }
}


Foam::autoPtr<Foam::pairInteraction> Foam::pairInteraction::New
(
    const fvMesh& mesh,
    const dictionary& cloudProperties,
    const Vector<bool>& periodic,
    const Cloud<emParticle>& particles
)
{
    const dictionary* dict = cloudProperties.findDict("pairInteractions");
    if (!dict)
    {
        return nullptr;
    }
    scalar Rmax = 0;
    for (const emParticle& p : particles)
    {
        Rmax = max(Rmax, p.R());
    }
    reduce(Rmax, maxOp<scalar>());
    return autoPtr<pairInteraction>::New
    (
        mesh, *dict, periodic, Rmax, particles.name()
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::pairInteraction::beginStep(const Cloud<emParticle>& particles)
{
    // Radius, mass and pair weight: fixed over the step, gathered once
    DynamicList<scalar> R, m, w;
    DynamicList<label> id;
    for (const emParticle& p : particles)
    {
        scalar wp = 1;
        for (const pairLaw& law : laws_)
        {
            wp *= law.weight(p.R(), p.mass(), p.Q(), p.c());
        }
        R.append(p.R());
        m.append(p.mass());
        w.append(wp);
        id.append(p.id());
    }
    const scalarList RAll(allGather(R, offset_));
    const scalarList mAll(allGather(m, offset_));
    const scalarList wAll(allGather(w, offset_));
    R_.assign(RAll.begin(), RAll.end());
    m_.assign(mAll.begin(), mAll.end());
    w_.assign(wAll.begin(), wAll.end());
    const labelList idAll(allGather(id, offset_));
    // The pair list holds list indices: other particles or another order
    // (the cloud is kept in cell order, cellOrder.H) need a new list
    rebuild_ =
        rebuild_
     || std::size_t(idAll.size()) != id_.size()
     || !std::equal(idAll.begin(), idAll.end(), id_.begin());
    id_.assign(idAll.begin(), idAll.end());
    if (historyIO_.valid())
    {
        // The contact history is keyed by the ids: they must be unique
        std::vector<long> sorted(id_);
        std::sort(sorted.begin(), sorted.end());
        const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
        if (twice != sorted.end())
        {
            FatalErrorInFunction
                << "Two particles of cloud " << particles.name()
                << " have the id " << *twice << ": the contact history of"
                << " the friction law is kept by particle id, which must be"
                << " unique" << exit(FatalError);
        }
    }
    rebuild_ = rebuild_ || Pstream::parRun();
}


void Foam::pairInteraction::evaluate
(
    const std::vector<emp::ParticleState>& s,
    const scalar h,
    const bool atStepStart
)
{
    const scopedTimer timer(time_);

    exchange(s);
    F_.assign(x_.size(), Eigen::Vector3d::Zero());
    for (pairLaw& law : laws_)
    {
        law.setSubStep(h);
        law.beginEvaluation(atStepStart);
    }
    if (rebuild_)
    {
        search_->build(x_);
        rebuild_ = false;
    }
    else
    {
        search_->update(x_);
    }
    const pairLawSum all{v_, R_, m_, w_, id_, laws_};
    search_->accumulatePairForces(x_, all, F_);
    if (recordLaws_)
    {
        lawF_.resize(laws_.size());
        forAll(laws_, k)
        {
            lawF_[k].assign(x_.size(), Eigen::Vector3d::Zero());
            search_->accumulatePairForces(x_, pairLawPart{all, k}, lawF_[k]);
        }
    }
}


void Foam::pairInteraction::restoreStepStart()
{
    for (pairLaw& law : laws_)
    {
        law.restoreStepStart();
    }
}


void Foam::pairInteraction::acceptSubStep()
{
    for (pairLaw& law : laws_)
    {
        law.acceptSubStep();
    }
}


void Foam::pairInteraction::endStep()
{
    for (pairLaw& law : laws_)
    {
        law.endStep();
    }
}


Foam::scalar Foam::pairInteraction::takeTime()
{
    const scalar t = time_;
    time_ = 0;
    return t;
}


void Foam::pairInteraction::describe(Ostream& os) const
{
    os  << "pair interactions:";
    for (const pairLaw& law : laws_)
    {
        os  << nl << "        ";
        law.describe(os);
        if (law.hasHistory())
        {
            os  << ", ";
            law.describeHistory(os);
        }
    }
    os  << nl << "        neighbour search range " << search_->range()
        << " skin " << search_->skin() << ", periodic (" << periodic_.x()
        << ' ' << periodic_.y() << ' ' << periodic_.z() << ")";
}


// ************************************************************************* //
