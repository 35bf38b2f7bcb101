/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "moveParticles.H"
#include "particleMotion.H"
#include "processorPolyPatch.H"
#include "PstreamBuffers.H"
#include "convexCells.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::moveParticles
(
    Cloud<emParticle>& cloud,
    emParticle::trackingData& td,
    const scalar trackTime,
    const particleMotion* motion,
    cellOrderCount& order,
    moveWorkspace& space
)
{
    const polyMesh& mesh = cloud.pMesh();
    const bool parallel = Pstream::parRun();

    // The processors this one shares faces with, and for each of its
    // processor patches the index of the matching patch on the neighbour
    // (not built in a serial run)
    static const labelList none;
    const globalMeshData* pData = parallel ? &mesh.globalData() : nullptr;
    const labelList& neighbourProcs =
        parallel ? (*pData)[Pstream::myProcNo()] : none;
    const labelList& procPatchNeighbours =
        parallel ? pData->processorPatchNeighbours() : none;
    labelList neighbourIndex(Pstream::nProcs(), -1);
    forAll(neighbourProcs, k)
    {
        neighbourIndex[neighbourProcs[k]] = k;
    }
    List<IDLList<emParticle>> leaving(neighbourProcs.size());
    List<DynamicList<label>> leavingPatch(neighbourProcs.size());

    // A particle tracked: kept (true), deleted, or put out to leave
    auto kept = [&](emParticle& p, const bool tracked)
    {
        if
        (
            !(tracked ? p.trackMove(cloud, td, trackTime)
              : p.move(cloud, td, trackTime))
        )
        {
            cloud.deleteParticle(p);
            return false;
        }
        if (td.switchProcessor)
        {
            const label patchi = p.patch();
            const label k = neighbourIndex
            [
                refCast<const processorPolyPatch>
                (
                    mesh.boundaryMesh()[patchi]
                ).neighbProcNo()
            ];
            p.prepareForParallelTransfer();
            leaving[k].append(cloud.remove(&p));
            leavingPatch[k].append(procPatchNeighbours[patchi]);
            return false;
        }
        return true;
    };

    // First every move that stays inside its cell (lazy tracking), the
    // cell data of the test asked for a few particles ahead. The cell
    // order of the list after the move is counted as the pass goes where
    // two kept particles meet; a run of particles to be tracked is a gap,
    // noted with the cells on either side of it
    const convexCells* cells = td.fastCells;
    space.tracked.clear();
    space.cells.clear();
    space.runStart.clear();
    space.runEnds.clear();
    label descents = 0;
    label last = order.last();
    bool inRun = false;
    // The particles 4, 8 and 12 ahead: stages 2, 1 and 0 of their test's
    // reads (convexCells::prefetchTest): a box cell's planes at stage 1,
    // asked for always; another cell's faces where a test is likely, on a
    // mesh that has such cells (on a box mesh the two other look-aheads
    // cost 3 % of the drag step for nothing)
    constexpr label testApart = 4;
    constexpr int nTestStages = convexCells::nTestStages;
    const bool facesAhead = cells && cells->nConvex() > cells->nBoxes();
    const bool look[nTestStages] = {facesAhead, cells != nullptr, facesAhead};
    Cloud<emParticle>::iterator ahead[nTestStages] =
        {cloud.begin(), cloud.begin(), cloud.begin()};
    for (int stage = 0; stage < nTestStages; ++stage)
    {
        const label k = look[stage] ? testApart*(nTestStages - stage) : 0;
        for (label j = 0; j < k && ahead[stage] != cloud.end(); ++j)
        {
            ++ahead[stage];
        }
    }
    label i = 0;
    for (emParticle& p : cloud)
    {
        for (int stage = 0; stage < nTestStages; ++stage)
        {
            auto& q = ahead[stage];
            if (look[stage] && q != cloud.end())
            {
                if (stage == 1 || q().likelyTested(trackTime))
                {
                    cells->prefetchTest(stage, q().cell());
                }
                ++q;
            }
        }
        if (motion)
        {
            motion->setTrackingVelocity(i, p);
        }
        ++i;
        p.stepFraction() = 0;
        if (p.moveInCell(td, trackTime))
        {
            const label celli = p.cell();
            if (inRun)
            {
                space.runEnds.append(celli);
                inRun = false;
            }
            else
            {
                descents += celli < last;
            }
            last = celli;
        }
        else
        {
            if (!inRun)
            {
                space.runStart.append(space.tracked.size());
                space.runEnds.append(last);
                inRun = true;
            }
            space.tracked.append(&p);
        }
    }
    if (inRun)
    {
        space.runEnds.append(-1);
    }

    // Then the moves that leave their cell, in the list's order (the
    // patch interactions and the processors meet them in the order a
    // single pass would): each is a chain of dependent reads of the mesh
    // (the cell, its face, the face's points, the cell behind it), so the
    // particles a few ahead have theirs asked for in stages
    const label nTracked = space.tracked.size();
    constexpr label stageApart = 2;
    constexpr int nStages = convexCells::nTetStages;
    for (label j = 0; j < nTracked; ++j)
    {
        if (cells)
        {
            const label node = j + stageApart*(nStages + 1);
            if (node < nTracked)
            {
                const char* q =
                    reinterpret_cast<const char*>(space.tracked[node]);
                for (std::size_t b = 0; b < sizeof(emParticle); b += 64)
                {
                    __builtin_prefetch(q + b);
                }
            }
            for (int stage = 0; stage < nStages; ++stage)
            {
                const label k = j + stageApart*(nStages - stage);
                if (k < nTracked)
                {
                    const emParticle& q = *space.tracked[k];
                    cells->prefetchTet(stage, q.cell(), q.r());
                }
            }
        }
        emParticle& p = *space.tracked[j];
        space.cells.append(kept(p, true) ? p.cell() : -1);
    }

    // Each gap's kept particles between the cells on either side of it
    // (-1: the list's start or end)
    forAll(space.runStart, r)
    {
        label previous = space.runEnds[2*r];
        const label end =
            r + 1 < space.runStart.size() ? space.runStart[r + 1] : nTracked;
        for (label j = space.runStart[r]; j < end; ++j)
        {
            const label celli = space.cells[j];
            if (celli >= 0)
            {
                descents += celli < previous;
                previous = celli;
            }
        }
        const label after = space.runEnds[2*r + 1];
        if (after >= 0)
        {
            descents += after < previous;
        }
        else
        {
            last = previous;
        }
    }
    order.add(descents, last);
    if (!parallel)
    {
        return;
    }

    // Rounds of transfers, each newcomer tracked for the rest of its step
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    DynamicList<emParticle*> arrived;
    while (true)
    {
        buffers.clear();
        forAll(leaving, k)
        {
            if (leaving[k].size())
            {
                UOPstream os(neighbourProcs[k], buffers);
                os  << leavingPatch[k] << leaving[k];
            }
        }
        labelList nBytes(Pstream::nProcs());
        buffers.finishedSends(nBytes);
        forAll(leaving, k)
        {
            leaving[k].clear();
            leavingPatch[k].clear();
        }

        bool sent = false;
        for (const label n : nBytes)
        {
            sent = sent || n > 0;
        }
        reduce(sent, orOp<bool>());
        if (!sent)
        {
            return;
        }

        arrived.clear();
        for (const label proci : neighbourProcs)
        {
            if (!nBytes[proci])
            {
                continue;
            }
            UIPstream is(proci, buffers);
            const labelList patches(is);
            IDLList<emParticle> received(is, emParticle::iNew(mesh));
            label k = 0;
            for (emParticle& p : received)
            {
                p.correctAfterParallelTransfer
                (
                    pData->processorPatches()[patches[k++]], td
                );
                emParticle* q = received.remove(&p);
                cloud.addParticle(q);
                arrived.append(q);
            }
        }
        for (emParticle* p : arrived)
        {
            if (kept(*p, false))
            {
                order.add(p->cell());
            }
        }
    }
}


// ************************************************************************* //
