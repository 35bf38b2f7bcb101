/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::particleFluidExchange

Description
    What passes between the particles and the fluid mesh (doc/physics.md
    Sec. 4, 6): the cells inside each particle at the step's start
    (particleCells.H), the mean fluid velocity over them that drag sees,
    Eq. (6.5), and, with twoWay coupling, the particles' force on the fluid,
    Eq. (6.6): minus the coupled forces averaged over the step, spread over
    the same cells per unit volume, into the fluid's particleForce field.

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

    //- Cells inside each particle at the step's start, in cloud order:
    //  particle i's are cells_[cellStart_[i]] ... cells_[cellStart_[i+1]-1]
    //  (one flat list: no allocation per particle and step)
    labelList cellStart_;
    DynamicList<label> cells_;

    //- Work list of the walk over a particle's cells
    DynamicList<label> work_;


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

        //- Find the cells inside every particle at the step's start, the
        //  particles' positions x given (cloud order)
        void findCells
        (
            const Cloud<emParticle>& particles,
            const UList<point>& x
        );

        //- Mean of U over the cells inside particle i, Eq. (6.5)
        vector meanFluidVelocity(const volVectorField& U, const label i) const;

        //- Set the fluid's particleForce to minus the given force on each
        //  particle (cloud order), Eq. (6.6)
        void setReverseForce(const std::vector<Eigen::Vector3d>& F) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
