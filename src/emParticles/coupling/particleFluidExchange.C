/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "particleFluidExchange.H"
#include "particleCells.H"
#include "eigenVector.H"

const Foam::Enum<Foam::particleFluidExchange::couplingType>
Foam::particleFluidExchange::couplingTypeNames
({
    { couplingType::oneWay, "oneWay" },
    { couplingType::twoWay, "twoWay" },
});


Foam::particleFluidExchange::particleFluidExchange
(
    incompressibleFluid& fluid,
    const dictionary& cloudProperties
)
:
    fluid_(fluid),
    coupling_
    (
        couplingTypeNames.getOrDefault
        (
            "coupling", cloudProperties, couplingType::oneWay
        )
    ),
    V_(fluid.mesh().V()),
    cellStart_(),
    cells_(),
    work_(),
    reach_(),
    search_(nullptr),
    processorCells_(fluid.mesh()),
    fRemote_()
{
    if (twoWay() && fluid_.prescribed())
    {
        FatalIOErrorInFunction(cloudProperties)
            << "coupling twoWay in " << cloudProperties.name()
            << " needs a solved fluid; constant/transportProperties has"
            << " flow prescribed" << exit(FatalIOError);
    }
}


void Foam::particleFluidExchange::beginFindCells(const label n)
{
    cellStart_.setSize(n + 1);
    cells_.clear();
    processorCells_.clear(n);
    search_ = &particleCellSearch::New(fluid_.mesh());
}


void Foam::particleFluidExchange::findCellsInside
(
    const label i,
    const emParticle& p,
    const point& x
)
{
    const label celli = p.cell();
    DynamicList<particleCellSearch::processorReach>* reach =
        Pstream::parRun() ? &reach_ : nullptr;
    search_->find(x, p.R(), celli, work_, reach);
    cells_.append(work_);
    if (reach && reach->size())
    {
        processorCells_.add(i, p.R(), *reach);
    }
}


void Foam::particleFluidExchange::endFindCells()
{
    cellStart_.last() = cells_.size();
    processorCells_.exchange();
}


void Foam::particleFluidExchange::findCells
(
    const Cloud<emParticle>& particles,
    const UList<point>& x
)
{
    beginFindCells(particles.size());
    label i = 0;
    for (const emParticle& p : particles)
    {
        findCells(i, p, x[i]);
        ++i;
    }
    endFindCells();
}


void Foam::particleFluidExchange::shareFluidVelocity(const volVectorField& U)
{
    processorCells_.shareSums(U);
}


Foam::vector Foam::particleFluidExchange::meanOverCells
(
    const volVectorField& U,
    const label i
) const
{
    const label begin = cellStart_[i];
    const label end = cellStart_[i + 1];
    const label r = processorCells_.remote(i);
    vector sum(Zero);
    scalar Vsum = 0;
    for (label k = begin; k < end; ++k)
    {
        const label c = cells_[k];
        sum += V_[c]*U[c];
        Vsum += V_[c];
    }
    if (r >= 0)
    {
        sum += processorCells_.remoteSum(U, r);
        Vsum += processorCells_.remoteVolume(r);
    }
    return sum/Vsum;
}


void Foam::particleFluidExchange::setReverseForce
(
    const std::vector<Eigen::Vector3d>& F
) const
{
    // Eq. (6.6): f = -F/|Omega_f| per unit volume over the cells inside the
    // particle; particleForce is per unit fluid mass
    volVectorField& f = fluid_.particleForce();
    f.primitiveFieldRef() = Zero;
    const scalarField& V = fluid_.mesh().V();
    const scalar rho = fluid_.rho();
    fRemote_.setSize(processorCells_.nRemote());
    for (label i = 0; i + 1 < cellStart_.size(); ++i)
    {
        const label begin = cellStart_[i];
        const label end = cellStart_[i + 1];
        const label r = processorCells_.remote(i);
        scalar Vsum = r < 0 ? 0 : processorCells_.remoteVolume(r);
        for (label k = begin; k < end; ++k)
        {
            Vsum += V[cells_[k]];
        }
        const vector fi = -toFoam(F[i])/(rho*Vsum);
        for (label k = begin; k < end; ++k)
        {
            f[cells_[k]] += fi;
        }
        if (r >= 0)
        {
            fRemote_[r] = fi;
        }
    }
    processorCells_.spread(fRemote_, f.primitiveFieldRef());
    f.correctBoundaryConditions();
}


// ************************************************************************* //
