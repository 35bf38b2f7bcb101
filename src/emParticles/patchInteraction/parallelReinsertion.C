/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "parallelReinsertion.H"
#include "gatherAll.H"
#include "Map.H"
#include "moveParticles.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- For each pending particle: the cell holding its new position on this
//  processor (-1: none), and the processor that holds it. A particle that
//  left through a face with a matching image (particlePatchInteraction's
//  imageCells) goes to the cell behind the image face, as in a serial run;
//  the others are searched for in every processor's cell octree, and the
//  lowest processor that holds the position takes the particle
void findOwners
(
    const Foam::particlePatchInteraction& patches,
    const Foam::List<Foam::particlePatchInteraction::pendingParticle>& all,
    Foam::labelList& cells,
    Foam::labelList& owner
)
{
    using namespace Foam;
    cells.setSize(all.size());
    owner.setSize(all.size());
    bool searched = false;
    forAll(all, k)
    {
        if (all[k].proc >= 0)
        {
            owner[k] = all[k].proc;
            cells[k] = owner[k] == Pstream::myProcNo() ? all[k].cell : -1;
            continue;
        }
        searched = true;
        cells[k] = patches.cells().find(all[k].x);
        owner[k] = cells[k] >= 0 ? Pstream::myProcNo() : Pstream::nProcs();
    }

    // 'all' is the same list on every processor: all take this branch
    if (searched)
    {
        Pstream::listCombineGather(owner, minEqOp<label>());
        Pstream::listCombineScatter(owner);
    }
    forAll(all, k)
    {
        if (owner[k] == Pstream::nProcs())
        {
            FatalErrorInFunction
                << "Particle " << all[k].id << " re-inserted at " << all[k].x
                << " lies in no processor's mesh" << exit(FatalError);
        }
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::reinsertPending
(
    Cloud<emParticle>& cloud,
    particlePatchInteraction& patches,
    const scalar dt,
    cellOrderCount& order
)
{
    typedef particlePatchInteraction::pendingParticle pendingParticle;
    const fvMesh& mesh = refCast<const fvMesh>(cloud.pMesh());

    for (label round = 0; ; ++round)
    {
        label offset;
        const List<pendingParticle> all
        (
            allGather(List<pendingParticle>(patches.takePending()), offset)
        );
        if (all.empty())
        {
            return;
        }
        if (round > 100)
        {
            FatalErrorInFunction
                << all.size() << " particles still pending re-insertion after "
                << round << " rounds" << exit(FatalError);
        }
        labelList cells, owner;
        findOwners(patches, all, cells, owner);

        // Track only the newcomers, for the rest of their step: the others
        // wait outside the cloud
        IDLList<emParticle> waiting;
        waiting.transfer(cloud);
        Map<scalar> remaining;
        forAll(all, k)
        {
            if (owner[k] != Pstream::myProcNo())
            {
                continue;
            }
            const pendingParticle& q = all[k];
            emParticle* p = new emParticle
            (
                mesh, q.x, cells[k], q.U, q.props.R, q.props.rho,
                q.props.Q, q.props.gamma, q.props.c, q.props.beta, q.id
            );
            p->Ustep() = q.remaining*q.Ustep;
            remaining.set(q.id, q.remaining);
            cloud.addParticle(p);
        }

        emParticle::trackingData td(cloud, patches);
        moveWorkspace space;
        moveParticles(cloud, td, dt, nullptr, order, space);
        for (emParticle& p : cloud)
        {
            const scalar left = remaining.lookup(p.id(), 1);
            if (left > 0)
            {
                p.Ustep() /= left;
            }
        }
        // The newcomers behind the others, and the whole list handed back
        // to the cloud: O(newcomers), not a pass over every particle
        while (cloud.size())
        {
            waiting.append(cloud.removeHead());
        }
        static_cast<IDLList<emParticle>&>(cloud).transfer(waiting);
    }
}


// ************************************************************************* //
