/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Is a point inside a convex cell with planar faces? The test behind lazy
    tracking (doc/numerics.md Sec. 10): a cell whose faces are planar and
    which is convex is the intersection of the half-spaces behind its
    face planes, so a point x is inside it when, for every face f with
    centre c_f and outward area vector S_f,

        (x - c_f) . S_f < -margin |S_f|                           (1)

    i.e. x lies at least 'margin' (a length) behind every face plane. Such
    a cell is also the union of the tets OpenFOAM's tracking decomposes it
    into (each face triangle lies in its face's plane), so a point that
    passes (1) is reached by tracking without meeting any face of the cell.

    - behindPlane(): test (1) for one face;
    - planeDistance(): the signed distance of a point from a face's plane
      (> 0 in front, outside);
    - the decision whether a cell is planar and convex, once per mesh:
      every point of every face of the cell within 'tolerance' of the
      plane of each face, or behind it (planeDistance(p, c_f, S_f) <=
      tolerance for all cell points p and faces f: this bounds both the
      warp of each face, whose own points lie on both sides of its mean
      plane, and a concave cell, whose points lie in front of a face).
      The test (1) is exact for such a cell when margin > tolerance.

Usage
    \verbatim
    bool inside = true;
    for (each face f of the cell)
    {
        inside = inside && emp::behindPlane(x, c[f], S[f], margin);
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef emp_convexCell_H
#define emp_convexCell_H

#include <Eigen/Dense>
#include <cmath>

namespace emp
{

//- Signed distance of x from the plane through c with (outward) area
//  vector S: positive in front of the plane
inline double planeDistance
(
    const Eigen::Vector3d& x,
    const Eigen::Vector3d& c,
    const Eigen::Vector3d& S
)
{
    return (x - c).dot(S)/S.norm();
}


//- Test (1) from d = (x - c) . S, |S|^2 and margin^2 (no division, no
//  root): d < -margin |S|
inline bool behindPlane(const double d, const double magSqrS, const double m2)
{
    // d < 0 first: a point in front is rejected at once
    return d < 0 && d*d > m2*magSqrS;
}


inline bool behindPlane
(
    const Eigen::Vector3d& x,
    const Eigen::Vector3d& c,
    const Eigen::Vector3d& S,
    const double margin
)
{
    return behindPlane((x - c).dot(S), S.squaredNorm(), margin*margin);
}

} // End namespace emp

#endif

// ************************************************************************* //
