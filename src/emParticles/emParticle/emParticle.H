/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::emParticle

Description
    A rigid sphere carried by the fluid: the particle of Zohdi (2014),
    "Embedded electromagnetically sensitive particle motion in functionalized
    fluids", Comp. Part. Mech. 1:27-45, Sec. 1 and 5.

    State: velocity U (at the end of the step being computed), the mean
    velocity Ustep over that step (displacement/dt), radius R, density rho,
    charge Q, magnetization
    constant gamma (Eq. 3.15), near-field species sign c (Eq. 11.1), the
    contrast beta of its induced dipole (dipolePairLaw.H) and a
    persistent id. Written fields: U, R, rho, Q, gamma, c, beta, id.

    Tracking moves the particle along the straight displacement
    dr = dt Ustep; the cloud sets U and Ustep before tracking (for the
    phi-scheme, Eq. (5.12) summed over the particle sub-steps). A rebound
    reflects both.

    Lazy tracking (doc/numerics.md Sec. 10): the particle keeps its own
    Cartesian position r(). A move whose end lies inside its cell, the
    cell planar and convex (convexCells.H), only sets r: OpenFOAM's
    barycentric state lags behind, at an earlier point of the same cell,
    until a move that leaves the cell (or a write, or a use of the tet)
    first tracks it to r (catchUp). particle::position() is that lagging
    state: outside tracking, read r().

SourceFiles
    emParticleI.H
    emParticle.C
    emParticleIO.C

\*---------------------------------------------------------------------------*/

#ifndef emParticle_H
#define emParticle_H

#include "particle.H"
#include "IOstream.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class emParticle;
class particlePatchInteraction;
class convexCells;
Ostream& operator<<(Ostream&, const emParticle&);

/*---------------------------------------------------------------------------*\
                         Class emParticle Declaration
\*---------------------------------------------------------------------------*/

