/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::pairInteraction

Description
    The forces between particles (doc/physics.md Sec. 5): owns the pair
    settings, the runtime-selected pair laws (pairLaw), the bin-list/Verlet
    neighbour search (kernels/neighbourSearch.H), the exchange of particles
    between processors and the wall time spent. Constructed only when the
    cloud names 'pairInteractions'.

    The laws of a pair are evaluated in the order contact, friction, near
    field, dipole (pairLawSum); the search's loop visits every pair once
    and adds +F to i and -F to j.

    Any mesh: the neighbour search bins the mesh's bounding box. A
    direction is periodic for the pairs when a cyclic (translational) or
    reinsert patch pair is translated along it, with the translation's
    length as the period (which may be shorter than the bounding box, as
    for a sheared block); a translation off the coordinate axes is refused.

    In parallel each processor evaluates the pairs of its own particles
    over its universe (pairUniverse.H): its own particles and the other
    processors' within range + skin of its own and of those that may
    become its own before the next build, through periodic faces too. A
    pair across a processor boundary is evaluated on both sides, each
    keeping the force on its own particle (the two are opposite to
    round-off). The positions and velocities of the universe's particles
    are sent at every evaluation, by whichever processor owns them; the
    universe and the neighbour list over it are built again when a
    particle has moved more than skin/2 since the last build, or when a
    particle is own where it was not expected (injected, or come where
    this processor had no particle near it). Particles changing processor
    or the cloud's order do not rebuild them. The neighbour search's bins
    span only the window around the anchors (emp::windowAround: their
    bounding box grown by range + skin, unwrapped across periodic faces,
    the whole box in a direction where that is not shorter): O(N/P + halo)
    bins per processor, not O(N). The log's 'neighbour bins' is the
    largest number of the last build on any processor.

    Laws with a contact history (tangentialSpring): the motion tells the
    pair interaction when an evaluation is at a step's start state, when a
    solve starts over from it (restoreStepStart), when a sub-step is
    accepted and when the step is (endStep); see pairLaw.H. The history is
    written with every write time and read back on a restart
    (contactHistoryIO.H).

Usage
    In constant/<cloud>Properties:
    \verbatim
    pairInteractions
    {
        contact     { model overlap; Kp 0.01; pp 2; }   // overlapPairLaw.H
                 // { model Hertz; Estar 1e7; }         // HertzPairLaw.H
                 // { model springDashpot; kn 1e4; e 0.9; }
                 // { model none; }
        friction    { Kf 0.01; muS 0.3; muD 0.2; }      // optional,
                                    // Eq. (5.6), frictionPairLaw.H
                 // { model tangentialSpring; kt 1e3; etat 0;
                 //   muS 0.3; muD 0.2; }               // tangentialSpring-
                                                        // PairLaw.H
        nearField   { basis mass; a1 1e-3; beta1 2;     // optional
                      a2 1e-9; beta2 4; cutoff 5e-3; }
        dipole      { field magnetic; beta 0.5;         // optional,
                      fluidRelativePermeability 1;      // dipolePairLaw.H
                      cutoff 4; }
        skin            0.2;    // Verlet skin / largest radius, [0, 10]
        refreshInterval 0;      // extra rebuild every n updates (0: off)
    }
    \endverbatim

SourceFiles
    pairInteraction.C

\*---------------------------------------------------------------------------*/

#ifndef pairInteraction_H
#define pairInteraction_H

#include "pairLaw.H"
#include "emParticle.H"
#include "Cloud.H"
#include "fvMesh.H"
#include "PtrList.H"
#include "DynamicList.H"
#include "neighbourSearch.H"
#include "particleUpdate.H"
#include "contactHistoryIO.H"
#include "pairHalo.H"
#include "pairUniverse.H"
#include "externalFieldTable.H"
#include <vector>

namespace Foam
{

//- The pair laws over particle arrays (velocity, radius, mass and pair
//  weight by index), for the pair loops of the neighbour search
struct pairLawSum
{
    const std::vector<Eigen::Vector3d>& v;
    const std::vector<double>& R;
    const std::vector<double>& m;
    const std::vector<double>& w;
    const std::vector<long>& id;
    const PtrList<pairLaw>& laws;

    //- The induced moments by index (nullptr: no law uses them)
    const std::vector<Eigen::Vector3d>* mu;

    //- The pair (i, j) at separation rij as the laws see it
    emp::PairInput input
    (
        const int i,
        const int j,
        const Eigen::Vector3d& rij
    ) const
    {
        const double d = rij.norm();
        return
        {
            rij, d, emp::unitNormal(rij, d), v[j] - v[i],
            R[i], R[j], m[i], m[j], w[i]*w[j], id[i], id[j],
            mu ? &(*mu)[i] : nullptr, mu ? &(*mu)[j] : nullptr
        };
    }

