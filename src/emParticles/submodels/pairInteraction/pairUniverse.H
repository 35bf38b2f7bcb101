/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::pairUniverse

Description
    The particles a processor's pair lists are built over (doc/numerics.md
    Sec. 9), kept from one build of the lists to the next while particles
    change processor. A build fixes the universe: a slot for each of the
    processor's own particles, then one for each halo particle (pairHalo.H)
    of the second of two halo passes: the first gives the halo of the own
    particles, the second everything within range + skin of those and of
    the own ones (the anchors). Between builds a particle moves less than
    skin/2, so an anchor that becomes this processor's own has all its
    partners in the universe; an own particle in no anchor slot (injected,
    or entering where this processor had no particle near it) asks for a
    build.

    Slots are keyed by particle id. Each slot knows its holders: the
    processors whose universe has it (its owner at the build and those its
    owner sent it to), sent with it at the build; whoever owns the particle
    later sends its state there, so no processor needs to know where a
    particle went. Per step (assign, exchangeProperties) each own particle
    is matched to its slot and its radius, mass, weight and id sent to the
    slot's other holders, which tells each processor the current owner of
    every slot; a slot nobody sends is absent (the particle left the
    domain). Per evaluation (exchangeStates) positions and velocities
    follow the same plan. Serial: every slot is an own particle's, and
    the universe keeps no holders or owners.

    Memory: per slot a role, an anchor flag and (in parallel) an owner and
    its holders; per own particle its slot. A particle is found by id in
    the slots sorted by id (4 bytes a slot, sorted only when the own
    particles changed order or processor after a build), not in a hash
    map (about 40 bytes an entry). The slot properties (radius, mass,
    weight, id) are the caller's, the only copy: the caller writes an own
    particle's into its slot (pairInteraction.H).

SourceFiles
    pairUniverse.C

\*---------------------------------------------------------------------------*/

#ifndef pairUniverse_H
#define pairUniverse_H

#include "pairHalo.H"
#include "particleUpdate.H"
#include <vector>

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class pairUniverse Declaration
\*---------------------------------------------------------------------------*/

class pairUniverse
{
public:

    //- What a slot is this step; a pair is evaluated when both its
    //  slots are present and one is own
    enum role : char
    {
        absent = 0,
        remote = 1,
        own = 3
    };

    //- The per-slot properties the pair loop reads
    struct slotData
    {
        std::vector<double>& R;
        std::vector<double>& m;
        std::vector<double>& w;

        //- The contrast of the induced dipole (dipolePairLaw)
        std::vector<double>& beta;
        std::vector<long>& id;
    };


private:

    // Private Data

        //- The slots' ids (the slot data's, of the last build)
        const std::vector<long>* ids_;

        //- The slots in the order of their ids, for find(); sorted when
        //  first needed after a build (a serial run whose particles keep
        //  their order never needs it)
        mutable std::vector<int> byId_;

        //- Processors whose universe holds each slot (compressed by row);
        //  empty in serial
        std::vector<label> holderStart_;
        std::vector<label> holders_;

        //- Slots an own particle may move into without a build
        std::vector<char> anchor_;

        std::vector<char> role_;

        //- The owner of each slot this step (-1: absent); empty in serial
        //  (the owner of an own slot is this processor)
        std::vector<label> owner_;

        //- Slot of each own particle, in cloud order
        std::vector<int> ownSlot_;

        //- The previous ownSlot_, assign's hints (swapped with it: a
        //  step allocates nothing)
        std::vector<int> hints_;

        //- Per processor: the own particles sent there, the slots received
        List<std::vector<int>> sendTo_;
        List<std::vector<int>> receiveInto_;

        label nBuilds_;


    // Private Member Functions

        //- Send nComp doubles per particle along sendTo_, pack(i, p)
        //  writing own particle i's; unpack(slot, p) for each received
        template<class Pack, class Unpack>
        void exchange
        (
            const label nComp,
            const Pack& pack,
            const Unpack& unpack
        );

        //- sendTo_ from the holders of the own particles' slots
        void planSends();


public:

    pairUniverse();


    // Member Functions

        //- Build the universe over the own particles, whose properties
        //  the slot data hold in cloud order, and the halo's last build
        //  (nullptr in serial): the halo particles' slots are appended;
        //  firstHop: the ids of the first halo pass (anchors); collective
        void build
        (
            const pairHalo* halo,
            const std::vector<long>& firstHop,
            const slotData& slots
        );

        //- Match the own particles (ids in cloud order) to their slots;
        //  false when one is not in an anchor slot (a build is needed)
        bool assign(const std::vector<long>& ids);

        //- Send the own particles' properties (in their slots of the slot
        //  data) to the other holders of their slots, receive the others'
        //  (their owners); collective
        void exchangeProperties(const slotData& slots);

        //- The states s of the own particles into their slots of x, v, and
        //  the others' from their owners; collective. Absent slots are not
        //  written
        void exchangeStates
        (
            const std::vector<emp::ParticleState>& s,
            std::vector<Eigen::Vector3d>& x,
            std::vector<Eigen::Vector3d>& v
        );

        label size() const
        {
            return label(role_.size());
        }

        //- Number of own particles assigned (by the last build or assign)
        label nOwn() const
        {
            return label(ownSlot_.size());
        }

        //- Slot of own particle i (-1: none, a build is needed)
        int slot(const label i) const
        {
            return ownSlot_[i];
        }

        //- Slot of particle id, or -1
        int find(const long id) const;

        const std::vector<char>& roles() const
        {
            return role_;
        }

        //- Per slot: is it an anchor (own at the build, or a particle that
        //  may become own before the next one)? Only pairs with an anchor
        //  can be this processor's work until the next build
        const std::vector<char>& anchors() const
        {
            return anchor_;
        }

        //- The processor owning the particle of slot k this step (-1:
        //  absent)
        label owner(const int k) const
        {
            if (owner_.empty())
            {
                return role_[k] == own ? Pstream::myProcNo() : -1;
            }
            return owner_[k];
        }

        label nBuilds() const
        {
            return nBuilds_;
        }
};

} // End namespace Foam

#endif

// ************************************************************************* //
