/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::forceBreakdown

Description
    Output only: each named force (lorentz, magnetization, drag) and each
    pair law (contact, friction, nearField) on every particle over the step
    that ends at a write time, written as a vector field of the cloud named
    after the model (lagrangian/<cloud>/lorentz, .../contact, ...), so that
    ParaView can colour and glyph the particles by them.

    The phi-scheme step of Eq. (5.11) per particle sub-step h,

        m (v1 - v0)/h = phi F(t + h) + (1 - phi) F(t),

    is linear in the force, so each model k is given its own
    phi-weighted force phi F_k(t + h) + (1 - phi) F_k(t), with F_k the
    model's part of the linearization that the accepted iterate used
    (its coefficients at the previous iterate, its velocity terms at the
    accepted one), averaged over the sub-steps of the step. The fields add
    up to m (v(t + dt) - v(t))/dt of the step, to round-off.

    The motion calls it at fixed points (beginStep, each linearization,
    each closed sub-step, the accepted step); it records only steps that
    end at a write time, where it costs one more evaluation of each force
    per iterate and one more pass over the pairs per pair law.

    Particles are matched to the written cloud by their id, so a particle
    that changed processor while it was tracked keeps its forces. The
    fields are not read back: a restart ignores them.

Usage
    In constant/<cloud>Properties (motion dynamic only):
    \verbatim
    writeForces     yes;        // yes or no (default no)
    \endverbatim

SourceFiles
    forceBreakdown.C

\*---------------------------------------------------------------------------*/

#ifndef forceBreakdown_H
#define forceBreakdown_H

#include "particleForceList.H"
#include "pairInteraction.H"
#include "particleUpdate.H"
#include "Map.H"
#include <vector>

namespace Foam
{

class forceBreakdown
{
    // Private Data

        //- writeForces
        const bool enabled_;

        //- The forces (dictionary order), then the pair laws
        const wordList names_;

        const label nForces_;

        const scalar phi_;

        const label nSub_;

        //- Is the current step recorded?
        bool active_;

        //- Number of particles of the step
        label n_;


        // Per particle i and model k, at [i*names_.size() + k]

            //- The model's last linearization
            std::vector<emp::LinearizedForce> lin_;

            //- Force at the step's start, at the sub-step's start, and
            //  the phi-weighted mean over the step so far
            std::vector<Eigen::Vector3d> Fstart_, F0_, mean_;


        // The accepted step

            //- Time it ended at (-GREAT: none)
            scalar acceptedTime_;

            //- Row of each particle id
            Map<label> row_;

            //- Mean force of each model, of each row
            std::vector<Eigen::Vector3d> accepted_;


    // Private Member Functions

        label nModels() const
        {
            return names_.size();
        }

        //- Evaluate the linearizations at the velocities of s into F
        void evaluate
        (
            const std::vector<emp::ParticleState>& s,
            std::vector<Eigen::Vector3d>& F
        ) const;


public:

    //- Construct from the cloud properties (writeForces) for the given
    //  forces, pair interaction (nullptr: none) and integration
    forceBreakdown
    (
        const dictionary& cloudProperties,
        const particleForceList& forces,
        const pairInteraction* pairs,
        const scalar phi,
        const label nSubSteps
    );


    // Member Functions

        bool enabled() const
        {
            return enabled_;
        }

        //- Is the current step recorded?
        bool active() const
        {
            return active_;
        }

        //- Start a step of n particles; record it if it ends at a write time
        void beginStep(const label n, const bool writeTime);

        //- Particle i's forces, linearized at the iterate 'in', with the
        //  pair forces of the last evaluation (pairs: nullptr if none)
        void record
        (
            const label i,
            const particleForceList& forces,
            const particleForceInput& in,
            const pairInteraction* pairs
        );

        //- The step's start state s (after its forces were recorded)
        void start(const std::vector<emp::ParticleState>& s);

        //- A sub-solve of the step begins (at the start state)
        void beginSolve();

        //- A sub-step closed at the accepted iterate s
        void closeSubStep(const std::vector<emp::ParticleState>& s);

        //- The step was accepted: keep its forces by particle id
        void accept(const List<const emParticle*>& particles, const scalar t);

        //- Write one vector field per model for the particles of c, when
        //  enabled and the last accepted step ended at c's time
        void write(const Cloud<emParticle>& c) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
