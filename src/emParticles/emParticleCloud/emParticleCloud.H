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
    over a time step in the fluid's velocity, and writes them with each
    write time.

    Motion models ('motion'):
      - tracer:    each particle moves with the fluid velocity of its cell.
      - ballistic: each particle keeps its velocity; only patches change it.
      - dynamic:   Newton's law under the named forces, integrated with the
                   phi-scheme of Eqs. (5.11)-(5.13) (kernels/particleUpdate.H):
                   per particle, a fixed-point iteration over the nonlinear
                   forces with the linear part (Q v x B, drag's beta v)
                   solved exactly, so any omega dt is stable.

    Effects are opt-in: only the forces named in 'forces' are constructed,
    and only the external fields they use are read.

    Mesh fields (fluid velocity, volField external fields) are taken at the
    cell the particle starts the step in, with the linear reconstruction of
    volField; analytic fields at the iterate's own position.

Usage
    constant/emCloudProperties:
    \verbatim
    motion          dynamic;

    integration                     // dynamic only
    {
        phi             0.5;        // [0, 1]: 0 explicit, 0.5 trapezoidal
        tolerance       1e-12;      // relative velocity change, (0, 1)
        maxIterations   50;         // per particle and step, >= 1
    }

    forces                          // any of; each built only when named
    {
        lorentz         {}                      // lorentzParticleForce.H
        magnetization   {}                      // magnetizationParticleForce.H
        drag            { law Chow; }           // dragParticleForce.H
    }

    electricField   { type uniform; value constant (0 0 1); }
    magneticField   { type uniform; value constant (0 0 1000); }
                                    // types: externalField.H

    initialParticles
    {
        // defaults for every particle; each entry may override any of them
        // (keys: emParticle/particleProperties.H)
        radius          1e-3;
        density         5000;
        chargeDensity   1;
        gamma           0;
        species         1;

        particles
        (
            { position (0.5 0.5 0.5); U (0.1 0 0); }
            { position (1.5 0.5 0.5); U (0 0 0); radius 2e-3; }
        );
    }

    patchInteraction                // particlePatchInteraction.H
    {
        walls       { type rebound; e 1; }
    }

    trajectories                    // optional: per-particle time series
    {
        interval        100;        // every 100 time steps (>= 1)
    }
    \endverbatim

    With 'trajectories', postProcessing/<cloudName>/<startTime>/
    trajectories.dat receives one row per particle every 'interval' steps
    (and at the start): t, id, position, velocity. Meant for a few
    particles (tutorials, debugging); each row costs a gather.

SourceFiles
    emParticleCloud.C

\*---------------------------------------------------------------------------*/

#ifndef emParticleCloud_H
#define emParticleCloud_H

#include "Cloud.H"
#include "emParticle.H"
#include "IOdictionary.H"
#include "particlePatchInteraction.H"
#include "particleForce.H"
#include "externalField.H"
#include "incompressibleFluid.H"
#include "HashPtrTable.H"
#include "PtrList.H"
#include "Enum.H"
#include "OFstream.H"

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

    enum class motionType { tracer, ballistic, dynamic };

    static const Enum<motionType> motionTypeNames;

    //- Settings of the per-particle iteration of the phi-scheme
    struct integrationControls
    {
        scalar phi;
        scalar tolerance;
        label maxIterations;
    };


private:

    // Private Data

        const fvMesh& mesh_;

        const incompressibleFluid& fluid_;

        IOdictionary properties_;

        motionType motion_;

        integrationControls controls_;

        //- External fields by dictionary name, constructed on first use
        HashPtrTable<externalField> fields_;

        //- The named forces
        PtrList<particleForce> forces_;

        particlePatchInteraction patchInteraction_;

        //- Largest number of iterations a particle needed in the last step
        label maxIterationsUsed_;

        //- Particles whose iteration did not converge in the last step
        label nNotConverged_;

        //- Steps between trajectory rows; 0: no trajectories
        label trajectoryInterval_;

        //- The trajectory file (master only), opened on first write
        autoPtr<OFstream> trajectoryFile_;


    // Private Member Functions

        //- Did the current time's lagrangian folder hold this cloud?
        bool readFromTime() const;

        //- Add the particles listed in initialParticles
        void injectInitialParticles(const dictionary& dict);

        //- Stop with an error naming every overlapping pair
        void checkOverlaps() const;

        void readIntegrationControls();

        void constructForces();

        //- Print the active effects and those not simulated
        void describeEffects() const;

        void setTime(const scalar t);

        //- The linearized total force on p at the iterate (x, v)
        emp::LinearizedForce linearizedForce
        (
            const emParticle& p,
            const vector& x,
            const vector& v,
            const vector& Uf
        ) const;

        //- Dynamic motion: set U0 and U of every particle for this step
        void integrateParticles();

        //- Tracer and ballistic motion
        void prescribeVelocities();

        //- Append the particles' state to the trajectory file
        void writeTrajectories();


public:

    //- Construct for the fluid's mesh, reading properties and particles
    emParticleCloud
    (
        const incompressibleFluid& fluid,
        const word& cloudName = "emCloud"
    );

    //- No copy
    emParticleCloud(const emParticleCloud&) = delete;
    void operator=(const emParticleCloud&) = delete;


    // Member Functions

        const dictionary& properties() const
        {
            return properties_;
        }

        const incompressibleFluid& fluid() const
        {
            return fluid_;
        }

        particlePatchInteraction& patchInteraction()
        {
            return patchInteraction_;
        }

        const integrationControls& controls() const
        {
            return controls_;
        }

        //- The external field of the given dictionary name, constructed on
        //  first use; nullptr when the dictionary is absent
        externalField* externalFieldPtr(const word& dictName);

        //- As externalFieldPtr, but the field is required by 'user'
        externalField& externalFieldRef
        (
            const word& dictName,
            const word& user
        );

        //- Number of external fields constructed so far
        label nExternalFields() const
        {
            return fields_.size();
        }

        //- The force of the given name, or nullptr if not named
        const particleForce* forcePtr(const word& name) const;

        //- Number of particles on all processors
        label nTotal() const
        {
            return returnReduce(size(), sumOp<label>());
        }

        //- Advance every particle over the current time step
        void evolve();

        //- Print the parity ratio L of Eqs. (3.4), (3.5) of the particles
        void printParityRatio() const;

        //- Print a one-line summary of the last step
        void info() const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
