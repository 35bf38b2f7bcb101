/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::emParticleCloud

Description
    The cloud of emParticles: reads constant/<cloudName>Properties, creates
    the particles (from the current time's lagrangian/<cloudName>/ folder if
    it holds a cloud, else from the initialParticles list), advances them
    over a time step, and writes them with each write time.

    Particle motion models (key 'motion'):
      - tracer: each particle moves with the fluid velocity of the cell it
        is in (massless tracer).
      - ballistic: each particle keeps its own velocity (no force acts);
        it only changes at patches (rebound).

Usage
    constant/emCloudProperties:
    \verbatim
    motion          tracer;

    initialParticles
    {
        // defaults for every particle; each entry may override any of them
        radius          1e-3;       // [m], > 0
        density         5000;       // [kg/m^3], > 0
        charge          0;          // exactly one of charge [C],
                                    // chargeDensity [C/m^3], specificCharge
                                    // [C/kg]
        gamma           0;          // magnetization constant (Eq. 3.15)
        species         1;          // near-field sign c, +1 or -1

        particles
        (
            { position (0.5 0.5 0.5); U (0.1 0 0); }
            { position (1.5 0.5 0.5); U (0 0 0); radius 2e-3; }
        );
    }

    patchInteraction                // see particlePatchInteraction.H
    {
        walls       { type rebound; e 1; }
    }
    \endverbatim

SourceFiles
    emParticleCloud.C

\*---------------------------------------------------------------------------*/

#ifndef emParticleCloud_H
#define emParticleCloud_H

#include "Cloud.H"
#include "emParticle.H"
#include "IOdictionary.H"
#include "particlePatchInteraction.H"
#include "volFields.H"
#include "Enum.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class emParticleCloud Declaration
\*---------------------------------------------------------------------------*/

class emParticleCloud
:
    public Cloud<emParticle>
{
public:

    enum class motionType { tracer, ballistic };

    static const Enum<motionType> motionTypeNames;


private:

    // Private Data

        const fvMesh& mesh_;

        IOdictionary properties_;

        motionType motion_;

        particlePatchInteraction patchInteraction_;


    // Private Member Functions

        //- Did the current time's lagrangian folder hold this cloud?
        bool readFromTime() const;

        //- Add the particles listed in initialParticles
        void injectInitialParticles(const dictionary& dict);

        //- Stop with an error naming every overlapping pair
        void checkOverlaps() const;

        //- Set each particle's end-of-step velocity
        void updateVelocities(const volVectorField& Uf);


public:

    //- Construct for the mesh, reading properties and particles
    emParticleCloud(const fvMesh& mesh, const word& cloudName = "emCloud");

    //- No copy
    emParticleCloud(const emParticleCloud&) = delete;
    void operator=(const emParticleCloud&) = delete;


    // Member Functions

        const dictionary& properties() const
        {
            return properties_;
        }

        particlePatchInteraction& patchInteraction()
        {
            return patchInteraction_;
        }

        //- Number of particles on all processors
        label nTotal() const
        {
            return returnReduce(size(), sumOp<label>());
        }

        //- Advance every particle over the current time step in the fluid
        //  velocity Uf
        void evolve(const volVectorField& Uf);

        //- Print a one-line summary
        void info() const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