class emParticle
:
    public particle
{
    // Private Data (the scalar block is read and written as one piece)

        //- Velocity at the end of the step [m/s]
        vector U_;

        //- Mean velocity over the current step, (r(t + dt) - r(t))/dt,
        //  along which move() tracks the particle in a straight line [m/s]:
        //  the phi-scheme's displacement over dt for dynamic motion, U for
        //  tracer and ballistic motion. A rebound reflects it with U; while
        //  a particle re-inserted on another processor is tracked for the
        //  rest of its step it holds the displacement left over dt
        //  (parallelReinsertion.C)
        vector Ustep_;

        //- Radius [m]
        scalar R_;

        //- Density [kg/m^3]
        scalar rho_;

        //- Charge [C]
        scalar Q_;

        //- Magnetization constant, Eq. (3.15) [J/T^2]
        scalar gamma_;

        //- Species sign of the near-field model, Eq. (11.1) [-]
        scalar c_;

        //- Contrast of the induced dipole, (p - f)/(p + 2 f) [-]
        scalar beta_;

        //- Persistent identifier
        label id_;

        //- Cartesian position (lazy tracking): valid unless state_ is
        //  stale
        vector r_;

        //- How r_ and the barycentric state relate
        enum class trackState : unsigned char
        {
            inSync,     //- the barycentric state is at r_ (to round-off)
            lagging,    //- it is at an earlier point of the same cell
            stale       //- r_ is not known (read, parallel transfer)
        };

        trackState state_;

        //- Lower bounds of how far r_ lies behind the face planes of its
        //  cell, less the in-cell test's margin (convexCells). In an
        //  axis-aligned box cell one per axis (behind the nearer of the
        //  two planes normal to x, y, z): a move whose every component is
        //  shorter than its axis' bound stays in the cell without the
        //  test, so a particle moving along a face it is close to is not
        //  tested at every step. In another planar convex cell [0] bounds
        //  the distance to the nearest plane (a move shorter than it
        //  stays) and [1] is -1. All 0 when not known
        float clearance_[3];

        //- The clearance not known
        inline void forgetClearance();

        //- Does the move dr end inside the cell (at least the margin
        //  behind each face plane), by the clearance or else by the
        //  in-cell test of its end? Sets the clearance of the end when it
        //  does (lazy tracking)
        bool lazyMove
        (
            const vector& dr,
            const convexCells& cells,
            label& nTests
        );


public:

    friend class Cloud<emParticle>;

    //- Data passed to the tracking functions: the patch interactions
    class trackingData
    :
        public particle::trackingData
    {
    public:

        particlePatchInteraction& patches;

        //- A probe (a copy tracked to an iterate's position): patches
        //  apply only their geometric rule, without bookkeeping
        //  (particlePatchInteraction::probe)
        const bool probe;

        //- Boundary faces reached since construction
        label patchHits;

        //- The cells where a move inside the cell skips tracking (lazy
        //  tracking); nullptr: every move is tracked
        const convexCells* const fastCells;

        //- Moves that skipped tracking since construction
        label lazyMoves;

        //- In-cell tests of a move's end (where the clearance did not
        //  suffice) since construction
        label cellTests;

        inline trackingData
        (
            const Cloud<emParticle>& cloud,
            particlePatchInteraction& patches,
            const bool probe = false,
            const convexCells* fastCells = nullptr
        );
    };


    // Static Data

        //- Size in bytes of the contiguous vector and scalar fields
        static const std::size_t sizeofFields;


    // Constructors

        //- Construct from position and physical properties
        inline emParticle
        (
            const polyMesh& mesh,
            const vector& position,
            const label celli,
            const vector& U,
            const scalar R,
            const scalar rho,
            const scalar Q,
            const scalar gamma,
            const scalar c,
            const scalar beta,
            const label id
        );

        //- Construct from Istream (parallel transfer and old formats)
        emParticle
        (
            const polyMesh& mesh,
            Istream& is,
            bool readFields = true,
            bool newFormat = true
        );

        virtual autoPtr<particle> clone() const
        {
            return autoPtr<particle>(new emParticle(*this));
        }

        //- Factory class to read-construct particles (parallel transfer)
        class iNew
        {
            const polyMesh& mesh_;

        public:

            iNew(const polyMesh& mesh)
            :
                mesh_(mesh)
            {}

            autoPtr<emParticle> operator()(Istream& is) const
            {
                return autoPtr<emParticle>::New(mesh_, is, true);
            }
        };


    // Member Functions

        // Access

            inline const vector& U() const;
            inline vector& U();
            inline const vector& Ustep() const;
            inline vector& Ustep();
            inline scalar R() const;
            inline scalar rho() const;
            inline scalar Q() const;
            inline scalar gamma() const;
            inline scalar c() const;
            inline scalar beta() const;
            inline label id() const;

            //- Volume [m^3]
            inline scalar volume() const;

            //- Mass [kg]
            inline scalar mass() const;

            //- The position outside tracking (lazy tracking: the
            //  barycentric state may lag behind it). Inside tracking
            //  (patch interactions) it is particle::position()
            inline vector r() const;

            //- Does the barycentric state lag behind r()?
            inline bool lagging() const;

            //- Would a move of the last step's displacement outrun the
            //  clearance of a cell that is not a box (so that the move's
            //  in-cell test walks the cell's faces)? A guess, for asking
            //  the memory for those faces ahead
            inline bool likelyTested(const scalar trackTime) const;


        // Tracking

            //- Track the lagging barycentric state to r() (inside the
            //  cell: no face is met); r() is unchanged. With the lazy
            //  cells, from inside the tet that holds r()
            //  (convexCells::tetHolding)
            void catchUp(const convexCells* cells = nullptr);

            //- catchUp(cells), then r() = particle::position(): the
            //  state a restart reads back from the written cloud
            void settle(const convexCells* cells = nullptr);

            //- Track over trackTime along trackTime*Ustep: moveInCell(),
            //  else trackMove(); false: the particle left the domain
            bool move
            (
                Cloud<emParticle>&,
                trackingData&,
                const scalar trackTime
            );

            //- The move if its end lies inside the particle's cell (lazy
            //  tracking, the cells td.fastCells): r() moved, the step
            //  fraction 1. False: nothing moved, trackMove() must track
            bool moveInCell(trackingData&, const scalar trackTime);

            //- The move tracked by OpenFOAM's tracking, from the
            //  caught-up state (patch interactions, processor
            //  boundaries); false: the particle left the domain
            bool trackMove
            (
                Cloud<emParticle>&,
                trackingData&,
                const scalar trackTime
            );


        // Patch interactions

            //- Non-coupled patches: the patch interaction decides
            bool hitPatch(Cloud<emParticle>&, trackingData& td);

            void hitProcessorPatch(Cloud<emParticle>&, trackingData& td);

            //- Walls are handled in hitPatch; reaching here is a logic error
            void hitWallPatch(Cloud<emParticle>&, trackingData&);

            virtual void transformProperties(const tensor& T);

            virtual void transformProperties(const vector& separation);


    // I-O

        //- Read the written fields; a cloud written without beta (before
        //  the field existed) takes betaDefault (the cloud's,
        //  particleProperties::cloudContrast)
        static void readFields
        (
            Cloud<emParticle>& c,
            const scalar betaDefault
        );

        static void writeFields(const Cloud<emParticle>& c);

        friend Ostream& operator<<(Ostream&, const emParticle&);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "emParticleI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
