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
    cellOrderCount& order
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

    // A particle tracked: kept (counted), deleted, or put out to leave
    auto track = [&](emParticle& p)
    {
        if (!p.move(cloud, td, trackTime))
        {
            cloud.deleteParticle(p);
        }
        else if (td.switchProcessor)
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
        }
        else
        {
            order.add(p.cell());
        }
    };

    // The cell data of the lazy test asked for a few particles ahead
    constexpr label ahead = 8;
    auto next = cloud.begin();
    for (label k = 0; k < ahead && next != cloud.end(); ++k)
    {
        ++next;
    }
    label i = 0;
    for (emParticle& p : cloud)
    {
        if (td.fastCells && next != cloud.end())
        {
            td.fastCells->prefetch(next().cell());
            ++next;
        }
        if (motion)
        {
            motion->setTrackingVelocity(i, p);
        }
        ++i;
        p.stepFraction() = 0;
        track(p);
    }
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
            track(*p);
        }
    }
}


// ************************************************************************* //
