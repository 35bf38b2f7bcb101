/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::particleCellSearch

Description
    The cells "inside" a particle (doc/physics.md Sec. 4.4): those whose
    centres lie within its radius, found by a breadth-first walk over cell
    neighbours from the cell containing its centre; when no centre lies
    inside (a particle smaller than the grid), the containing cell alone.
    Used for the fluid velocity seen by drag, Eq. (6.5), and for spreading
    reverse drag, Eq. (6.6).

    The walk crosses cyclic patches without rotation (OpenFOAM's `cyclic`,
    faces matched one to one): behind such a face the particle's centre is
    seen shifted by the patch's separation (the face centre on the far side
    minus the one on this side), and the cells there are tested against
    that image of the sphere. Processor patches (also processorCyclic ones
    without rotation) are not crossed; the walk reports, when asked, each
    neighbour processor whose cell behind a face lies inside the sphere,
    with the sphere's centre as that processor sees it; the particle's
    owner sends it there (processorParticleCells.H). Other patches
    (walls, `reinsert` planes, rotational cyclics, AMI) end the walk:
    the fluid sees them as boundaries.

    One object per mesh (a MeshObject: particleCellSearch::New(mesh)); it
    flags once the cells that have a face on a patch the walk crosses, so a
    walk that meets none of them costs what it did before cyclics were
    crossed.

    No walk where none can find a centre: a sphere centred in a planar
    convex cell (convexCells.H) lies behind each of the cell's face
    planes, so it reaches no centre across a face (the neighbour's, or
    across a cyclic or processor face the one behind it as the walk sees
    it) while R is below that centre's distance from the face's plane,
    less the convexity tolerance. Below the smallest over the cell's faces
    (the cell's reach, computed when a particle first needs it and kept:
    8 bytes per cell of the mesh) the walk's first ring finds nothing, so
    the result is {celli}, as the walk would give. In a uniform box mesh
    of width h the reach is h/2, against the h/4 of the test by volume
    (smallerThanCell) that needs no geometry. With the debug switch
    (DebugSwitches { particleCellSearch 1; }) such a sphere is walked
    too, and a walk that finds another cell stops the run.

SourceFiles
    particleCells.C

\*---------------------------------------------------------------------------*/

#ifndef particleCells_H
#define particleCells_H

#include "fvMesh.H"
#include "MeshObject.H"
#include "DynamicList.H"
#include "volFields.H"
#include "bitSet.H"
#include "labelPairHashes.H"

namespace Foam
{

//- A particle much smaller than its cell (R < V^(1/3)/4) reaches no
//  neighbour's centre: each lies at least half a cell width beyond a face
//  of the cell (compared as 64 R^3 < V: no cube root per particle)
inline bool smallerThanCell(const scalar R, const scalar V)
{
    return 64*R*R*R < V;
}


class particleCellSearch
:
    public MeshObject<fvMesh, TopologicalMeshObject, particleCellSearch>
{
public:

    //- A neighbour processor holding a cell inside the sphere: its rank
    //  and the sphere's centre in its frame (shifted by a processorCyclic)
    struct processorReach
    {
        label proc;
        point x;
    };


private:

    //- Cells with a face on a patch the walk crosses or reports
    bitSet coupledCell_;

    //- The processor patches and the bounding boxes of the centres of
    //  the cells behind them (for findFromProcessorFaces)
    labelList procPatches_;
    List<boundBox> procBounds_;

    //- Two images of a sphere closer than this (squared) are the same
    scalar sameImage2_;

    //- Images of the sphere being walked: [0] the particle's own centre
    mutable DynamicList<point> images_;

    //- Breadth-first fronts: (cell, image)
    mutable DynamicList<labelPair> front_, next_;

    //- Cells tested in image 0 (stamp_[c] == walk_: no set to clear per
    //  walk), and (cell, image) tested in the others
    mutable labelList stamp_;
    mutable label walk_;
    mutable labelPairHashSet visitedImage_;

    //- Cells accepted, kept only once a second image exists (a cell must
    //  not be counted for two images)
    mutable labelHashSet accepted_;

    //- Where the walked sphere's cells start in the result list
    mutable label begin_;

    //- Per cell: its reach (a sphere of smaller radius centred in it
    //  reaches no other centre; 0: none known, the cell not planar and
    //  convex), -1 not computed yet; empty until a particle needs it
    mutable std::vector<double> reach_;

    //- The convexity decision's tolerance on this mesh [m]
    const scalar tolerance_;


    // Private Member Functions

        //- The index of image x, appended if new
        label image(const point& x, DynamicList<label>& cells) const;

        //- Test cell n in image i once; if its centre is inside, walk on
        //  from it and take it (once over all images)
        void visit
        (
            const label n,
            const label i,
            const scalar R2,
            DynamicList<label>& cells
        ) const;

        //- Cross the coupled faces of cell c (walked in image i)
        void crossCoupled
        (
            const label c,
            const label i,
            const scalar R2,
            DynamicList<label>& cells,
            DynamicList<processorReach>* reach
        ) const;

        //- Walk from front_ until no cell inside is left
        void walk
        (
            const scalar R2,
            DynamicList<label>& cells,
            DynamicList<processorReach>* reach
        ) const;

        //- Clear the images and visited sets; image 0 at x
        void reset(const point& x) const;

        //- The reach of celli, computed
        scalar cellReach(const label celli) const;

        //- The reach of celli (computed once)
        scalar reachOf(const label celli) const
        {
            if (reach_.empty())
            {
                reach_.assign(std::size_t(mesh().nCells()), -1);
            }
            if (reach_[celli] < 0)
            {
                reach_[celli] = cellReach(celli);
            }
            return reach_[celli];
        }


public:

    TypeName("particleCellSearch");


    //- Construct for a mesh (flags its coupled cells)
    explicit particleCellSearch(const fvMesh& mesh);


    // Member Functions

        //- Cells whose centres lie within R of x, walking from celli (which
        //  must contain x), across cyclic patches. With 'reach', the
        //  neighbour processors whose cells behind a processor face lie
        //  inside are listed in it (once per processor and image). The
        //  result is {celli} when no centre is inside and no processor is
        //  reached; empty when only other processors hold cells inside.
        void find
        (
            const point& x,
            const scalar R,
            const label celli,
            DynamicList<label>& cells,
            DynamicList<processorReach>* reach = nullptr
        ) const;

        //- The cells of this processor inside a sphere of another one,
        //  given by its images in this processor's frame: walked from the
        //  cells behind this processor's processor faces whose centres lie
        //  inside, across cyclics, not across processor patches. Appended
        //  to 'cells' (nothing when no centre is inside).
        void findFromProcessorFaces
        (
            const UList<point>& images,
            const scalar R,
            DynamicList<label>& cells
        ) const;
};


//- Cells whose centres lie within R of x, walking from celli (which must
//  contain x), across cyclic patches, not processor patches; {celli} when
//  there are none. Result in 'cells'.
void cellsInsideParticle
(
    const fvMesh& mesh,
    const point& x,
    const scalar R,
    const label celli,
    DynamicList<label>& cells
);

//- Volume-weighted mean of U over the cells inside the particle (this
//  processor's cells only: in parallel, particleFluidExchange adds the
//  other processors')
vector meanOverParticle
(
    const volVectorField& U,
    const point& x,
    const scalar R,
    const label celli,
    DynamicList<label>& work
);

} // End namespace Foam

#endif

// ************************************************************************* //
