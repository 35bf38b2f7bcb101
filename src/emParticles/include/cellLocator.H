/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::cellLocator

Description
    The cell holding a point, for many points: polyMesh::findCell's octree
    search without its two costs that do not depend on the point. The mesh's
    own cell octree (polyMesh::cellTree) does not keep the cells' bounding
    boxes, so every box test of its build and of each search recomputes a
    cell's box from its points; and findCell then locates the point's tet,
    which a particle's constructor does again. This octree is the same
    (same bounds, depth, leaf size and duplicity, the same inside test on
    the cells' tets), so it finds the same cell, with the boxes computed
    once (48 bytes per cell).

    Measured on the rve mesh (80 x 40 x 40 cells): the box computations were
    29 % of emPlaceParticles' time at 10^6 particles (perf).

Usage
    \verbatim
    const cellLocator cells(mesh);
    const label celli = cells.find(x);      // -1: outside this mesh
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef cellLocator_H
#define cellLocator_H

#include "polyMesh.H"
#include "indexedOctree.H"
#include "treeDataCell.H"
#include "Random.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class cellLocator
{
    indexedOctree<treeDataCell> tree_;

    //- polyMesh::cellTree's bounds: the points' box, extended at random by
    //  1e-4 of its size (so that no face lies on an octant's plane)
    static treeBoundBox bounds(const polyMesh& mesh)
    {
        Random rndGen(261782);
        treeBoundBox bb(treeBoundBox(mesh.points()).extend(rndGen, 1e-4));
        bb.min() -= point(ROOTVSMALL, ROOTVSMALL, ROOTVSMALL);
        bb.max() += point(ROOTVSMALL, ROOTVSMALL, ROOTVSMALL);
        return bb;
    }

public:

    explicit cellLocator(const polyMesh& mesh)
    :
        tree_
        (
            treeDataCell(true, mesh, polyMesh::CELL_TETS),
            bounds(mesh),
            8,      // maxLevel
            10,     // leaf size
            5.0     // duplicity
        )
    {}

    //- The cell holding x (-1: none of this processor's cells)
    label find(const point& x) const
    {
        return tree_.findInside(x);
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
