/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::convexCells

Description
    The cells of a mesh on which lazy tracking may skip OpenFOAM's tracking
    (doc/numerics.md Sec. 10): those whose faces are planar and which are
    convex, decided once per mesh (every point of the cell within
    'tolerance' of, or behind, the plane of each of its faces; the kernel
    convexCell.H), and the in-cell test of a point against the planes of
    its cell's faces, at least 'margin' behind each, margin > tolerance.

    Both lengths are relative to the size of the coordinates, the largest
    |x| of the mesh's bounding box (round-off in positions and in the
    barycentric coordinates scales with it, not with the cell): tolerance
    1e-10, margin 1e-9 of it. One byte per cell; the face centres and
    area vectors are the mesh's own.

    An axis-aligned box cell (six faces whose outward area vectors point
    along -x, +x, -y, +y, -z, +z, the other components within 1e-12 of
    the face's area) keeps its six face-plane coordinates (48 B per cell,
    for every cell once the mesh has one): its test is six subtractions on
    one cache line instead of a walk over the cell's faces through the
    mesh's face lists (about 280 instructions and six scattered reads per
    call on the rve mesh). The plane of such a face departs from the
    axis-aligned one by at most 1e-12 of the cell's size, far inside the
    margin.

    A box cell also keeps its six faces in the planes' order (24 B per
    cell). tetHolding() finds the tet of OpenFOAM's decomposition that
    holds a point of a planar convex cell without tracking to it
    (doc/numerics.md Sec. 10): in a box cell from that table, in another
    from the faces' planes.

SourceFiles
    convexCells.C

\*---------------------------------------------------------------------------*/

#ifndef convexCells_H
#define convexCells_H

#include "polyMesh.H"
#include <vector>

namespace Foam
{

class convexCells
{
    // Private Data

        const polyMesh& mesh_;

        //- The mesh's cells (faces of each)
        const cellList& cells_;

        //- 1: planar faces and convex, the in-cell test is exact; 2: an
        //  axis-aligned box as well
        std::vector<unsigned char> convex_;

        //- Per cell (when any cell is a box): the planes of its faces
        //  along -x, -y, -z, then +x, +y, +z (box cells only)
        std::vector<double> boxes_;

        //- Per cell (when any cell is a box): its faces in the order of
        //  the planes (box cells only)
        std::vector<label> boxFaces_;

        //- Lengths of the decision and of the in-cell test [m]
        scalar tolerance_;
        scalar margin_;

        label nConvex_;

        label nBoxes_;


    // Private Member Functions

        //- The face of box cell celli by which the ray from its centre
        //  through x leaves it
        label boxFace(const label celli, const vector& x) const;

        //- The same for any planar convex cell, from its faces' planes
        label exitFace(const label celli, const vector& x) const;

        //- prefetchTest() of a planar convex cell that is not a box
        void prefetchFaces(const int stage, const label celli) const;

        //- The face planes of celli if it is an axis-aligned box, and
        //  the faces in their order
        bool boxPlanes
        (
            const label celli,
            double planes[6],
            label boxFaces[6]
        ) const;


public:

    //- Relative tolerance and margin (to the largest |x| of the mesh)
    static constexpr scalar relativeTolerance = 1e-10;
    static constexpr scalar relativeMargin = 1e-9;

    //- Decide every cell of the mesh
    explicit convexCells(const polyMesh& mesh);


    // Static Member Functions

        //- The size of the mesh's coordinates, the largest |x| of its
        //  bounding box [m]: the lengths above are relative to it
        static scalar coordinateSize(const polyMesh& mesh);

        //- Are celli's faces planar and is it convex: every point of the
        //  cell within tolerance of, or behind, the plane of each of its
        //  faces?
        static bool planarAndConvex
        (
            const polyMesh& mesh,
            const label celli,
            const scalar tolerance
        );


    // Member Functions

        //- Is celli planar and convex?
        bool convex(const label celli) const
        {
            return convex_[celli];
        }

        //- Number of such cells on this processor
        label nConvex() const
        {
            return nConvex_;
        }

        //- Number of those that are axis-aligned boxes
        label nBoxes() const
        {
            return nBoxes_;
        }

        scalar margin() const
        {
            return margin_;
        }

        //- How far x lies behind the nearest face plane of celli, less
        //  the margin, when celli is planar and convex and x at least the
        //  margin behind every face plane (> 0: x lies in celli, and
        //  tracking to it from inside celli meets no face); else -1
        scalar clearance(const label celli, const vector& x) const;

        //- For an axis-aligned box cell: how far x lies behind the nearer
        //  of its two face planes normal to each axis, less the margin
        //  (all three > 0: x lies in celli, as clearance() > 0 decides);
        //  false (c not set) for any other cell
        bool boxClearances
        (
            const label celli,
            const vector& x,
            scalar c[3]
        ) const
        {
            if (convex_[celli] != 2)
            {
                return false;
            }
            const double* b = boxes_.data() + 6*celli;
            for (direction d = 0; d < 3; ++d)
            {
                c[d] = min(x[d] - b[d], b[3 + d] - x[d]) - margin_;
            }
            return true;
        }

        //- For a planar convex cell: the tet of OpenFOAM's decomposition
        //  (tetIndices: the face, the triangle of the face's fan about its
        //  base point) that holds x, a point inside the cell. The face is
        //  the one the ray from the cell centre through x leaves by (in a
        //  box cell from its planes, else from its faces' planes), the
        //  triangle the one that ray passes. Near the boundary of two tets
        //  either may be chosen (tracking from inside the one to x then
        //  crosses into the other); false (nothing set) for any other cell
        bool tetHolding
        (
            const label celli,
            const vector& x,
            label& facei,
            label& tetPti
        ) const;

        //- Stages of prefetchTest() and of prefetchTet()
        static constexpr int nTestStages = 3;
        static constexpr int nTetStages = 6;

        //- Ask the memory, in stages a few particles apart, for what the
        //  in-cell test of celli reads (a move test ahead: the list is in
        //  cell order, but the cells that a step tests are sparse, each a
        //  cache miss): a box cell's planes at stage 1; another planar
        //  convex cell's face list (0), its labels (1), and each face's
        //  centre, area vector and owner (2)
        void prefetchTest(const int stage, const label celli) const
        {
            // Inline: called for every particle of a step
            const unsigned char kind = convex_[celli];
            if (kind == 2 && stage == 1)
            {
                const double* b = boxes_.data() + 6*celli;
                __builtin_prefetch(b);
                __builtin_prefetch(b + 5);
            }
            else if (kind == 1)
            {
                prefetchFaces(stage, celli);
            }
        }

        //- Ask the memory, in stages a few particles apart, for what
        //  tetHolding(celli, x) and the track from that tet across its face
        //  read. A box cell: 2 its planes, faces and centre; a planar
        //  convex one: 0 its face list and centre, 1 the labels, 2 each
        //  face's centre, area vector and owner. Then for both: 3 the
        //  face's point list, base point and cells, 4 its point labels, 5
        //  its points and the centre of the cell behind it. Each stage
        //  reads what the one before asked for; nothing for another cell
        void prefetchTet
        (
            const int stage,
            const label celli,
            const vector& x
        ) const;

        //- Is x at least margin behind every face of celli, celli planar
        //  and convex?
        bool contains(const label celli, const vector& x) const
        {
            return clearance(celli, x) > 0;
        }
};

} // End namespace Foam

#endif

// ************************************************************************* //
