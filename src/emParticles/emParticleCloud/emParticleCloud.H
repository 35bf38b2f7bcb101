/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::emParticleCloud

Description
    The cloud of emParticles: reads constant/<cloudName>Properties, holds
    its submodels and calls them in order, as OpenFOAM's KinematicCloud
    does. A step t -> t + dt is

        beginStep()         motion: state and forces at t
        solveParticles()    motion: the particles' sub-solve with the fluid
                            frozen (once per staggered iterate)
        endStep()           motion: the tracking velocities; track along
                            them (patch interactions, parallel
                            re-insertion); function objects

    The submodels, each in a file pair of its own:
      - particle motion, by 'motion' (particleMotion.H): tracer, ballistic,
        or dynamic (the phi-scheme, with the forces of particleForceList.H
        and the pair interactions of pairInteraction.H);
      - external fields, constructed when a force asks (externalFieldTable.H);
      - the particle-fluid exchange: cells inside a particle, the fluid
        velocity drag sees, the reverse force on the fluid
        (particleFluidExchange.H);
      - patch interactions (particlePatchInteraction.H) and re-insertion
        across processors (parallelReinsertion.H);
      - where the particles come from (particleInjection.H,
        initialOverlaps.H) and the injectors feeding it during the run
        (particleInjectorList.H), run at the end of every accepted step;
      - function objects: trajectories, the parity report
        (cloudFunctionObject.H).

    Effects are opt-in: only the forces, fields and pair laws the case names
    are constructed; the log lists what is active and what is not simulated.

Usage
    constant/emCloudProperties, with the keys of each submodel in its
    header (a key no class reads is an error, at the top level and in
    every sub-dictionary):
    \verbatim
    motion          dynamic;        // particleMotion.H, phiSchemeMotion.H
    integration     { phi 0.5; tolerance 1e-12; maxIterations 50; }
    coupling        oneWay;         // particleFluidExchange.H
    forces          { drag { law Chow; } lorentz {} }
    pairInteractions { contact { model overlap; Kp 0.01; pp 2; } }
    electricField   { type uniform; value constant (0 0 1); }
    magneticField   { type uniform; value constant (0 0 1000); }
    initialParticles { ... }        // particleInjection.H
    injectors       { inlet { type patch; ... } }  // particleInjectorList.H
    patchInteraction { walls { type rebound; e 1; } }
    trajectories    { interval 100; }   // trajectoriesFunctionObject.H
    writeForces     no;             // yes: forceBreakdown.H (dynamic)
    tracking        lazy;           // lazy (default) | always
    \endverbatim

    tracking lazy: a move that ends inside the particle's cell, the cell
    planar and convex (convexCells.H), skips OpenFOAM's tracking
    (emParticle.H, doc/numerics.md Sec. 10); always: every move is tracked
    (the same particles, cells and patch events to round-off).

    A check for development, in system/controlDict:
    \verbatim
    DebugSwitches { emParticleCloud 1; }
    \endverbatim
    compares, at every step, the cell-order count the move took on its way
    (moveParticles.H) with a pass over the list of its own, and stops on a
    difference; the cloud's report then counts the steps checked and the
    descents they held.

SourceFiles
    emParticleCloud.C

\*---------------------------------------------------------------------------*/

#ifndef emParticleCloud_H
#define emParticleCloud_H

#include "Cloud.H"
#include "emParticle.H"
#include "IOdictionary.H"
#include "incompressibleFluid.H"
#include "particlePatchInteraction.H"
#include "externalFieldTable.H"
#include "particleFluidExchange.H"
#include "particleMotion.H"
#include "particleForce.H"
#include "cloudFunctionObject.H"
#include "cloudStatistics.H"
#include "convexCells.H"
#include "moveParticles.H"
#include "particleInjectorList.H"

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

    //- DebugSwitches emParticleCloud: 1 checks the move's cell-order count
    static int debug;

    typedef particleMotion::iterationChange iterationChange;

    typedef cloudStatistics statistics;


