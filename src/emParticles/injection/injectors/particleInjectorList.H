/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::particleInjectorList

Description
    The cloud's injectors (particleInjector.H), each a named entry of the
    optional 'injectors' dictionary, run in the order of their names at the
    end of every accepted time step (after the move: a step the solver
    rejects and retries with a smaller dt adds no particle due later than
    the accepted step's end), the new particles taking the next step with
    the others; and the count of the particles introduced
    into the cloud so far (the initial ones and those injected), with the
    next free particle id.

    With every time the cloud writes <time>/uniform/lagrangian/<cloud>/
    injection: nIntroduced, nextId and each injector's state, with every
    digit (a restart continues the continuous run's count and carry). A
    restart reads it; an injector it does not list starts from zero. A time
    without the file (an initial cloud, or one written by another tool)
    starts with nIntroduced the particles read and nextId one past their
    largest id.

Usage
    In constant/<cloud>Properties:
    \verbatim
    injectors
    {
        inlet  { type patch; patch inlet; ... }     // patchInjector.H
        side   { type patch; patch sideInlet; ... }
    }
    \endverbatim

SourceFiles
    particleInjectorList.C

\*---------------------------------------------------------------------------*/

#ifndef particleInjectorList_H
#define particleInjectorList_H

#include "particleInjector.H"
#include "PtrList.H"

namespace Foam
{

class particleInjectorList
{
    // Private Data

        PtrList<particleInjector> injectors_;

        //- Particles introduced so far on all processors: initial and
        //  injected
        label nIntroduced_;

        //- The id of the next particle injected
        label nextId_;


public:

    //- Construct from the cloud's properties (injectors optional); the
    //  counts from the current time's state file, else from the cloud
    particleInjectorList
    (
        const Cloud<emParticle>& cloud,
        const volVectorField& U,
        const dictionary& properties
    );


    // Member Functions

        label size() const
        {
            return injectors_.size();
        }

        const particleInjector& operator[](const label i) const
        {
            return injectors_[i];
        }

        label nIntroduced() const
        {
            return nIntroduced_;
        }

        //- Particles refused by all injectors so far
        label nRefused() const;

        //- Collective: run every injector over the current time step
        //  (the time already advanced to its end); returns the particles
        //  added on all processors
        label inject(Cloud<emParticle>& cloud);

        //- Write the state file of the current time
        void write(const Cloud<emParticle>& cloud) const;

        //- Log lines
        void describe(Ostream& os) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
