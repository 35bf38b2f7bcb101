/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::patchInjector

Description
    Particles entering through a patch at a number rate or a mass flow
    rate (a Function1 of time), at positions uniformly random over the
    patch (weighted by area), with the fluid velocity of their cell or a
    given velocity, diameters from OpenFOAM's distributionModels (normal,
    RosinRammler, uniform, fixedValue, general, ...) and the other
    properties as initialParticles gives them (particleProperties.H).

    Count. At the end t of a step the amount due is
    I(t) = integral(rate, start, min(t, end)) (Function1::integrate, from
    the start: no sum of steps drifts); with a number rate, the particles
    drawn so far (injected + refused) are floor(I(t)), with a mass flow
    rate particles are drawn while the mass drawn plus the next one's
    rho pi d^3/6 is at most I(t). An I within 1e-12 (relative) of an
    integer or of the next mass reaches it: round-off never drops a
    particle. The state written is the counts (and the mass drawn); the
    'carry' written beside them is I(t) minus what was drawn.

    Positions. The patch's faces are split into triangles (face centre and
    edge); the triangles of all processors, sorted by their centroids, form
    one list on every processor, the same for any decomposition. A
    triangle is drawn with probability proportional to its area, a point
    uniformly in it, and the centre is put R inside the domain along the
    face's normal. The lowest processor holding a cell at that point adds
    the particle.

    Random numbers. Each particle's stream is OpenFOAM's Random seeded by
    injectionSeed(seed, name, step, index, attempt) (injectionSeed.H):
    a parallel run draws the serial run's particles, a restarted run the
    continuous run's.

    Overlaps. A position whose particle overlaps a particle in the domain
    or one injected earlier in the step is drawn again, up to maxAttempts
    times; a particle still without room is refused: counted (nRefused,
    written with the state and in the log), never added. The tests look
    only at the particles in the neighbouring cells of a hash grid
    (kernels/overlapGrid.H): O(1) a draw, not O(particles near the patch).

    OpenFOAM's patchInjectionBase draws its positions with one random
    generator shared over the run and its processors' faces in the
    decomposition's order: a parallel or restarted run would draw other
    positions. Its idea (area-weighted triangles, the owner processor adds)
    is kept; the order and the seeding are made independent of both.

Usage
    In the 'injectors' dictionary of constant/<cloud>Properties:
    \verbatim
    inlet
    {
        type            patch;
        patch           inlet;          // a patch of the mesh
        numberRate      constant 2000;  // [1/s], Function1, >= 0, finite
     // massFlowRate    constant 1e-6;  // [kg/s], instead of numberRate
        start           0;              // [s], optional (default 0)
        end             1;              // [s], optional (default: never)
        U               fluid;          // the cell's fluid velocity, or
                                        // a vector [m/s], e.g. (0 0 0.1)
        sizeDistribution                // diameters [m], in (0, duct]
        {
            type        normal;         // OpenFOAM's distributionModels
            normalDistribution
            {
                expectation 2e-4; variance 2e-5;
                minValue 1e-4; maxValue 3e-4;
            }
        }
        seed            1;              // >= 0
        maxAttempts     10;             // draws per particle, >= 1
                                        // (optional, default 10)
        // the particle properties of initialParticles but radius:
        density         2500;
        chargeDensity   1e-3;           // or charge, or specificCharge
        gamma           0;
        species         1;
        beta            0.5;            // optional: default the dipole
                                        // law's (particleProperties.H)
    }
    \endverbatim
    The largest diameter must be at most the patch's width (the second
    largest side of its bounding box) and twice the largest radius a
    particle may have (particleProperties.H).

SourceFiles
    patchInjector.C

\*---------------------------------------------------------------------------*/

#ifndef patchInjector_H
#define patchInjector_H

#include "particleInjector.H"
#include "particleProperties.H"
#include "cellLocator.H"
#include "Function1.H"
#include "Random.H"
#include "distributionModel.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class patchInjector Declaration
\*---------------------------------------------------------------------------*/

class patchInjector
:
    public particleInjector
{
    // Private Data

        const fvMesh& mesh_;

        const volVectorField& U_;

        //- The dictionary, for messages
        const dictionary dict_;

        const label patchi_;

        //- The patch's triangles, sorted by centroid: corners, unit
        //  outward normal, cumulative area
        List<FixedList<point, 3>> triangles_;
        vectorField normals_;
        scalarField cumulativeArea_;

        //- numberRate [1/s] or massFlowRate [kg/s]
        autoPtr<Function1<scalar>> rate_;
        bool massRate_;

        scalar start_;
        scalar end_;

        //- Given velocity, unless fluidVelocity_
        bool fluidVelocity_;
        vector velocity_;

        //- The generator the distribution draws from, re-seeded per draw
        mutable Random rndGen_;
        autoPtr<distributionModel> sizes_;

        label seed_;
        label maxAttempts_;

        //- Particle properties but radius, and the largest radius
        dictionary properties_;
        scalar Rmax_;

        //- The contrast of a particle when the injector gives none: the
        //  cloud's (particleProperties::cloudContrast)
        const scalar betaDefault_;
        scalar density_;

        const cellLocator locator_;

        //- This processor's points' box
        const boundBox localBox_;

        // State
        label nInjected_;
        label nRefused_;

        //- The mass of the particles drawn so far (massFlowRate)
        scalar massDrawn_;


    // Private Member Functions

        //- The patch index, or an error listing the patches
        label readPatch(const dictionary& dict) const;

        //- Gather the triangles of every processor, sorted
        void collectTriangles();

        //- numberRate or massFlowRate, checked >= 0 and finite
        void readRate(const dictionary& dict);

        //- The distribution, its sizes checked against the duct
        void readSizes(const dictionary& dict);

        //- Re-seed the generator for one draw
        void reseed(const label step, const label k, const label attempt)
            const;

        //- A point on the patch and its triangle's normal
        point drawOnPatch(vector& normal) const;

        //- The integral of the rate from start to t (clipped to end)
        scalar amountTo(const scalar t) const;

        //- The diameters of the particles due by time t, drawn in step
        //  'step'
        scalarList drawDiameters(const label step, const scalar t);

        //- The particles of this cloud near the patch: positions, radii
        void nearPatch
        (
            const Cloud<emParticle>& cloud,
            DynamicList<point>& x,
            DynamicList<scalar>& R
        ) const;


public:

    TypeName("patch");

    patchInjector
    (
        const word& name,
        const fvMesh& mesh,
        const volVectorField& U,
        const dictionary& dict
    );


    // Member Functions

        virtual label nInjected() const
        {
            return nInjected_;
        }

        virtual label nRefused() const
        {
            return nRefused_;
        }

        virtual label inject
        (
            Cloud<emParticle>& cloud,
            const label firstId,
            const label step,
            const scalar t0,
            const scalar t1
        );

        virtual dictionary state() const;

        virtual void readState(const dictionary& dict);

        virtual void describe(Ostream& os) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
