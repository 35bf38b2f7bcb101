/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "pairUniverse.H"
#include "PstreamBuffers.H"
#include "UIPstream.H"
#include "UOPstream.H"
#include <algorithm>
#include <numeric>
#include <unordered_set>

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

template<class Pack, class Unpack>
void Foam::pairUniverse::exchange
(
    const label nComp,
    const Pack& pack,
    const Unpack& unpack
)
{
    const label me = Pstream::myProcNo();
    PstreamBuffers bufs(Pstream::commsTypes::nonBlocking);
    forAll(sendTo_, q)
    {
        const std::vector<int>& list = sendTo_[q];
        if (list.empty())
        {
            continue;
        }
        scalarList values(label(list.size())*nComp);
        for (std::size_t k = 0; k < list.size(); ++k)
        {
            pack(list[k], values.begin() + k*nComp);
        }
        UOPstream os(q, bufs);
        os << values;
    }
    labelList bytes;
    bufs.finishedSends(bytes);
    forAll(receiveInto_, q)
    {
        const std::vector<int>& slots = receiveInto_[q];
        const bool sent = q != me && bytes[q];
        scalarList values;
        if (sent)
        {
            UIPstream is(q, bufs);
            is >> values;
        }
        if (values.size() != label(slots.size())*nComp)
        {
            FatalErrorInFunction
                << "Received " << values.size() << " values from processor "
                << q << " for " << slots.size() << " slots of " << nComp
                << " each" << exit(FatalError);
        }
        for (std::size_t k = 0; k < slots.size(); ++k)
        {
            unpack(slots[k], values.cdata() + k*nComp);
        }
    }
}


