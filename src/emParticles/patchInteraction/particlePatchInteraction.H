/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::particlePatchInteraction

Description
    What a particle does when it reaches a non-coupled boundary patch.
    Coupled (cyclic, processor), symmetry, wedge and empty patches keep
    OpenFOAM's own behaviour; every other patch must be named (a patch name
    or a regular expression), else the run stops before the first step;
    so does an entry that is the interaction of no patch, and a key a
    type does not read.

    Types:
      - rebound: reflect the normal velocity with restitution e in [0, 1]
        (e = 1 elastic); tangential velocity is kept.
      - reinsert: periodic re-insertion (the paper's RVE): a particle that
        leaves through this planar patch re-enters through the parallel,
        opposite patch 'neighbourPatch' at the translated position, with
        its exit velocity. The fluid sees ordinary patches there (e.g. a
        fixed velocity). Give the pair both ways; the neighbour must be
        the patch moved across the domain along its normal (same area and
        extent), else the run stops before the first step. In parallel the particle
        is handed to the processor that holds its new position, which
        tracks it for the rest of the step (parallelReinsertion.H).
      - escape:  the particle leaves the domain and is removed; the
        number that left per face is accumulated in the field
        escapedNumber (boundary values on the patch, written with each
        time and read back on a restart, as the deposits are).
      - stick:   the particle deposits on the face and is removed; the
        number and mass deposited per face are accumulated in the fields
        depositedNumber and depositedMass (written with the fluid fields,
        boundary values on the patch; ParaView shows them on the patch),
        their areal densities per m^2 of face in depositedNumberDensity
        [1/m^2] and depositedMassDensity [kg/m^2] (written, derived: not
        read back). A landing (particle id, time, position, velocity,
        patch, face) is recorded when a function object asks for it
        (depositionFunctionObject.H).
        With 'at surface;' it deposits at the end of the first step after
        which its surface touches the patch (on the face nearest to its
        centre, found as contact walls find theirs, wallFaces.H, also on
        another processor's face), else ('at centre;', the default) when
        its centre reaches the patch (also with 'at surface', if a step
        carries the centre there).
      - contact: the particle's surface meets the wall: a contact law
        (overlap, Hertz or springDashpot, the pair laws' wall forms) and
        optionally the stick/slip friction of Eqs. (5.5)-(5.8) act with
        the wall as a partner of infinite mass at rest, at every iterate
        of the particle step (wallInteraction.H; motion dynamic only).
        The centre must never reach the wall: an iterate whose centre
        lies on or behind a contact face rejects the step, and a centre
        that reaches one while tracked stops the run.

Usage
    In constant/<cloud>Properties:
    \verbatim
    patchInteraction
    {
        walls       { type rebound; e 0.9; }
        outlet      { type escape; }
        left        { type reinsert; neighbourPatch right; }
        right       { type reinsert; neighbourPatch left; }
        "bottom.*"  { type stick; }             // at centre (default)
        top         { type stick; at surface; }
        floor       { type contact;
                      law { model springDashpot; kn 1e4; e 0.9; }
                      friction { Kf 0.01; muS 0.3; muD 0.2; } } // optional
    }
    \endverbatim

SourceFiles
    particlePatchInteraction.C

\*---------------------------------------------------------------------------*/

#ifndef particlePatchInteraction_H
#define particlePatchInteraction_H

#include "fvMesh.H"
#include "volFields.H"
#include "Enum.H"
#include "DynamicList.H"
#include "particleProperties.H"
#include "wallFaces.H"
#include "Cloud.H"
#include "cellLocator.H"

namespace Foam
{

class emParticle;

/*---------------------------------------------------------------------------*\
                      Class particlePatchInteraction Declaration
\*---------------------------------------------------------------------------*/

class particlePatchInteraction
{
public:

    enum class interactionType
    {
        none, rebound, escape, stick, reinsert, contact
    };

    //- A particle re-inserted in a parallel run, waiting for the processor
    //  that holds its new position
    struct pendingParticle
    {
        point x;
        vector U;
        vector Ustep;
        particleProperties props;
        label id;

        //- Fraction of the step still to be tracked
        scalar remaining;

        //- The processor and its cell behind the matching face of the
        //  neighbour patch, where the particle re-enters; -1 for both
        //  when the faces do not match (the cell octrees search then)
        label proc;
        label cell;
    };

    //- A particle deposited on a stick patch
    struct landing
    {
        label id;

        //- When it landed: the step's start plus the tracked fraction of
        //  the step (at the step's end for 'at surface')
        scalar t;

        //- Its centre and velocity when it landed
        point x;
        vector U;

        label patch;

        //- The face within the patch, on the processor that holds it
        label face;

        scalar mass;
    };

    static const Enum<interactionType> interactionTypeNames;

    //- Where a stick patch catches a particle
    enum class stickAt { centre, surface };

    static const Enum<stickAt> stickAtNames;


private:

    // Private Data

        const fvMesh& mesh_;

        //- Per patch: the interaction type (none for OpenFOAM-handled)
        List<interactionType> type_;

        //- Per patch: restitution coefficient (rebound only)
        scalarList e_;

        //- Per patch: the dictionary of a contact patch (else null),
        //  read by wallInteraction
        PtrList<dictionary> contact_;

        //- The stick patches that catch a particle at its surface, and
        //  their faces (built at the first step)
        DynamicList<label> stickAtSurface_;
        autoPtr<wallFaces> stickFaces_;

        //- Per patch: the neighbour patch (reinsert only, else -1)
        labelList neighbour_;

        //- Per patch: the translation onto the neighbour patch and the
        //  outward unit normal (reinsert only)
        vectorField translation_;
        vectorField normal_;

        //- Small inward shift of a re-inserted particle [m]
        scalar nudge_;

        //- Per reinsert patch face: the cell behind the matching face of
        //  the neighbour patch, where a particle leaving through that face
        //  re-enters (the search starts there: no octree of the cells),
        //  and the processor holding that cell (in parallel the two
        //  patches' faces are matched over all processors). Empty for a
        //  patch whose faces the neighbour's do not match
        List<labelList> imageCells_;
        List<labelList> imageProcs_;

        //- The cell search for re-insertions without matching faces (built
        //  on first use)
        mutable autoPtr<cellLocator> cells_;

        //- Particles re-inserted since the start of the run
        label nReinserted_;

        //- Parallel re-insertions of the current move
        DynamicList<pendingParticle> pending_;

        //- Number of particles deposited per face
        volScalarField depositedNumber_;

        //- Mass deposited per face [kg]
        volScalarField depositedMass_;

        //- The deposits per m^2 of face [1/m^2] and [kg/m^2] (derived)
        volScalarField depositedNumberDensity_;
        volScalarField depositedMassDensity_;

        //- Number of particles that escaped per face
        volScalarField escapedNumber_;

        //- Are landings recorded (a function object takes them)?
        bool recordLandings_;

        //- The landings on this processor since the last takeLandings()
        DynamicList<landing> landings_;

        //- The escapes on this processor since the last takeEscapes()
        //  (recorded with the landings)
        DynamicList<landing> escapes_;


    // Private Member Functions

        //- Does OpenFOAM's particle class handle this patch itself?
        static bool handledByOpenFOAM(const polyPatch& pp);

        void readPatch(const label patchi, const dictionary& dict);

        //- The outward unit normal of a planar patch and a point of it
        //  (all processors); error otherwise, naming the patch by its
        //  role in dict ("Patch" or "neighbourPatch")
        vector planeNormal
        (
            const polyPatch& pp,
            const dictionary& dict,
            const word& role,
            point& origin
        ) const;

        //- Check and store the translation of a reinsert patch
        void readReinsert(const label patchi, const dictionary& dict);

        //- The position x on the neighbour patch where the particle, on
        //  a reinsert patch, re-enters, and the cell holding it (-1: none)
        label reinsertCell(const emParticle& p, point& x) const;

        //- Reflect the particle's normal velocity at its rebound patch
        void rebound(emParticle& p) const;

        //- Move the particle onto the neighbour patch of its patch; in
        //  parallel record it as pending and return false (remove it)
        bool reinsert(emParticle& p);

        //- A per-face count: read back if present (restart), written
        //  with each time
        volScalarField depositField(const word& name, const dimensionSet&);

        //- A per-face density: field/face area, written, not read
        volScalarField densityField
        (
            const word& name,
            const volScalarField& perFace
        ) const;

        //- Particle p on the face of patchi it hits: its id, the time in
        //  the step, position, velocity and mass
        landing atFace(const emParticle& p, const label patchi) const;

        //- Count a landing on its face (of this processor)
        void deposit(const landing& l);


public:

    //- Construct from the cloud's patchInteraction dictionary
    particlePatchInteraction(const fvMesh& mesh, const dictionary& dict);


    // Member Functions

        //- Deposit the particles whose surface touches a stick patch with
        //  'at surface' (after the step's move; called on every processor)
        void depositAtSurface(Cloud<emParticle>& particles);

        //- Apply the interaction of the particle's current patch.
        //  Returns false when OpenFOAM's own handling is to be used.
        bool correct(emParticle& p, bool& keepParticle);

        //- As correct() for a probe, a copy of a particle tracked to an
        //  iterate's position (phiSchemeMotion.H): the patch's geometric
        //  rule without bookkeeping. rebound reflects as correct() does;
        //  reinsert moves it as correct() does in a serial run; otherwise
        //  (escape, stick, reinsert in parallel) it stops at the face
        bool probe(emParticle& p, bool& keepParticle) const;

        //- Particles that escaped on this processor, since the case's
        //  start (restart included)
        label nEscaped() const;

        //- The interaction type of patch patchi
        interactionType type(const label patchi) const
        {
            return type_[patchi];
        }

        //- Number deposited per face (boundary values on stick patches)
        const volScalarField& depositedNumber() const
        {
            return depositedNumber_;
        }

        //- Number escaped per face (boundary values on escape patches)
        const volScalarField& escapedNumber() const
        {
            return escapedNumber_;
        }

        //- Record each landing and each escape from now on
        //  (takeLandings() and takeEscapes() take them)
        void recordLandings()
        {
            recordLandings_ = true;
        }

        //- The landings on this processor since the last call
        DynamicList<landing> takeLandings()
        {
            DynamicList<landing> taken;
            taken.transfer(landings_);
            return taken;
        }

        //- The escapes on this processor since the last call: as a
        //  landing, on the escape patch's face it crossed
        DynamicList<landing> takeEscapes()
        {
            DynamicList<landing> taken;
            taken.transfer(escapes_);
            return taken;
        }

        label nReinserted() const
        {
            return nReinserted_;
        }

        //- The dictionary of contact patch patchi, or nullptr
        const dictionary* contactDict(const label patchi) const
        {
            return contact_.set(patchi) ? &contact_[patchi] : nullptr;
        }

        //- Take the parallel re-insertions recorded since the last call
        //- The cell search of re-insertions whose faces do not match
        const cellLocator& cells() const
        {
            if (!cells_.valid())
            {
                cells_.reset(new cellLocator(mesh_));
            }
            return *cells_;
        }

        DynamicList<pendingParticle> takePending()
        {
            DynamicList<pendingParticle> taken;
            taken.transfer(pending_);
            return taken;
        }

        //- The coordinate directions spanned by a cyclic (translational)
        //  or reinsert patch pair
        Vector<bool> periodicDirections() const;

        //- The translations of the cyclic (translational) and reinsert
        //  patch pairs, one per patch (both ways), the same on every
        //  processor
        List<vector> periodicTranslations() const;

        //- Total number of deposited particles (all processors)
        scalar nDeposited() const;
};

//- Equal in every member (List's IO compares entries)
inline bool operator==
(
    const particlePatchInteraction::pendingParticle& a,
    const particlePatchInteraction::pendingParticle& b
)
{
    return
        a.x == b.x && a.U == b.U && a.Ustep == b.Ustep
     && a.props.R == b.props.R && a.props.rho == b.props.rho
     && a.props.Q == b.props.Q && a.props.gamma == b.props.gamma
     && a.props.c == b.props.c && a.props.beta == b.props.beta
     && a.id == b.id
     && a.remaining == b.remaining && a.proc == b.proc
     && a.cell == b.cell;
}


inline bool operator==
(
    const particlePatchInteraction::landing& a,
    const particlePatchInteraction::landing& b
)
{
    return
        a.id == b.id && a.t == b.t && a.x == b.x && a.U == b.U
     && a.patch == b.patch && a.face == b.face && a.mass == b.mass;
}


inline bool operator!=
(
    const particlePatchInteraction::landing& a,
    const particlePatchInteraction::landing& b
)
{
    return !(a == b);
}


inline Ostream& operator<<
(
    Ostream& os,
    const particlePatchInteraction::landing& l
)
{
    return os << l.id << token::SPACE << l.t << token::SPACE << l.x
        << token::SPACE << l.U << token::SPACE << l.patch << token::SPACE
        << l.face << token::SPACE << l.mass;
}


inline Istream& operator>>(Istream& is, particlePatchInteraction::landing& l)
{
    return is >> l.id >> l.t >> l.x >> l.U >> l.patch >> l.face >> l.mass;
}


inline bool operator!=
(
    const particlePatchInteraction::pendingParticle& a,
    const particlePatchInteraction::pendingParticle& b
)
{
    return !(a == b);
}


inline Ostream& operator<<
(
    Ostream& os,
    const particlePatchInteraction::pendingParticle& q
)
{
    return os << q.x << token::SPACE << q.U << token::SPACE << q.Ustep
        << token::SPACE << q.props << token::SPACE << q.id << token::SPACE
        << q.remaining << token::SPACE << q.proc << token::SPACE << q.cell;
}


inline Istream& operator>>
(
    Istream& is,
    particlePatchInteraction::pendingParticle& q
)
{
    return
        is >> q.x >> q.U >> q.Ustep >> q.props >> q.id >> q.remaining
           >> q.proc >> q.cell;
}

} // End namespace Foam

#endif

// ************************************************************************* //
