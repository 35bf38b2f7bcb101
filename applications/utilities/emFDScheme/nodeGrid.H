/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    The finite-difference node grid of the paper's Sec. 7: the box
    [0, L1] x [0, L2] x [0, L3] cut into n1 x n2 x n3 equal cells, with
    (n1 + 1)(n2 + 1)(n3 + 1) nodes x = (i h1, j h2, k h3), numbered
    i + (n1 + 1)(j + (n2 + 1) k). Nodes on a face are boundary nodes (fixed
    velocity); the others are the interior nodes, the unknowns. Each node
    stands for the volume h1 h2 h3 (Eq. 6.6).

    Particle-fluid coupling, footnote 8 and Eq. (6.6): the nodes a particle
    acts on are the interior nodes strictly inside it, |x - r| < R, or,
    when there is none, the interior node nearest its centre. Boundary
    nodes are excluded: their velocity is given, so a force on them would
    be lost, and the exchange of momentum would not balance.

\*---------------------------------------------------------------------------*/

#ifndef emp_fd_nodeGrid_H
#define emp_fd_nodeGrid_H

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace emp
{
namespace fd
{

/*---------------------------------------------------------------------------*\
                          Class NodeGrid Declaration
\*---------------------------------------------------------------------------*/

class NodeGrid
{
    //- Nodes per direction, cells + 1
    std::array<int, 3> n_;

    //- Node spacing
    Eigen::Vector3d h_;

    //- The interior nodes, in index order
    std::vector<int> interior_;

    //- Index clipped to the interior, [1, n - 2]
    int clipInterior(const int i, const int dir) const
    {
        return std::min(std::max(i, 1), n_[dir] - 2);
    }

public:

    //- Box lengths and cells per direction (each >= 2)
    NodeGrid(const Eigen::Vector3d& length, const std::array<int, 3>& cells)
    :
        n_{{cells[0] + 1, cells[1] + 1, cells[2] + 1}},
        h_
        (
            length[0]/cells[0],
            length[1]/cells[1],
            length[2]/cells[2]
        )
    {
        for (int k = 1; k < n_[2] - 1; ++k)
        {
            for (int j = 1; j < n_[1] - 1; ++j)
            {
                for (int i = 1; i < n_[0] - 1; ++i)
                {
                    interior_.push_back(index(i, j, k));
                }
            }
        }
    }

    int nNodes() const
    {
        return n_[0]*n_[1]*n_[2];
    }

    //- Nodes in direction dir
    int nodes(const int dir) const
    {
        return n_[dir];
    }

    int index(const int i, const int j, const int k) const
    {
        return i + n_[0]*(j + n_[1]*k);
    }

    //- Index offset to the next node in direction dir
    int stride(const int dir) const
    {
        return dir == 0 ? 1 : dir == 1 ? n_[0] : n_[0]*n_[1];
    }

    const Eigen::Vector3d& spacing() const
    {
        return h_;
    }

    double nodeVolume() const
    {
        return h_.prod();
    }

    const std::vector<int>& interior() const
    {
        return interior_;
    }

    //- Position of node number n
    Eigen::Vector3d position(const int n) const
    {
        const int i = n % n_[0];
        const int j = (n/n_[0]) % n_[1];
        const int k = n/(n_[0]*n_[1]);
        return Eigen::Vector3d(i*h_[0], j*h_[1], k*h_[2]);
    }

    //- The interior nodes strictly inside the sphere (centre, R), or the
    //  interior node nearest the centre if there is none (Description)
    void particleNodes
    (
        const Eigen::Vector3d& centre,
        const double R,
        std::vector<int>& nodes
    ) const
    {
        nodes.clear();
        std::array<int, 3> lo, hi;
        for (int dir = 0; dir < 3; ++dir)
        {
            lo[dir] = clipInterior
            (
                static_cast<int>(std::ceil((centre[dir] - R)/h_[dir])), dir
            );
            hi[dir] = clipInterior
            (
                static_cast<int>(std::floor((centre[dir] + R)/h_[dir])), dir
            );
        }
        const double R2 = R*R;
        for (int k = lo[2]; k <= hi[2]; ++k)
        {
            for (int j = lo[1]; j <= hi[1]; ++j)
            {
                for (int i = lo[0]; i <= hi[0]; ++i)
                {
                    const int n = index(i, j, k);
                    if ((position(n) - centre).squaredNorm() < R2)
                    {
                        nodes.push_back(n);
                    }
                }
            }
        }
        if (nodes.empty())
        {
            nodes.push_back(nearestInteriorNode(centre));
        }
    }

    //- The interior node nearest x
    int nearestInteriorNode(const Eigen::Vector3d& x) const
    {
        std::array<int, 3> c;
        for (int dir = 0; dir < 3; ++dir)
        {
            c[dir] = clipInterior
            (
                static_cast<int>(std::lround(x[dir]/h_[dir])), dir
            );
        }
        return index(c[0], c[1], c[2]);
    }
};

} // End namespace fd
} // End namespace emp

#endif

// ************************************************************************* //
