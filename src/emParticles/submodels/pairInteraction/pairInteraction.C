/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "pairInteraction.H"
#include "contactLaw.H"
#include "eigenVector.H"
#include "checkedRead.H"
#include "scopedTimer.H"
#include "sharedId.H"
#include "PstreamBuffers.H"
#include "UIPstream.H"
#include "UOPstream.H"
#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::pairInteraction::readLaws(const dictionary& dict)
{
    checkKeys
    (
        dict,
        {
            "contact", "friction", "nearField", "dipole", "skin",
            "refreshInterval"
        }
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
    if (const dictionary* dipole = dict.findDict("dipole"))
    {
        laws_.append(pairLaw::New("dipole", *dipole, "pair law"));
        lawNames_.append("dipole");
    }
}


void Foam::pairInteraction::findMomentField
(
    const dictionary& dict,
    externalFieldTable* fields
)
{
    forAll(laws_, k)
    {
        if (!laws_[k].usesMoments())
        {
            continue;
        }
        const word name(laws_[k].momentField());
        const dictionary& lawDict = dict.subDict(lawNames_[k]);
        if (!fields || !fields->properties().findDict(name))
        {
            FatalIOErrorInFunction(lawDict)
                << "The " << lawNames_[k] << " pair law in "
                << lawDict.name() << " induces its moments by the applied"
                << " field '" << name << "', which "
                << (fields ? fields->properties().name() : fileName("cloud"))
                << " does not give" << exit(FatalIOError);
        }
        momentField_ = &fields->require(name, lawNames_[k] + " pair law");
        if (momentField_->type() == "volField")
        {
            FatalIOErrorInFunction(lawDict)
                << "The " << lawNames_[k] << " pair law in "
                << lawDict.name() << " needs an analytic applied field"
                << " (uniform, linearGradient, dipole): the moments of"
                << " other processors' particles are evaluated where no"
                << " cell is known, and '" << name << "' is a volField"
                << exit(FatalIOError);
        }
        momentLaw_ = k;
    }
}


void Foam::pairInteraction::evaluateMoments
(
    const std::vector<Eigen::Vector3d>& x
)
{
    const std::vector<char>& role = universe_.roles();
    mu_.resize(x.size());
    const pairLaw& law = laws_[momentLaw_];
    for (std::size_t k = 0; k < x.size(); ++k)
    {
        mu_[k] =
            role[k] == pairUniverse::absent
          ? Eigen::Vector3d::Zero()
          : law.moment
            (
                R_[k],
                beta_[k],
                toEigen(momentField_->value(toFoam(x[k]), -1))
            );
    }
}


namespace
{

//- Pair visitor for the pairs of this processor's particles: a pair of
//  two present slots (pairUniverse::role) with at least one own is
//  evaluated, the force on an own particle kept, a remote one's dropped.
//  With every slot own it does what emp::PairForceSum does, in its order
template<class PairForce>
struct ownPairForceSum
{
    const PairForce& force;
    std::vector<Eigen::Vector3d>& F;
    const std::vector<char>& role;

    void operator()(const int i, const int j, const Eigen::Vector3d& rij)
    {
        const char a = role[i];
        const char b = role[j];
        if (!((a | b) & 2) || !(a & b & 1))
        {
            return;
        }
        const Eigen::Vector3d f = force(i, j, rij);
        if (a == Foam::pairUniverse::own)
        {
            F[i] += f;
        }
        if (b == Foam::pairUniverse::own)
        {
            F[j] -= f;
        }
    }
};

//- a[slots[i]] into a[i], a of the size of slots and of its room (the
//  halo's slots are appended at the next build)
template<class T>
void gatherInto(std::vector<T>& a, const std::vector<int>& slots)
{
    std::vector<T> gathered;
    gathered.reserve(std::max(a.capacity(), slots.size()));
    gathered.resize(slots.size());
    for (std::size_t i = 0; i < slots.size(); ++i)
    {
        gathered[i] = a[slots[i]];
    }
    a.swap(gathered);
}

} // End anonymous namespace


emp::Box Foam::pairInteraction::searchBox
(
    const fvMesh& mesh,
    const dictionary& dict,
    const List<vector>& translations
)
{
    // The period of a direction: the length of the translations along it
    const boundBox& bb = mesh.bounds();
    vector period(Zero);
    for (const vector& t : translations)
    {
        if (mag(t) == 0)
        {
            continue;
        }
        const vector a(cmptMag(t));
        const direction dir =
            a.x() >= a.y() && a.x() >= a.z() ? 0 : (a.y() >= a.z() ? 1 : 2);
        if (mag(a) - a[dir] > 1e-9*a[dir])
        {
            FatalIOErrorInFunction(dict)
                << "pairInteractions (" << dict.name() << ") need periodic"
                << " (cyclic or reinsert) patch pairs translated along a"
                << " coordinate axis; one is translated by " << t
                << exit(FatalIOError);
        }
        if (period[dir] > 0 && mag(period[dir] - a[dir]) > 1e-9*a[dir])
        {
            FatalIOErrorInFunction(dict)
                << "pairInteractions (" << dict.name() << "): two periodic"
                << " patch pairs along direction " << label(dir)
                << " have the periods " << period[dir] << " and " << a[dir]
                << exit(FatalIOError);
        }
        period[dir] = a[dir];
    }
    // A box mesh's own bounds where its length is the period (as before
    // pairs were possible on any mesh: the same bins, the same pair order)
    vector upper(bb.max());
    for (direction dir = 0; dir < 3; ++dir)
    {
        periodic_[dir] = period[dir] > 0;
        period_[dir] = period[dir];
        if
        (
            periodic_[dir]
         && mag(bb.max()[dir] - bb.min()[dir] - period[dir])
          > 1e-9*period[dir]
        )
        {
            upper[dir] = bb.min()[dir] + period[dir];
        }
    }
    return emp::Box
    (
        toEigen(bb.min()),
        toEigen(upper),
        {periodic_.x(), periodic_.y(), periodic_.z()}
    );
}


bool Foam::pairInteraction::moved
(
    const std::vector<emp::ParticleState>& s
) const
{
    bool any = universe_.nBuilds() == 0;
    const double limit2 = 0.25*sqr(search_->skin());
    const emp::Box& box = search_->box();
    const std::vector<Eigen::Vector3d>& built = search_->positionsAtBuild();
    for (std::size_t i = 0; i < s.size() && !any; ++i)
    {
        const Eigen::Vector3d& x0 = built[universe_.slot(i)];
        any =
            (s[i].r - x0).squaredNorm() > limit2
         && box.separation(x0, s[i].r).squaredNorm() > limit2;
    }
    return returnReduce(any, orOp<bool>());
}


void Foam::pairInteraction::ownFirst()
{
    bool inPlace = label(id_.size()) >= nOwn_;
    for (label i = 0; i < nOwn_ && inPlace; ++i)
    {
        inPlace = universe_.slot(i) == i;
    }
    if (!inPlace)
    {
        std::vector<int> slots(nOwn_);
        for (label i = 0; i < nOwn_; ++i)
        {
            slots[i] = universe_.slot(i);
        }
        gatherInto(R_, slots);
        gatherInto(m_, slots);
        gatherInto(w_, slots);
        gatherInto(beta_, slots);
        gatherInto(id_, slots);
    }
    R_.resize(nOwn_);
    m_.resize(nOwn_);
    w_.resize(nOwn_);
    beta_.resize(nOwn_);
    id_.resize(nOwn_);
}


void Foam::pairInteraction::buildUniverse
(
    const std::vector<emp::ParticleState>& s
)
{
    if (!rebuild_)
    {
        // The slots of the last build: their own particles first
        ownFirst();
    }
    std::vector<long> migrants;
    if (halo_.valid())
    {
        // The anchors: the own particles (the first s.size()) and the
        // others' that may become own before the next build (closer than
        // skin/2 to this processor's cells' box); then the halo of them
        // all. Kept between builds, with the room of the last build's
        // halo: a build allocates nothing of N
        const std::size_t n = s.size();
        anchors_.clear();
        anchors_.reserve(n + std::size_t(halo_->size()) + n/8 + 64);
        for (std::size_t i = 0; i < n; ++i)
        {
            anchors_.push_back(s[i].r);
        }
        halo_->findMigrants(anchors_, 0.5*search_->skin());
        halo_->send
        (
            4,
            [&](const label i, double* p)
            {
                p[0] = double(id_[i]);
                for (int c = 0; c < 3; ++c)
                {
                    p[1 + c] = anchors_[i][c];
                }
            },
            haloBuf_
        );
        migrants.reserve(haloBuf_.size()/4);
        for (std::size_t k = 0; k < haloBuf_.size(); k += 4)
        {
            migrants.push_back(long(haloBuf_[k]));
            anchors_.emplace_back
            (
                haloBuf_[k + 1], haloBuf_[k + 2], haloBuf_[k + 3]
            );
        }
        halo_->build(anchors_, label(n));
        // Bins only where the anchors' pairs can be: around the anchors
        // (those that may be own before the next build too), from the
        // intervals the halo found for them (its cut is range + skin)
        search_->setWindow
        (
            anchors_.empty()
          ? emp::SearchWindow()
          : emp::windowAround
            (
                search_->box(),
                halo_->anchorIntervals(),
                search_->range() + search_->skin()
            )
        );
    }
    universe_.build(halo_.get(), migrants, {R_, m_, w_, beta_, id_});
    if (moveContacts_)
    {
        moveContacts();
        moveContacts_ = false;
    }
}


void Foam::pairInteraction::moveContacts()
{
    // A contact is needed where one of its particles is own. It goes to
    // the processors that own its particles now (a contact is closer than
    // the range: its particles are in the universe of wherever one of
    // them is own, and each slot knows its owner); one with neither
    // particle here (both left this processor's universe) goes to every
    // processor
    auto where = [&](const label id)
    {
        const int k = universe_.find(id);
        return k < 0 || universe_.owner(k) < 0 ? label(-1) : label(k);
    };
    const label me = Pstream::myProcNo();
    auto isOwn = [&](const label k)
    {
        return k >= 0 && universe_.owner(k) == me;
    };
    const label nProcs = Pstream::nProcs();
    label nEverywhere = 0;
    for (pairLaw& law : laws_)
    {
        if (!law.hasHistory())
        {
            continue;
        }
        const List<labelPair> ids(law.contactIds());
        boolList keep(ids.size(), false);
        List<DynamicList<label>> to(nProcs);
        DynamicList<label> everywhere;
        forAll(ids, c)
        {
            const label a = where(ids[c].first());
            const label b = where(ids[c].second());
            keep[c] = isOwn(a) || isOwn(b);
            if (a < 0 && b < 0)
            {
                everywhere.append(c);
            }
            for (const label k : {a, b})
            {
                if (k >= 0 && !isOwn(k))
                {
                    DynamicList<label>& list = to[universe_.owner(k)];
                    if (list.empty() || list.last() != c)
                    {
                        list.append(c);
                    }
                }
            }
        }
        nEverywhere += everywhere.size();
        const bool anyEverywhere =
            returnReduce(everywhere.size() > 0, orOp<bool>());
        PstreamBuffers bufs(Pstream::commsTypes::nonBlocking);
        for (label q = 0; q < nProcs; ++q)
        {
            if (q == Pstream::myProcNo())
            {
                continue;
            }
            if (to[q].size() || anyEverywhere)
            {
                to[q].append(everywhere);
                UOPstream os(q, bufs);
                law.writeContacts(os, to[q]);
            }
        }
        labelList bytes;
        bufs.finishedSends(bytes);
        law.keepContacts(keep);
        forAll(bytes, q)
        {
            if (q != Pstream::myProcNo() && bytes[q])
            {
                UIPstream is(q, bufs);
                law.readContacts(is);
            }
        }
        // What came for every processor: only where a particle is own
        const List<labelPair> now(law.contactIds());
        boolList mine(now.size());
        forAll(now, c)
        {
            mine[c] =
                isOwn(where(now[c].first())) || isOwn(where(now[c].second()));
        }
        law.keepContacts(mine);
    }
    contactsEverywhere_ += returnReduce(nEverywhere, sumOp<label>());
}


void Foam::pairInteraction::checkUniqueIds
(
    const std::vector<long>& ownIds,
    const word& cloudName
) const
{
    label shared = -1;
    if (sharedId(ownIds, shared))
    {
        FatalErrorInFunction
            << "Two particles of cloud " << cloudName
            << " have the id " << shared << ": the contact history of"
            << " the friction law is kept by particle id, which must be"
            << " unique" << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::pairInteraction::pairInteraction
(
    const fvMesh& mesh,
    const dictionary& dict,
    const List<vector>& translations,
    const scalar Rmax,
    const word& cloudName,
    externalFieldTable* fields
)
:
    laws_(),
    lawNames_(),
    weighted_(),
    search_(),
    periodic_(false, false, false),
    period_(Zero),
    halo_(),
    universe_(),
    nOwn_(0),
    refresh_(0),
    sinceBuild_(0),
    moveContacts_(false),
    nChanged_(0),
    contactsEverywhere_(0),
    haloBuf_(),
    recordLaws_(false),
    lawF_(),
    x_(),
    v_(),
    ownIds_(),
    rebuild_(true),
    time_(0),
    nEvaluations_(0),
    maxBins_(0),
    maxSlots_(0),
    historyIO_(),
    momentLaw_(-1),
    momentField_(nullptr),
    mu_()
{
    readLaws(dict);
    findMomentField(dict, fields);
    forAll(laws_, k)
    {
        if (laws_[k].weighted())
        {
            weighted_.append(k);
        }
    }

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

    scalar range = 0;
    for (const pairLaw& law : laws_)
    {
        range = max(range, law.range(Rmax));
    }
    const scalar skin = readInRange(dict, "skin", 0, 10, 0.2)*Rmax;
    refresh_ = readWholeInRange(dict, "refreshInterval", 0, labelMax, 0);
    const emp::Box box(searchBox(mesh, dict, translations));
    try
    {
        // The refresh is ours (evaluate): with the universe
        search_.reset
        (
            new emp::NeighbourSearch(box, max(range, SMALL), skin, 0)
        );
    }
    catch (const std::invalid_argument& err)
    {
        FatalIOErrorInFunction(dict)
            << "pairInteractions (" << dict.name() << "): " << err.what()
            << exit(FatalIOError);
    }
    if (Pstream::parRun())
    {
        halo_.reset
        (
            new pairHalo
            (
                box,
                search_->range() + search_->skin(),
                mesh
            )
        );
    }
}


Foam::autoPtr<Foam::pairInteraction> Foam::pairInteraction::New
(
    const fvMesh& mesh,
    const dictionary& cloudProperties,
    const List<vector>& translations,
    const Cloud<emParticle>& particles,
    externalFieldTable* fields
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
        mesh, *dict, translations, Rmax, particles.name(), fields
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::pairInteraction::beginStep(const Cloud<emParticle>& particles)
{
    nOwn_ = particles.size();
    std::vector<long>& ids = ownIds_;
    ids.clear();
    ids.reserve(nOwn_);
    for (const emParticle& p : particles)
    {
        ids.push_back(p.id());
    }

    // Particles changed processor or order, were added or removed since
    // the last step (whose ids are those of the own particles' slots):
    // find their slots; the lists are built again only when an own
    // particle has none it was expected in (pairUniverse.H)
    bool changed = universe_.nOwn() != nOwn_;
    for (label i = 0; i < nOwn_ && !changed; ++i)
    {
        const int k = universe_.slot(i);
        changed = k < 0 || id_[k] != ids[i];
    }
    bool fits =
        universe_.nBuilds() > 0 && (!changed || universe_.assign(ids));
    const bool anyChanged = returnReduce(changed, orOp<bool>());
    fits = returnReduce(fits, andOp<bool>());
    if (!fits)
    {
        rebuild_ = true;
    }
    if (anyChanged)
    {
        ++nChanged_;
        moveContacts_ = halo_.valid() && historyIO_.valid();
        if (historyIO_.valid())
        {
            // The contact history is keyed by the ids: they must be unique
            checkUniqueIds(ids, particles.name());
        }
    }

    // Radius, mass, pair weight and contrast: fixed over the step. The
    // weight is the product of the weighted laws' factors (the others'
    // are 1). Into the own particles' slots, or in cloud order when the
    // lists are built again (the build's layout)
    if (rebuild_)
    {
        R_.resize(nOwn_);
        m_.resize(nOwn_);
        w_.resize(nOwn_);
        beta_.resize(nOwn_);
        id_.resize(nOwn_);
    }
    label i = 0;
    for (const emParticle& p : particles)
    {
        scalar wp = 1;
        for (const label k : weighted_)
        {
            wp *= laws_[k].weight(p.R(), p.mass(), p.Q(), p.c());
        }
        const label k = rebuild_ ? i : universe_.slot(i);
        R_[k] = p.R();
        m_[k] = p.mass();
        w_[k] = wp;
        beta_[k] = p.beta();
        id_[k] = ids[i];
        ++i;
    }
    if (!rebuild_)
    {
        universe_.exchangeProperties({R_, m_, w_, beta_, id_});
        if (moveContacts_)
        {
            moveContacts();
            moveContacts_ = false;
        }
    }
}


void Foam::pairInteraction::evaluate
(
    const std::vector<emp::ParticleState>& s,
    const scalar h,
    const bool atStepStart
)
{
    const scopedTimer timer(time_);
    ++nEvaluations_;

    // The paper's fixed-interval refresh (refreshInterval), as the
    // search would do it, with the universe
    const bool refresh = refresh_ > 0 && sinceBuild_ + 1 >= refresh_;
    const bool build = rebuild_ || refresh || moved(s);
    if (build)
    {
        buildUniverse(s);
        sinceBuild_ = 0;
    }
    else
    {
        ++sinceBuild_;
    }
    // The slots' positions and velocities. An absent slot (its particle
    // left the domain) takes part in no pair and is written by nobody:
    // between builds it is put at its position of the last build, so that
    // it has not moved, at a build at the origin
    std::vector<Eigen::Vector3d>& x = x_;
    std::vector<Eigen::Vector3d>& v = v_;
    universe_.exchangeStates(s, x, v);
    {
        const std::vector<char>& role = universe_.roles();
        const std::vector<Eigen::Vector3d>& built =
            search_->positionsAtBuild();
        for (std::size_t k = 0; k < role.size(); ++k)
        {
            if (role[k] == pairUniverse::absent)
            {
                x[k] = build ? Eigen::Vector3d::Zero() : built[k];
                v[k] = Eigen::Vector3d::Zero();
            }
        }
    }

    if (momentLaw_ >= 0)
    {
        evaluateMoments(x);
    }

    F_.assign(x.size(), Eigen::Vector3d::Zero());
    for (pairLaw& law : laws_)
    {
        law.setSubStep(h);
        law.beginEvaluation(atStepStart);
    }
    if (build && halo_.valid())
    {
        // Only the pairs with an anchor are listed: until the next build
        // no other pair has an own particle (the visitor would skip it)
        search_->build(x, universe_.anchors());
    }
    else if (build)
    {
        search_->build(x);
    }
    if (build)
    {
        rebuild_ = false;
        maxBins_ = label(search_->nBins());
        maxSlots_ = label(x.size());
        if (halo_.valid())
        {
            reduce(maxBins_, maxOp<label>());
            reduce(maxSlots_, maxOp<label>());
        }
    }
    else
    {
        search_->update(x);
    }
    const pairLawSum all
    {
        v, R_, m_, w_, id_, laws_, momentLaw_ >= 0 ? &mu_ : nullptr
    };
    const std::vector<char>& role = universe_.roles();
    search_->forEachPair
    (
        x, ownPairForceSum<pairLawSum>{all, F_, role}
    );
    if (recordLaws_)
    {
        lawF_.resize(laws_.size());
        forAll(laws_, k)
        {
            lawF_[k].assign(x.size(), Eigen::Vector3d::Zero());
            const pairLawPart part{all, k};
            search_->forEachPair
            (
                x, ownPairForceSum<pairLawPart>{part, lawF_[k], role}
            );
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
    for (direction dir = 0; dir < 3; ++dir)
    {
        if (periodic_[dir])
        {
            os  << ", period " << period_[dir] << " in direction "
                << label(dir);
        }
    }
    if (halo_.valid())
    {
        os  << nl << "        in parallel: the pairs of each processor's own"
            << " particles, the others' within range + skin sent (halo)";
    }
}


void Foam::pairInteraction::info(Ostream& os) const
{
    os  << ", pair evaluations " << nEvaluations_ << " (list builds "
        << search_->nBuilds() << "), pair lists: " << universe_.nBuilds()
        << " builds, own particles changed at " << nChanged_ << " steps"
        << ", neighbour bins " << maxBins_ << " for " << maxSlots_
        << " particles (the last build, largest per processor)";
    if (!halo_.valid())
    {
        return;
    }
    const pairHalo::sizes& h = halo_->lastSizes();
    os  << ", pair halo: the last sent "
        << h.totalSent << " particles (at most " << h.maxSent
        << " by a processor, to at most " << h.maxNeighbours
        << " processors)";
    if (historyIO_.valid())
    {
        os  << ", " << contactsEverywhere_ << " contacts sent to all";
    }
}


// ************************************************************************* //