    Eigen::Vector3d operator()
    (
        const int i,
        const int j,
        const Eigen::Vector3d& rij
    ) const
    {
        const emp::PairInput pair(input(i, j, rij));
        emp::PairResult sum{Eigen::Vector3d::Zero(), 0};
        for (const pairLaw& law : laws)
        {
            law.add(pair, sum);
        }
        return sum.F;
    }
};


//- One law's part of pairLawSum: the laws before it evaluated as there
//  (friction reads the contact law's fn), the force of law k alone returned
struct pairLawPart
{
    const pairLawSum& all;
    const label k;

    Eigen::Vector3d operator()
    (
        const int i,
        const int j,
        const Eigen::Vector3d& rij
    ) const
    {
        const emp::PairInput pair(all.input(i, j, rij));
        emp::PairResult sum{Eigen::Vector3d::Zero(), 0};
        for (label l = 0; l < k; ++l)
        {
            all.laws[l].add(pair, sum);
        }
        const Eigen::Vector3d before(sum.F);
        all.laws[k].add(pair, sum);
        return sum.F - before;
    }
};


/*---------------------------------------------------------------------------*\
                       Class pairInteraction Declaration
\*---------------------------------------------------------------------------*/

class pairInteraction
{
    // Private Data

        //- In evaluation order: contact, friction, near field, dipole
        PtrList<pairLaw> laws_;

        //- Their keywords in the pairInteractions dictionary
        wordList lawNames_;

        //- The laws with a pair weight (pairLaw::weighted), in order
        labelList weighted_;

        autoPtr<emp::NeighbourSearch> search_;

        Vector<bool> periodic_;

        //- The period of each periodic direction (0 in the others)
        vector period_;

        //- In parallel: the other processors' particles this one needs
        autoPtr<pairHalo> halo_;

        //- The particles the lists are over (slots), and which are own
        pairUniverse universe_;

        //- Per slot: the force of the last evaluation, and radius, mass,
        //  pair weight, contrast (beta) and id taken once per step (an
        //  own particle's written into its slot, the only copy; in cloud
        //  order while a build is due, as the build takes them)
        std::vector<Eigen::Vector3d> F_;
        std::vector<double> R_, m_, w_, beta_;
        std::vector<long> id_;

        //- The number of own particles
        label nOwn_;

        //- The extra rebuild every refresh_ evaluations (0: off), and the
        //  evaluations since the last build; the universe is built with
        //  the list, so that moved() measures from its build (the
        //  search's positions of the last build)
        label refresh_;
        label sinceBuild_;

        //- Particles changed processor: move the contact history
        bool moveContacts_;

        //- Steps at whose start the own particles of a processor changed
        //  (processor, order, number)
        label nChanged_;

        //- Contacts sent to every processor so far (neither particle own
        //  or in the universe where they were held)
        label contactsEverywhere_;

        //- What the halo's migrant pass receives (kept between builds)
        std::vector<double> haloBuf_;

        //- The halo build's anchors (kept between builds: their room)
        std::vector<Eigen::Vector3d> anchors_;

        //- Each law's own force of the last evaluation, when recorded
        bool recordLaws_;
        std::vector<std::vector<Eigen::Vector3d>> lawF_;

        //- Per slot: the positions and velocities of the last evaluation,
        //  written anew by each (kept between evaluations, so that none
        //  allocates and first touches them)
        std::vector<Eigen::Vector3d> x_, v_;

        //- The own particles' ids in cloud order, taken at each step's
        //  start (kept between steps, as x_ and v_)
        std::vector<long> ownIds_;

        //- Rebuild the lists at the next evaluation (an own particle is in
        //  no slot that expected it)
        bool rebuild_;

        //- Wall time of the evaluations since the last takeTime() [s]
        double time_;

        //- Evaluations so far (each a pass over the pairs)
        label nEvaluations_;

        //- Largest number of neighbour-search bins of the last build on
        //  any processor, and of universe slots
        label maxBins_;
        label maxSlots_;

        //- Writes the laws' contact history with every write time (only
        //  when a law has one)
        autoPtr<contactHistoryIO> historyIO_;

        //- The law that reads induced moments (-1: none), the applied
        //  field inducing them, and per slot the moments of the last
        //  evaluation (from the field at the slot's position)
        label momentLaw_;
        const externalField* momentField_;
        std::vector<Eigen::Vector3d> mu_;


