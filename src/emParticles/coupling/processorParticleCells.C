/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "processorParticleCells.H"
#include "processorPolyPatch.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

//- Per group g in [gs.first(), gs.second()): the sum over its cells
//  (cells[end[g-1]] ... cells[end[g]-1]) of value(cell)
template<class Type, class CellValue>
Foam::List<Type> groupSums
(
    const Foam::labelPair& gs,
    const Foam::UList<Foam::label>& end,
    const Foam::UList<Foam::label>& cells,
    const CellValue& value
)
{
    Foam::List<Type> sums(gs.second() - gs.first(), Foam::Zero);
    for (Foam::label g = gs.first(); g < gs.second(); ++g)
    {
        for (Foam::label c = g ? end[g - 1] : 0; c < end[g]; ++c)
        {
            sums[g - gs.first()] += value(cells[c]);
        }
    }
    return sums;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::processorParticleCells::processorParticleCells(const fvMesh& mesh)
:
    mesh_(mesh),
    procs_(),
    sent_(),
    sentR_(),
    sentImageEnd_(),
    sentImages_(),
    remote_(),
    remoteV_(),
    remoteU_(),
    sharedU_(nullptr),
    groupCells_(),
    groupEnd_(),
    procGroupEnd_(),
    active_(false)
{
    labelHashSet procs;
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (isA<processorPolyPatch>(pp))
        {
            procs.insert(refCast<const processorPolyPatch>(pp).neighbProcNo());
        }
    }
    procs_ = procs.sortedToc();
    sent_.setSize(procs_.size());
    sentR_.setSize(procs_.size());
    sentImageEnd_.setSize(procs_.size());
    sentImages_.setSize(procs_.size());
    procGroupEnd_.setSize(procs_.size(), 0);
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::label Foam::processorParticleCells::neighbour(const label proc) const
{
    const label k = procs_.find(proc);
    if (k < 0)
    {
        FatalErrorInFunction
            << "processor " << proc << " is not a neighbour of processor "
            << Pstream::myProcNo() << abort(FatalError);
    }
    return k;
}


Foam::labelPair Foam::processorParticleCells::groups(const label k) const
{
    return labelPair(k ? procGroupEnd_[k - 1] : 0, procGroupEnd_[k]);
}


void Foam::processorParticleCells::receiveSpheres(PstreamBuffers& pBufs)
{
    const particleCellSearch& search = particleCellSearch::New(mesh_);
    groupCells_.clear();
    groupEnd_.clear();
    forAll(procs_, k)
    {
        UIPstream is(procs_[k], pBufs);
        const labelList particles(is);
        const List<scalar> R(is);
        const labelList imageEnd(is);
        const List<point> images(is);
        forAll(particles, j)
        {
            const label begin = j ? imageEnd[j - 1] : 0;
            search.findFromProcessorFaces
            (
                SubList<point>(images, imageEnd[j] - begin, begin),
                R[j],
                groupCells_
            );
            groupEnd_.append(groupCells_.size());
        }
        procGroupEnd_[k] = groupEnd_.size();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::processorParticleCells::clear(const label n)
{
    if (!Pstream::parRun())
    {
        return;
    }
    forAll(procs_, k)
    {
        sent_[k].clear();
        sentR_[k].clear();
        sentImageEnd_[k].clear();
        sentImages_[k].clear();
    }
    remote_.setSize(n);
    remote_ = -1;
    remoteV_.clear();
    remoteU_.clear();
    sharedU_ = nullptr;
}


void Foam::processorParticleCells::add
(
    const label i,
    const scalar R,
    const UList<particleCellSearch::processorReach>& reach
)
{
    for (const particleCellSearch::processorReach& r : reach)
    {
        const label k = neighbour(r.proc);
        if (sent_[k].empty() || sent_[k].last() != i)
        {
            sent_[k].append(i);
            sentR_[k].append(R);
            sentImageEnd_[k].append(sentImages_[k].size());
        }
        sentImages_[k].append(r.x);
        sentImageEnd_[k].last() = sentImages_[k].size();
    }
    if (reach.size() && remote_[i] < 0)
    {
        remote_[i] = remoteV_.size();
        remoteV_.append(0);
        remoteU_.append(Zero);
    }
}


void Foam::processorParticleCells::exchange()
{
    active_ =
        Pstream::parRun() && returnReduce(remoteV_.size() > 0, orOp<bool>());
    if (!active_)
    {
        return;
    }

    PstreamBuffers spheres(Pstream::commsTypes::nonBlocking);
    forAll(procs_, k)
    {
        UOPstream os(procs_[k], spheres);
        os  << sent_[k] << sentR_[k] << sentImageEnd_[k] << sentImages_[k];
    }
    spheres.finishedSends();
    receiveSpheres(spheres);

    // Each group's volume back to the particle's owner
    const scalarField& V = mesh_.V();
    PstreamBuffers volumes(Pstream::commsTypes::nonBlocking);
    forAll(procs_, k)
    {
        UOPstream os(procs_[k], volumes);
        os  << groupSums<scalar>
            (
                groups(k), groupEnd_, groupCells_,
                [&V](const label c) { return V[c]; }
            );
    }
    volumes.finishedSends();
    forAll(procs_, k)
    {
        UIPstream is(procs_[k], volumes);
        const List<scalar> Vg(is);
        forAll(Vg, j)
        {
            remoteV_[remote_[sent_[k][j]]] += Vg[j];
        }
    }
}


const Foam::vector& Foam::processorParticleCells::remoteSum
(
    const volVectorField& U,
    const label r
) const
{
    if (sharedU_ != &U)
    {
        FatalErrorInFunction
            << "the other processors' sums of " << U.name() << " over the"
            << " cells inside a particle were not shared: call"
            << " particleFluidExchange::shareFluidVelocity(" << U.name()
            << ") on every processor first" << abort(FatalError);
    }
    return remoteU_[r];
}


void Foam::processorParticleCells::shareSums(const volVectorField& U)
{
    if (!active_)
    {
        return;
    }
    const scalarField& V = mesh_.V();
    PstreamBuffers sums(Pstream::commsTypes::nonBlocking);
    forAll(procs_, k)
    {
        UOPstream os(procs_[k], sums);
        os  << groupSums<vector>
            (
                groups(k), groupEnd_, groupCells_,
                [&V, &U](const label c) { return V[c]*U[c]; }
            );
    }
    sums.finishedSends();
    remoteU_ = vector::zero;
    forAll(procs_, k)
    {
        UIPstream is(procs_[k], sums);
        const List<vector> VU(is);
        forAll(VU, j)
        {
            remoteU_[remote_[sent_[k][j]]] += VU[j];
        }
    }
    sharedU_ = &U;
}


void Foam::processorParticleCells::spread
(
    const UList<vector>& fRemote,
    vectorField& f
) const
{
    if (!active_)
    {
        return;
    }
    PstreamBuffers forces(Pstream::commsTypes::nonBlocking);
    forAll(procs_, k)
    {
        List<vector> fk(sent_[k].size());
        forAll(fk, j)
        {
            fk[j] = fRemote[remote_[sent_[k][j]]];
        }
        UOPstream os(procs_[k], forces);
        os  << fk;
    }
    forces.finishedSends();
    forAll(procs_, k)
    {
        UIPstream is(procs_[k], forces);
        const List<vector> fk(is);
        const labelPair gs = groups(k);
        for (label g = gs.first(); g < gs.second(); ++g)
        {
            for (label c = g ? groupEnd_[g - 1] : 0; c < groupEnd_[g]; ++c)
            {
                f[groupCells_[c]] += fk[g - gs.first()];
            }
        }
    }
}


// ************************************************************************* //
