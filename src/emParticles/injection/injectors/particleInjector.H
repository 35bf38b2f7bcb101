/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::particleInjector

Description
    A source of particles during the run, runtime selected by 'type' in a
    named entry of the cloud's 'injectors' dictionary
    (particleInjectorList.H); the models: patch (patchInjector.H).

    Every processor runs every injector alike: the particles of a step are
    drawn identically on all of them, each keeps those whose position lies
    in one of its cells, and the collective calls are entered by all
    processors, those holding no particle too. An injector's state (the
    particles injected and refused so far) is written with every time
    (particleInjectorList.H).

SourceFiles
    particleInjector.C

\*---------------------------------------------------------------------------*/

#ifndef particleInjector_H
#define particleInjector_H

#include "emParticle.H"
#include "Cloud.H"
#include "fvMesh.H"
#include "volFields.H"
#include "runTimeSelectionTables.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class particleInjector Declaration
\*---------------------------------------------------------------------------*/

class particleInjector
{
protected:

    //- Its name in the injectors dictionary
    const word name_;


public:

    //- Runtime type information
    TypeName("particleInjector");

    declareRunTimeSelectionTable
    (
        autoPtr,
        particleInjector,
        dictionary,
        (
            const word& name,
            const fvMesh& mesh,
            const volVectorField& U,
            const dictionary& dict
        ),
        (name, mesh, U, dict)
    );


    // Constructors

        explicit particleInjector(const word& name)
        :
            name_(name)
        {}

        //- Select by dict's 'type'; U: the fluid velocity
        static autoPtr<particleInjector> New
        (
            const word& name,
            const fvMesh& mesh,
            const volVectorField& U,
            const dictionary& dict
        );


    virtual ~particleInjector() = default;


    // Member Functions

        const word& name() const
        {
            return name_;
        }

        //- Particles injected so far (all processors)
        virtual label nInjected() const = 0;

        //- Particles refused so far (all processors): no room found
        virtual label nRefused() const = 0;

        //- Collective: add the particles of time step 'step' over
        //  [t0, t1] to the cloud, ids from firstId on; returns how many
        //  were added on all processors
        virtual label inject
        (
            Cloud<emParticle>& cloud,
            const label firstId,
            const label step,
            const scalar t0,
            const scalar t1
        ) = 0;

        //- The state to write with the time
        virtual dictionary state() const = 0;

        //- Continue from a written state
        virtual void readState(const dictionary& dict) = 0;

        //- One line for the log
        virtual void describe(Ostream& os) const = 0;
};

} // End namespace Foam

#endif

// ************************************************************************* //