private:

    // Private Data

        const fvMesh& mesh_;

        incompressibleFluid& fluid_;

        IOdictionary properties_;

        particlePatchInteraction patchInteraction_;

        externalFieldTable fields_;

        particleFluidExchange exchange_;

        autoPtr<particleMotion> motion_;

        autoPtr<cloudFunctionObjectList> functions_;

        //- The injectors and the count of particles introduced
        autoPtr<particleInjectorList> injectors_;

        //- tracking lazy: the cells where a move may skip tracking
        autoPtr<convexCells> fastCells_;

        //- The lists each step's move fills (kept: no allocation per
        //  step)
        moveWorkspace moveSpace_;

        //- Moves that skipped tracking, since construction
        label nLazyMoves_;

        //- In-cell tests of the moves' ends, since construction
        label nCellTests_;

        //- The list's cell-order descents as the last move left it, and
        //  its size then (-1: not counted, or the list changed since)
        label movedDescents_;
        label movedSize_;

        //- Steps whose count was checked against a pass, and the
        //  descents they counted (debug)
        label nOrderChecks_;
        label checkedDescents_;


    // Private Member Functions

        //- Read the particles of the current time, or inject the initial
        //  ones and check them
        void createParticles();

        //- Print the active effects and those not simulated
        void describe() const;


public:

    //- Construct for the fluid's mesh, reading properties and particles
    emParticleCloud
    (
        incompressibleFluid& fluid,
        const word& cloudName = "emCloud"
    );

    //- No copy
    emParticleCloud(const emParticleCloud&) = delete;
    void operator=(const emParticleCloud&) = delete;


    // Member Functions

        // Access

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

            const particleMotion& motion() const
            {
                return *motion_;
            }

            //- The external field of the given dictionary name, constructed
            //  on first use; nullptr when the dictionary is absent
            externalField* externalFieldPtr(const word& dictName)
            {
                return fields_.get(dictName);
            }

            //- Number of external fields constructed so far
            label nExternalFields() const
            {
                return fields_.size();
            }

            //- The force of the given name, or nullptr if not named
            const particleForce* forcePtr(const word& name) const
            {
                return motion_->force(name);
            }

            //- Particles introduced into the cloud so far on all
            //  processors: the initial ones and those injected (written
            //  with every time: particleInjectorList.H)
            label nIntroduced() const
            {
                return injectors_->nIntroduced();
            }

            const particleInjectorList& injectors() const
            {
                return *injectors_;
            }

            //- Number of particles on all processors
            label nTotal() const
            {
                return returnReduce(size(), sumOp<label>());
            }

            bool twoWay() const
            {
                return exchange_.twoWay();
            }

            //- Is tracking lazy (tracking lazy)?
            bool lazyTracking() const
            {
                return fastCells_.valid();
            }

            //- Moves on this processor that skipped tracking, since
            //  construction
            label nLazyMoves() const
            {
                return nLazyMoves_;
            }

            //- In-cell tests of moves' ends on this processor (the moves
            //  whose clearance did not show them inside), since
            //  construction
            label nCellTests() const
            {
                return nCellTests_;
            }


        //- The first output (trajectories at the start time): called by
        //  the solver once every input is checked, before the first step.
        //  The constructor writes no file.
        void start();


        // Advancing over the current time step t -> t + dt. evolve() is
        // beginStep(), solveParticles(), endStep(); the staggered
        // iteration calls solveParticles() once per fluid iterate.

            //- Store the state at t and the forces at t
            void beginStep();

            //- Particle sub-solve with the fluid frozen at its current
            //  iterate; with twoWay coupling sets the fluid's reverse force
            iterationChange solveParticles();

            //- Accept the current iterate: track the particles, then add
            //  the particles the injectors have due by t + dt (collective)
            void endStep();

            //- Advance every particle over the current time step
            void evolve();


        // Reports

            //- Particle count, velocity range and momentum
            statistics stats() const
            {
                return particleStatistics(*this);
            }

            //- Wall time of the pair forces since the last call [s]
            scalar pairTime()
            {
                return motion_->takePairTime();
            }

            //- Print a one-line summary of the last step
            void info() const;


        // Output

            //- Write the particles, then the marker of a complete cloud
            //  (cloudTimeState.H). Lagging particles are tracked to
            //  their positions first (emParticle::settle), which then
            //  are the barycentric state's, as a restart reads them
            virtual bool writeObject
            (
                IOstream::streamFormat fmt,
                IOstream::versionNumber ver,
                IOstream::compressionType cmp,
                const bool valid
            ) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
