/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    The overlap test of spheres added one at a time (an injector's new
    particles against those near its patch and those it placed before):
    a hash of cubic cells of side h, each sphere kept in the cell of its
    centre. With h at least the largest contact distance R_i + R_j of the
    spheres it will hold and be asked about, a sphere that overlaps lies
    in the same or one of the 26 neighbouring cells: a query costs the
    spheres of 27 cells, not all of them (the direct sum over n spheres
    cost an injection of n particles O(n^2): 250,000 instructions a
    particle at 5000 a step, benchmarks/injection).

    Touching (|x_i - x_j| = R_i + R_j) is not an overlap, as
    initialOverlaps.H.

Usage
    \verbatim
    emp::OverlapGrid grid(2*Rmax);
    grid.insert({x, y, z}, R);
    if (grid.clear({x1, y1, z1}, R1)) { ... }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef emp_overlapGrid_H
#define emp_overlapGrid_H

#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace emp
{

/*---------------------------------------------------------------------------*\
                          Class OverlapGrid Declaration
\*---------------------------------------------------------------------------*/

class OverlapGrid
{
public:

    typedef std::array<double, 3> Point;

private:

    struct Sphere
    {
        Point x;
        double R;
    };

    double invH_;

    std::unordered_map<std::uint64_t, std::vector<Sphere>> cells_;

    std::int64_t index(const double x) const
    {
        return std::int64_t(std::floor(x*invH_));
    }

    //- The key of cell (i, j, k): 21 bits each (wrapping beyond 2^20
    //  cells a side only merges far cells: still correct, slower)
    static std::uint64_t key
    (
        const std::int64_t i,
        const std::int64_t j,
        const std::int64_t k
    )
    {
        const std::uint64_t m = (std::uint64_t(1) << 21) - 1;
        return
            (std::uint64_t(i) & m)
          | ((std::uint64_t(j) & m) << 21)
          | ((std::uint64_t(k) & m) << 42);
    }


public:

    //- Cells of side h > 0: at least the largest R_i + R_j
    explicit OverlapGrid(const double h)
    :
        invH_(1/h)
    {}

    void insert(const Point& x, const double R)
    {
        cells_[key(index(x[0]), index(x[1]), index(x[2]))].push_back({x, R});
    }

    //- Does a sphere at x of radius R overlap none of those inserted?
    bool clear(const Point& x, const double R) const
    {
        const std::int64_t i = index(x[0]), j = index(x[1]), k = index(x[2]);
        for (std::int64_t a = i - 1; a <= i + 1; ++a)
        {
            for (std::int64_t b = j - 1; b <= j + 1; ++b)
            {
                for (std::int64_t c = k - 1; c <= k + 1; ++c)
                {
                    const auto cell = cells_.find(key(a, b, c));
                    if (cell == cells_.end())
                    {
                        continue;
                    }
                    for (const Sphere& s : cell->second)
                    {
                        const double dx = x[0] - s.x[0];
                        const double dy = x[1] - s.x[1];
                        const double dz = x[2] - s.x[2];
                        const double d = R + s.R;
                        if (dx*dx + dy*dy + dz*dz < d*d)
                        {
                            return false;
                        }
                    }
                }
            }
        }
        return true;
    }
};


} // End namespace emp

#endif

// ************************************************************************* //
