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

        //- 1: planar faces and convex, the in-cell test is exact
        std::vector<unsigned char> convex_;

        //- Lengths of the decision and of the in-cell test [m]
        scalar tolerance_;
        scalar margin_;

        label nConvex_;


public:

    //- Relative tolerance and margin (to the largest |x| of the mesh)
    static constexpr scalar relativeTolerance = 1e-10;
    static constexpr scalar relativeMargin = 1e-9;

    //- Decide every cell of the mesh
    explicit convexCells(const polyMesh& mesh);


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

        scalar margin() const
        {
            return margin_;
        }

        //- How far x lies behind the nearest face plane of celli, less
        //  the margin, when celli is planar and convex and x at least the
        //  margin behind every face plane (> 0: x lies in celli, and
        //  tracking to it from inside celli meets no face); else -1
        scalar clearance(const label celli, const vector& x) const;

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
