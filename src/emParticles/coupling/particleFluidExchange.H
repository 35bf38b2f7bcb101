/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::particleFluidExchange

Description
    What passes between the particles and the fluid mesh (doc/physics.md
    Sec. 4, 6): the cells inside each particle at the step's start
    (particleCells.H, across cyclic patches; in parallel also those of the
    neighbour processors, processorParticleCells.H), the mean fluid
    velocity over them that drag sees, Eq. (6.5), and, with twoWay
    coupling, the particles' force on the fluid, Eq. (6.6): minus the
    coupled forces averaged over the step, spread over the same cells per
    unit volume, into the fluid's particleForce field. On every processor
    the reverse force summed over all cells equals minus the particles'
    coupled force, to round-off.

    findCells, shareFluidVelocity and setReverseForce are collective (every
    processor calls them); meanFluidVelocity(U, i) is not, but in parallel
    needs shareFluidVelocity(U) called after U last changed.

Usage
    In constant/<cloud>Properties:
    \verbatim
    coupling        oneWay;     // oneWay (default) | twoWay
    \endverbatim
    twoWay needs a solved fluid (not 'flow prescribed').

SourceFiles
    particleFluidExchange.C

\*---------------------------------------------------------------------------*/

#ifndef particleFluidExchange_H
#define particleFluidExchange_H

#include "incompressibleFluid.H"
#include "processorParticleCells.H"
#include "emParticle.H"
#include "Cloud.H"
#include "Enum.H"
#include <Eigen/Dense>
#include <vector>

namespace Foam
{

class particleFluidExchange
{
public:

    enum class couplingType { oneWay, twoWay };

    static const Enum<couplingType> couplingTypeNames;


private:

    incompressibleFluid& fluid_;

    const couplingType coupling_;

    //- The cell volumes (the mesh is static), not looked up per particle
    const scalarField& V_;

    //- Cells inside each particle at the step's start, in cloud order:
    //  particle i's are cells_[cellStart_[i]] ... cells_[cellStart_[i+1]-1]
    //  (flat lists that keep their memory: no allocation per particle and
    //  step)
    DynamicList<label> cellStart_;
    DynamicList<label> cells_;

    //- Work lists of the walk over a particle's cells
    DynamicList<label> work_;
    DynamicList<particleCellSearch::processorReach> reach_;

    //- The mesh's cell search, looked up once per pass (beginFindCells)
    const particleCellSearch* search_;

    //- The cells inside this processor's particles on the others, and
    //  theirs here
    processorParticleCells processorCells_;

    //- Reverse force per unit mass of the particles with remote cells
    mutable List<vector> fRemote_;


    // Private Member Functions

    //- The cells inside particle i (at x), which is larger than its cell
    void findCellsInside
    (
        const label i,
        const emParticle& p,
        const point& x
    );

    //- meanFluidVelocity of a particle over several cells or processors
    vector meanOverCells(const volVectorField& U, const label i) const;


public:

    //- Construct reading 'coupling' from the cloud properties
    particleFluidExchange
    (
        incompressibleFluid& fluid,
        const dictionary& cloudProperties
    );


    // Member Functions

        bool twoWay() const
        {
            return coupling_ == couplingType::twoWay;
        }

        const word& couplingName() const
        {
            return couplingTypeNames[coupling_];
        }

        //- Collective: find the cells inside every particle at the step's
        //  start, the particles' positions x given (cloud order)
        void findCells
        (
            const Cloud<emParticle>& particles,
            const UList<point>& x
        );

        //- The same within a pass of the caller's over the cloud: begin
        //  for n particles, find the cells of particle i (in cloud order,
        //  i = 0, 1, ..., n - 1) at its position x, end (collective)
        void beginFindCells(const label n);
        void findCells(const label i, const emParticle& p, const point& x)
        {
            cellStart_[i] = cells_.size();
            const label celli = p.cell();
            if (smallerThanCell(p.R(), V_[celli]))
            {
                cells_.append(celli);
            }
            else
            {
                findCellsInside(i, p, x);
            }
            // Its end: its mean fluid velocity can be taken at once
            cellStart_[i + 1] = cells_.size();
        }
        void endFindCells();

        //- Are all the cells inside particle i on this processor (known
        //  once its cells are found, before endFindCells)?
        bool allCellsHere(const label i) const
        {
            return processorCells_.remote(i) < 0;
        }

        //- Collective: the other processors' part of the mean of U over
        //  the particles reaching them (nothing in serial, or when no
        //  particle reaches another processor)
        void shareFluidVelocity(const volVectorField& U);

        //- Mean of U over the cells inside particle i, Eq. (6.5)
        vector meanFluidVelocity(const volVectorField& U, const label i) const
        {
            // Inside one cell of this processor (most particles, twice a
            // step): that cell's U, without a call
            const label begin = cellStart_[i];
            if (cellStart_[i + 1] - begin == 1 && processorCells_.remote(i) < 0)
            {
                return U[cells_[begin]];
            }
            return meanOverCells(U, i);
        }

        //- Collective: set the fluid's particleForce to minus the given
        //  force on each particle (cloud order), Eq. (6.6)
        void setReverseForce(const std::vector<Eigen::Vector3d>& F) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
