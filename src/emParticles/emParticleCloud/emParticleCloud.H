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
        tolerance       1e-12;      // relative velocity change, (0, 0.1]
        maxIterations   50;         // per (sub)step, >= 1
        subSteps        1;          // particle steps per fluid step, >= 1
    }

    coupling        oneWay;         // oneWay (default) | twoWay: the drag
                                    // reacts on the fluid, Eq. (6.6)

    pairInteractions                // optional; without it no search is built
    {
        contact     { model overlap; Kp 0.01; pp 2; }  // Eqs. (5.2)-(5.4)
                 // { model Hertz; Estar 1e7; }        // Eq. (10.7)
                 // { model none; }
        friction    { Kf 0.01; muS 0.3; muD 0.2; }     // optional, (5.5)-(5.8)
        nearField                                      // optional, (11.1)
        {
            basis mass;             // mass | area | volume | charge
            a1 1e-3; beta1 2; a2 1e-9; beta2 4; cutoff 5e-3;
        }
        skin            0.2;        // Verlet skin / largest radius, >= 0
        refreshInterval 0;          // extra rebuild every n updates (0: off)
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

    Particle sub-steps. With subSteps n the particles take n phi-scheme
    steps of dt/n per fluid step, the fluid velocity they see interpolated
    linearly in time between the fluid's old and new fields, and the fluid
    receives the drag averaged over the sub-steps: the momentum it gains
    is exactly what the particles lose.

    Pair interactions need an axis-aligned box mesh; a direction is periodic
    for them when a cyclic or reinsert patch pair spans it. In parallel
    every processor evaluates the pairs over all particles (gathered), so
    pairs across processor boundaries are found exactly once, as in serial;
    this costs an all-to-all exchange per evaluation.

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
#include "neighbourSearch.H"
#include "pairForces.H"
#include "particleUpdate.H"
#include <vector>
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

    enum class couplingType { oneWay, twoWay };

    static const Enum<couplingType> couplingTypeNames;

    //- Sums over the particles for the staggered iteration's error, SPEC.md
    //  Sec. 6: sum |v^K - v^(K-1)| and sum |v^K|
    struct iterationChange
    {
        scalar change;
        scalar magnitude;
    };

    //- Particle statistics of the current state
    struct statistics
    {
        label n;
        vector meanU;
        //- Mean over the particles of their mean velocity over the step
        vector meanUstep;
        vector minU;
        vector maxU;
        vector momentum;
    };

    //- Settings of the per-particle iteration of the phi-scheme
    struct integrationControls
    {
        scalar phi;
        scalar tolerance;
        label maxIterations;
        label subSteps;
    };


private:

    // Private Data

        const fvMesh& mesh_;

        incompressibleFluid& fluid_;

        IOdictionary properties_;

        motionType motion_;

        integrationControls controls_;

        //- External fields by dictionary name, constructed on first use
        HashPtrTable<externalField> fields_;

        //- The named forces
        PtrList<particleForce> forces_;

        particlePatchInteraction patchInteraction_;

        couplingType coupling_;


        // Pair interactions (constructed only when named)

            bool withPairs_;

            emp::PairForceCoeffs pairCoeffs_;

            autoPtr<emp::NeighbourSearch> search_;

            //- Basis of the near-field weights
            emp::NearFieldBasis nearFieldBasis_;

            //- Radius and near-field weight of this processor's particles
            std::vector<double> localR_, localW_;

            //- Work arrays of the pair-force evaluation: all particles of
            //  all processors, this processor's from pairOffset_ on
            std::vector<Eigen::Vector3d> px_, pv_, pF_;
            std::vector<double> pR_, pw_;
            label pairOffset_;

            //- Rebuild the lists at the next evaluation (the particles
            //  may have changed processor: their order changed)
            bool rebuildSearch_;


        // State of the step being computed (dynamic motion), in cloud order

            //- State at t, and the current iterate at t + dt
            std::vector<emp::ParticleState> start_, end_;

            //- Total force at t, and drag at t
            std::vector<Eigen::Vector3d> F0_, drag0_;

            //- Drag averaged over the step, of the current iterate
            std::vector<Eigen::Vector3d> stepDrag_;

            //- Mean fluid velocity over each particle at t
            List<vector> Uf0_;

            //- Cells inside each particle at t (Eq. 6.5, 6.6)
            labelListList cells_;

            //- Wall time spent in pair forces since the last resetTimers()
            scalar pairTime_;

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

        void readPairInteractions();

        //- The pair forces at the given states, into pF_
        void evaluatePairForces
        (
            const std::vector<emp::ParticleState>& s,
            const scalar dt
        );

        //- Mean fluid velocity over particle i from the given field
        vector meanFluidVelocity(const volVectorField& U, const label i) const;

        //- Put minus the step-mean drag into the fluid's particleForce
        void setReverseDrag() const;

        //- Tracer and ballistic motion
        void prescribeVelocities();

        //- Parallel re-insertion: give the particles that left through a
        //  reinsert patch to the processors holding their new positions
        //  and track them for the rest of the step
        void reinsertPending();

        //- Append the particles' state to the trajectory file
        void writeTrajectories();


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

        // Advancing over the current time step t -> t + dt. evolve() is
        // beginStep(), solveParticles(), endStep(); the staggered
        // iteration calls solveParticles() once per fluid iterate.

            //- Store the state at t and the forces at t (dynamic motion)
            void beginStep();

            //- Particle sub-solve with the fluid frozen at its current
            //  iterate; with twoWay coupling sets the fluid's reverse drag
            iterationChange solveParticles();

            //- Accept the current iterate: set velocities and track
            void endStep();

            //- Advance every particle over the current time step
            void evolve();

        //- Particle count, velocity range and momentum
        statistics stats() const;

        //- Wall time of the pair forces since the last call [s]
        scalar pairTime();

        bool twoWay() const
        {
            return coupling_ == couplingType::twoWay;
        }

        //- Print the parity ratio L of Eqs. (3.4), (3.5) of the particles
        void printParityRatio() const;

        //- Print a one-line summary of the last step
        void info() const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
