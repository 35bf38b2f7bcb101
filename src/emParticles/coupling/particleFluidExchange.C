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
    cells_()
{
    if (twoWay() && fluid_.prescribed())
    {
        FatalIOErrorInFunction(cloudProperties)
            << "coupling twoWay in " << cloudProperties.name()
            << " needs a solved fluid; constant/transportProperties has"
            << " flow prescribed" << exit(FatalIOError);
    }
}


void Foam::particleFluidExchange::findCells
(
    const Cloud<emParticle>& particles
)
{
    cells_.setSize(particles.size());
    DynamicList<label> work;
    label i = 0;
    for (const emParticle& p : particles)
    {
        cellsInsideParticle(fluid_.mesh(), p.position(), p.R(), p.cell(), work);
        cells_[i++] = work;
    }
}


Foam::vector Foam::particleFluidExchange::meanFluidVelocity
(
    const volVectorField& U,
    const label i
) const
{
    const labelList& cells = cells_[i];
    if (cells.size() == 1)
    {
        return U[cells[0]];
    }
    const scalarField& V = fluid_.mesh().V();
    vector sum(Zero);
    scalar Vsum = 0;
    for (const label c : cells)
    {
        sum += V[c]*U[c];
        Vsum += V[c];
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
    forAll(cells_, i)
    {
        scalar Vsum = 0;
        for (const label c : cells_[i])
        {
            Vsum += V[c];
        }
        const vector fi = -toFoam(F[i])/(rho*Vsum);
        for (const label c : cells_[i])
        {
            f[c] += fi;
        }
    }
    f.correctBoundaryConditions();
}


// ************************************************************************* //