    // Private Member Functions

        void readLaws(const dictionary& dict);

        //- The applied field of the law that uses moments, if one does;
        //  a missing field or a volField stops, naming the law's
        //  dictionary
        void findMomentField
        (
            const dictionary& dict,
            externalFieldTable* fields
        );

        //- The moments of the present slots at the positions x
        void evaluateMoments(const std::vector<Eigen::Vector3d>& x);

        //- The search box of the mesh's bounds and the periodic
        //  translations (setting periodic_)
        emp::Box searchBox
        (
            const fvMesh& mesh,
            const dictionary& dict,
            const List<vector>& translations
        );

        //- Has an own particle moved more than skin/2 since the last
        //  build? (all processors)
        bool moved(const std::vector<emp::ParticleState>& s) const;

        //- The own particles' properties from their slots into slots
        //  0..nOwn-1 in cloud order, the halo's dropped (before a build)
        void ownFirst();

        //- Build the universe (halo passes in parallel) for the own
        //  particles at s; collective
        void buildUniverse(const std::vector<emp::ParticleState>& s);

        //- Move the contacts of the laws with a history to the processors
        //  of their particles (after particles changed processor)
        void moveContacts();

        //- Stop when two of the particles (ids: this processor's) share
        //  an id (the history's key)
        void checkUniqueIds
        (
            const std::vector<long>& ids,
            const word& cloudName
        ) const;


public:

    //- Construct from the pairInteractions dictionary for a mesh with
    //  the given periodic translations (particlePatchInteraction::
    //  periodicTranslations()) and particles of radius at most Rmax; a
    //  contact history is read from the cloud's folder of the current
    //  time if there is one; fields: the cloud's applied fields (a law
    //  that uses induced moments needs one; nullptr: none)
    pairInteraction
    (
        const fvMesh& mesh,
        const dictionary& dict,
        const List<vector>& translations,
        const scalar Rmax,
        const word& cloudName,
        externalFieldTable* fields = nullptr
    );

    //- The pair interaction the cloud properties name, or nullptr
    static autoPtr<pairInteraction> New
    (
        const fvMesh& mesh,
        const dictionary& cloudProperties,
        const List<vector>& translations,
        const Cloud<emParticle>& particles,
        externalFieldTable* fields = nullptr
    );


    // Member Functions

        //- Take this processor's particle properties at the step's start
        void beginStep(const Cloud<emParticle>& particles);

        //- Pair forces at the states s (this processor's particles, in
        //  cloud order) over a particle sub-step h: an iterate of a
        //  sub-step, or the step's start state (atStepStart)
        void evaluate
        (
            const std::vector<emp::ParticleState>& s,
            const scalar h,
            const bool atStepStart = false
        );

        //- A solve starts over from the step's start state (contact
        //  history: the committed one)
        void restoreStepStart();

        //- The sub-step whose last evaluation was the accepted state
        void acceptSubStep();

        //- The step is accepted (contact history: commit)
        void endStep();

        //- Pair force on this processor's particle i, of the last evaluation
        const Eigen::Vector3d& force(const label i) const
        {
            return F_[universe_.slot(i)];
        }

        //- The laws' keywords (contact, friction, nearField), in
        //  evaluation order
        const wordList& lawNames() const
        {
            return lawNames_;
        }

        //- Per slot: the induced moments of the last evaluation (empty
        //  when no law uses them)
        const std::vector<Eigen::Vector3d>& moments() const
        {
            return mu_;
        }

        //- The induced moment of this processor's particle i, of the last
        //  evaluation (a law uses moments)
        const Eigen::Vector3d& moment(const label i) const
        {
            return mu_[universe_.slot(i)];
        }

        //- Also evaluate each law's own force at the next evaluations
        //  (a pass over the pairs per law, for output: forceBreakdown)
        void recordLaws(const bool on)
        {
            recordLaws_ = on;
        }

        //- Force of law k alone on this processor's particle i, of the
        //  last evaluation while recordLaws is on
        const Eigen::Vector3d& lawForce(const label k, const label i) const
        {
            return lawF_[k][universe_.slot(i)];
        }

        //- Wall time of the evaluations since the last call [s]
        scalar takeTime();

        //- The halo (nullptr in a serial run)
        const pairHalo* halo() const
        {
            return halo_.get();
        }

        void describe(Ostream& os) const;

        //- Evaluations so far
        label nEvaluations() const
        {
            return nEvaluations_;
        }

        //- Appended to the cloud's step summary: the evaluations and
        //  builds of the neighbour list so far; in parallel the halo's
        //  sizes at its last build
        void info(Ostream& os) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