void Foam::pairUniverse::planSends()
{
    const label me = Pstream::myProcNo();
    for (std::vector<int>& list : sendTo_)
    {
        list.clear();
    }
    for (std::size_t i = 0; i < ownSlot_.size(); ++i)
    {
        const int k = ownSlot_[i];
        for (label h = holderStart_[k]; h < holderStart_[k + 1]; ++h)
        {
            if (holders_[h] != me)
            {
                sendTo_[holders_[h]].push_back(int(i));
            }
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::pairUniverse::pairUniverse()
:
    ids_(nullptr),
    byId_(),
    holderStart_(),
    holders_(),
    anchor_(),
    role_(),
    owner_(),
    ownSlot_(),
    hints_(),
    sendTo_(Pstream::nProcs()),
    receiveInto_(Pstream::nProcs()),
    nBuilds_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::pairUniverse::build
(
    const pairHalo* halo,
    const std::vector<long>& firstHop,
    const slotData& slots
)
{
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    const label n = label(slots.id.size());

    // The own particles first, in cloud order (as the caller gave them)
    ids_ = &slots.id;
    byId_.clear();
    anchor_.assign(n, 1);
    role_.assign(n, pairUniverse::own);
    ownSlot_.resize(n);
    std::iota(ownSlot_.begin(), ownSlot_.end(), 0);
    for (label q = 0; q < nProcs; ++q)
    {
        sendTo_[q].clear();
        receiveInto_[q].clear();
    }
    if (!halo)
    {
        // Serial: no holders, the owner of every slot is this processor
        holderStart_.clear();
        holders_.clear();
        owner_.clear();
        ++nBuilds_;
        return;
    }

    // Holders of the own particles: this processor, then those the halo
    // sends them to
    owner_.assign(n, me);
    holderStart_.assign(n + 1, 0);
    for (label i = 0; i < n; ++i)
    {
        holderStart_[i + 1] = 1;
    }
    for (label q = 0; q < nProcs; ++q)
    {
        for (const label i : halo->sendList(q))
        {
            ++holderStart_[i + 1];
        }
    }
    for (label i = 0; i < n; ++i)
    {
        holderStart_[i + 1] += holderStart_[i];
    }
    holders_.assign(holderStart_[n], -1);
    {
        std::vector<label> next(holderStart_.begin(), holderStart_.end() - 1);
        for (label i = 0; i < n; ++i)
        {
            holders_[next[i]++] = me;
        }
        for (label q = 0; q < nProcs; ++q)
        {
            for (const label i : halo->sendList(q))
            {
                holders_[next[i]++] = q;
            }
        }
    }

    // Each halo particle's properties and holders: id R m w beta nh h...
    PstreamBuffers bufs(Pstream::commsTypes::nonBlocking);
    for (label q = 0; q < nProcs; ++q)
    {
        const labelList& list = halo->sendList(q);
        if (list.empty())
        {
            continue;
        }
        DynamicList<scalar> values(label(list.size())*8);
        for (const label i : list)
        {
            sendTo_[q].push_back(int(i));
            values.append(double(slots.id[i]));
            values.append(slots.R[i]);
            values.append(slots.m[i]);
            values.append(slots.w[i]);
            values.append(slots.beta[i]);
            values.append(double(holderStart_[i + 1] - holderStart_[i]));
            for (label h = holderStart_[i]; h < holderStart_[i + 1]; ++h)
            {
                values.append(double(holders_[h]));
            }
        }
        UOPstream os(q, bufs);
        os << values;
    }
    labelList bytes;
    bufs.finishedSends(bytes);

    // Room for the halo's slots: its size is known from the halo build
    // (one allocation at most, none where the last build's room suffices)
    const std::size_t nAll = std::size_t(n) + std::size_t(halo->size());
    slots.id.reserve(nAll);
    slots.R.reserve(nAll);
    slots.m.reserve(nAll);
    slots.w.reserve(nAll);
    slots.beta.reserve(nAll);
    anchor_.reserve(nAll);
    role_.reserve(nAll);
    owner_.reserve(nAll);
    holderStart_.reserve(nAll + 1);
    holders_.reserve(holders_.size() + 2*std::size_t(halo->size()));

    const std::unordered_set<long> anchors(firstHop.begin(), firstHop.end());
    for (label q = 0; q < nProcs; ++q)
    {
        if (q == me || !bytes[q])
        {
            continue;
        }
        UIPstream is(q, bufs);
        const scalarList values(is);
        for (label at = 0; at < values.size(); )
        {
            const long id = long(values[at]);
            receiveInto_[q].push_back(int(slots.id.size()));
            slots.id.push_back(id);
            slots.R.push_back(values[at + 1]);
            slots.m.push_back(values[at + 2]);
            slots.w.push_back(values[at + 3]);
            slots.beta.push_back(values[at + 4]);
            const label nh = label(values[at + 5]);
            for (label h = 0; h < nh; ++h)
            {
                holders_.push_back(label(values[at + 6 + h]));
            }
            holderStart_.push_back(label(holders_.size()));
            anchor_.push_back(anchors.count(id) ? 1 : 0);
            role_.push_back(remote);
            owner_.push_back(q);
            at += 6 + nh;
        }
    }
    ++nBuilds_;
}


int Foam::pairUniverse::find(const long id) const
{
    const std::vector<long>& ids = *ids_;
    if (byId_.size() != ids.size())
    {
        // Stable: of two slots with one id the first is found (ids are
        // unique where a contact history needs them)
        byId_.resize(ids.size());
        std::iota(byId_.begin(), byId_.end(), 0);
        std::stable_sort
        (
            byId_.begin(), byId_.end(),
            [&ids](const int a, const int b) { return ids[a] < ids[b]; }
        );
    }
    const auto it = std::lower_bound
    (
        byId_.begin(), byId_.end(), id,
        [&ids](const int k, const long value) { return ids[k] < value; }
    );
    return it != byId_.end() && ids[*it] == id ? *it : -1;
}


bool Foam::pairUniverse::assign(const std::vector<long>& ids)
{
    const label me = Pstream::myProcNo();
    for (std::size_t k = 0; k < role_.size(); ++k)
    {
        if (role_[k] == own)
        {
            role_[k] = absent;
            if (!owner_.empty())
            {
                owner_[k] = -1;
            }
        }
    }
    // The last step's slots in its cloud order as hints: the move removes
    // particles and appends arrivals, so a particle kept has its slot a
    // few entries after the previous one matched (two reads, not a binary
    // search of about 16 scattered ones); else it is found by id
    const std::vector<long>& slotIds = *ids_;
    hints_.swap(ownSlot_);
    const std::vector<int>& hints = hints_;
    std::size_t next = 0;
    ownSlot_.resize(ids.size());
    bool fits = true;
    for (std::size_t i = 0; i < ids.size(); ++i)
    {
        int k = -1;
        for (std::size_t h = next; h < std::min(next + 4, hints.size()); ++h)
        {
            if (hints[h] >= 0 && slotIds[hints[h]] == ids[i])
            {
                k = hints[h];
                next = h + 1;
                break;
            }
        }
        if (k < 0)
        {
            k = find(ids[i]);
        }
        ownSlot_[i] = k;
        if (k < 0 || !anchor_[k])
        {
            fits = false;
            continue;
        }
        role_[k] = own;
        if (!owner_.empty())
        {
            owner_[k] = me;
        }
    }
    return fits;
}


void Foam::pairUniverse::exchangeProperties(const slotData& slots)
{
    if (!Pstream::parRun())
    {
        // Every slot is own or absent (assign), the properties are in
        return;
    }
    planSends();
    for (std::size_t k = 0; k < role_.size(); ++k)
    {
        if (role_[k] != pairUniverse::own)
        {
            role_[k] = absent;
            owner_[k] = -1;
        }
    }

    // Matched by id: the receiver learns which slots each processor owns
    const label me = Pstream::myProcNo();
    PstreamBuffers bufs(Pstream::commsTypes::nonBlocking);
    forAll(sendTo_, q)
    {
        if (sendTo_[q].empty())
        {
            continue;
        }
        scalarList values(label(sendTo_[q].size())*5);
        label at = 0;
        for (const int i : sendTo_[q])
        {
            const int k = ownSlot_[i];
            values[at++] = double(slots.id[k]);
            values[at++] = slots.R[k];
            values[at++] = slots.m[k];
            values[at++] = slots.w[k];
            values[at++] = slots.beta[k];
        }
        UOPstream os(q, bufs);
        os << values;
    }
    labelList bytes;
    bufs.finishedSends(bytes);
    forAll(receiveInto_, q)
    {
        receiveInto_[q].clear();
        if (q == me || !bytes[q])
        {
            continue;
        }
        UIPstream is(q, bufs);
        const scalarList values(is);
        for (label at = 0; at + 4 < values.size(); at += 5)
        {
            const int k = find(long(values[at]));
            if (k < 0 || role_[k] != absent)
            {
                FatalErrorInFunction
                    << "Processor " << q << " sent particle "
                    << long(values[at]) << ", which is "
                    << (k < 0 ? "not in this processor's universe" : "here")
                    << exit(FatalError);
            }
            role_[k] = remote;
            owner_[k] = q;
            receiveInto_[q].push_back(k);
            slots.R[k] = values[at + 1];
            slots.m[k] = values[at + 2];
            slots.w[k] = values[at + 3];
            slots.beta[k] = values[at + 4];
        }
    }
}


void Foam::pairUniverse::exchangeStates
(
    const std::vector<emp::ParticleState>& s,
    std::vector<Eigen::Vector3d>& x,
    std::vector<Eigen::Vector3d>& v
)
{
    x.resize(role_.size());
    v.resize(role_.size());
    for (std::size_t i = 0; i < ownSlot_.size(); ++i)
    {
        x[ownSlot_[i]] = s[i].r;
        v[ownSlot_[i]] = s[i].v;
    }
    if (!Pstream::parRun())
    {
        return;
    }
    exchange
    (
        6,
        [&s](const int i, double* p)
        {
            for (int c = 0; c < 3; ++c)
            {
                p[c] = s[i].r[c];
                p[3 + c] = s[i].v[c];
            }
        },
        [&x, &v](const int k, const double* p)
        {
            x[k] = Eigen::Vector3d(p[0], p[1], p[2]);
            v[k] = Eigen::Vector3d(p[3], p[4], p[5]);
        }
    );
}


// ************************************************************************* //
