/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Contact of a sphere (centre x, radius R) with a wall made of polygonal
    faces, the wall a partner of infinite mass and radius at rest
    (doc/physics.md Sec. 5.8):

    - nearestPointOnTriangle(), nearestPointOnFace(): the point p of a face
      nearest to x (a polygon as the fan of triangles around its vertex
      mean, as OpenFOAM's face::nearestPoint decomposes it);
    - wallSites(): the contacts of the sphere, one per contact plane. Each
      face within reach gives its nearest point p_k at distance d_k; the
      candidates with d_k < R are taken nearest first, and a candidate is
      dropped when its point lies on or beyond the contact plane of one
      already taken, (p_k - p_a) . n_a > -1e-6 R, n_a = (p_a - x)/d_a:
      two coplanar faces sharing an edge give one contact (the second
      face's nearest point lies on the shared edge, in the first's plane),
      so do the faces of a convex edge or corner (the same point), while
      the two faces of a concave edge (a floor and a side wall) give two;
    - the normal force at a site of overlap delta = R - d along n, each
      law's wall form: Hertz with R* = R (the plane's radius infinite),
      the spring-dashpot with m_eff = m (the wall's mass infinite), and the
      paper's overlap law Eq. (5.2) with the sphere's mirror image in the
      wall as its partner (d_ij = 2 d, R_j = R_i): the normalized overlap
      (d - R)/R and the area pi (R^2 - d^2) of the circle where the plane
      cuts the sphere (Eq. 10.5 with L_i = d), where the partner of
      infinite radius in Eq. (5.3) would give no force at all;
    - WallFaceBins: a uniform bin grid over a box, each bin listing the
      faces whose bounding box, grown by the reach, meets it, so that the
      faces within reach of a point are those of its bin (no cell needed).

Usage
    \verbatim
    emp::WallFaceBins bins(lo, hi, reach);
    for (int f = 0; f < nFaces; ++f) bins.insert(f, faceLo[f], faceHi[f]);
    std::vector<emp::WallCandidate> near;
    for (const int f : bins.faces(x))
    {
        near.push_back({emp::nearestPointOnFace(x, faces[f]), f});
    }
    const std::vector<emp::WallSite> sites = emp::wallSites(x, R, near);
    // each site: point, n (from x to the wall), d, overlap R - d, face
    \endverbatim

Reference
    C. Ericson, Real-Time Collision Detection, Morgan Kaufmann (2005),
    Sec. 5.1.5 (the nearest point of a triangle).

\*---------------------------------------------------------------------------*/

#ifndef emp_wallContact_H
#define emp_wallContact_H

#include "contactForce.H"
#include "springDashpotContact.H"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

namespace emp
{

//- The point of the triangle (a, b, c) nearest to p (Ericson 5.1.5)
inline Eigen::Vector3d nearestPointOnTriangle
(
    const Eigen::Vector3d& p,
    const Eigen::Vector3d& a,
    const Eigen::Vector3d& b,
    const Eigen::Vector3d& c
)
{
    const Eigen::Vector3d ab = b - a, ac = c - a;
    const Eigen::Vector3d ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0)
    {
        return a;
    }
    const Eigen::Vector3d bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3)
    {
        return b;
    }
    const double vc = d1*d4 - d3*d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0)
    {
        return a + (d1/(d1 - d3))*ab;
    }
    const Eigen::Vector3d cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6)
    {
        return c;
    }
    const double vb = d5*d2 - d1*d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0)
    {
        return a + (d2/(d2 - d6))*ac;
    }
    const double va = d3*d6 - d5*d4;
    if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    {
        return b + ((d4 - d3)/((d4 - d3) + (d5 - d6)))*(c - b);
    }
    const double denom = 1/(va + vb + vc);
    return a + (vb*denom)*ab + (vc*denom)*ac;
}


//- The point of the polygon 'vertices' nearest to p: the nearest over the
//  triangles (centre, v_k, v_k+1), centre the mean of the vertices; a
//  triangle is itself (one fan triangle per edge, all coplanar)
inline Eigen::Vector3d nearestPointOnFace
(
    const Eigen::Vector3d& p,
    const std::vector<Eigen::Vector3d>& vertices
)
{
    const std::size_t n = vertices.size();
    if (n == 3)
    {
        return nearestPointOnTriangle(p, vertices[0], vertices[1], vertices[2]);
    }
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& v : vertices)
    {
        centre += v;
    }
    centre /= double(n);
    Eigen::Vector3d best = centre;
    double bestSqr = (p - centre).squaredNorm();
    for (std::size_t k = 0; k < n; ++k)
    {
        const Eigen::Vector3d q = nearestPointOnTriangle
        (
            p, centre, vertices[k], vertices[(k + 1) % n]
        );
        const double dSqr = (p - q).squaredNorm();
        if (dSqr < bestSqr)
        {
            bestSqr = dSqr;
            best = q;
        }
    }
    return best;
}


//- A face's nearest point to the sphere's centre
struct WallCandidate
{
    Eigen::Vector3d point;
    int face;
};


//- One contact of the sphere with the wall
struct WallSite
{
    //- The contact point on the wall
    Eigen::Vector3d point;

    //- Unit normal from the centre to the contact point
    Eigen::Vector3d n;

    //- Distance from the centre to the point, and the overlap R - d > 0
    double d;
    double overlap;

    //- The face the point lies on
    int face;
};


//- The contacts of the sphere at x of radius R with the candidate faces'
//  nearest points, one per contact plane (see the description); a
//  candidate at d = 0 (the centre on the wall) gives no site
inline std::vector<WallSite> wallSites
(
    const Eigen::Vector3d& x,
    const double R,
    std::vector<WallCandidate> near
)
{
    std::vector<WallSite> sites;
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t k = 0; k < near.size(); ++k)
    {
        const double d = (near[k].point - x).norm();
        if (d < R && d > 0)
        {
            order.push_back({d, k});
        }
    }
    std::sort(order.begin(), order.end());
    const double tol = 1e-6*R;
    for (const auto& dk : order)
    {
        const WallCandidate& c = near[dk.second];
        bool shadowed = false;
        for (const WallSite& s : sites)
        {
            if ((c.point - s.point).dot(s.n) > -tol)
            {
                shadowed = true;
                break;
            }
        }
        if (!shadowed)
        {
            const double d = dk.first;
            sites.push_back
            ({
                c.point, Eigen::Vector3d((c.point - x)/d), d, R - d, c.face
            });
        }
    }
    return sites;
}


//- Hertz's force at a wall, Eq. (10.7) with R* = R (the plane's radius
//  infinite)
inline double hertzWallForce
(
    const WallSite& s,
    const double R,
    const HertzContactCoeffs& coeffs
)
{
    return hertzNormalForce(s.overlap, R, coeffs);
}


//- The overlap law at a wall, Eq. (5.2) with the sphere's mirror image
//  in the wall as its partner (d_ij = 2 d, R_j = R)
inline double overlapWallForce
(
    const WallSite& s,
    const double R,
    const OverlapContactCoeffs& coeffs
)
{
    return overlapContactForce(2*s.d, R, R, coeffs);
}


//- The spring-dashpot force at a wall at rest for the sphere's velocity v
//  and mass m (m_eff = m: the wall's mass infinite)
inline double springDashpotWallForce
(
    const WallSite& s,
    const Eigen::Vector3d& v,
    const double m,
    const SpringDashpotCoeffs& coeffs
)
{
    return springDashpotForce(s.overlap, v.dot(s.n), m, coeffs);
}


//- A uniform grid of bins over the box [lo, hi], each listing the faces
//  whose bounding box grown by 'reach' meets it: every face within reach
//  of a point of the box is listed in the point's bin (points outside the
//  box are taken to the nearest bin). Bins are at least 'reach' wide and
//  at most maxBins in all
class WallFaceBins
{
    Eigen::Vector3d lo_;
    Eigen::Vector3d width_;
    Eigen::Vector3i n_;
    double reach_;
    std::vector<std::vector<int>> bins_;

    Eigen::Vector3i binOf(const Eigen::Vector3d& x) const
    {
        Eigen::Vector3i b;
        for (int c = 0; c < 3; ++c)
        {
            const int k = int(std::floor((x[c] - lo_[c])/width_[c]));
            b[c] = std::min(std::max(k, 0), n_[c] - 1);
        }
        return b;
    }

    std::size_t index(const Eigen::Vector3i& b) const
    {
        return (std::size_t(b[2])*n_[1] + b[1])*n_[0] + b[0];
    }

public:

    WallFaceBins
    (
        const Eigen::Vector3d& lo,
        const Eigen::Vector3d& hi,
        const double reach,
        const double maxBins = 1e5
    )
    :
        lo_(lo),
        reach_(reach)
    {
        const Eigen::Vector3d span = (hi - lo).cwiseMax(reach);
        const double cell =
            std::max(reach, std::cbrt(span.prod()/maxBins));
        for (int c = 0; c < 3; ++c)
        {
            n_[c] = std::max(1, int(std::floor(span[c]/cell)));
            width_[c] = span[c]/n_[c];
        }
        bins_.resize(std::size_t(n_.prod()));
    }

    //- List face f, of bounding box [flo, fhi], in the bins within reach
    void insert
    (
        const int f,
        const Eigen::Vector3d& flo,
        const Eigen::Vector3d& fhi
    )
    {
        const Eigen::Vector3d grow = Eigen::Vector3d::Constant(reach_);
        const Eigen::Vector3i a = binOf(flo - grow);
        const Eigen::Vector3i b = binOf(fhi + grow);
        for (int k = a[2]; k <= b[2]; ++k)
        for (int j = a[1]; j <= b[1]; ++j)
        for (int i = a[0]; i <= b[0]; ++i)
        {
            bins_[index({i, j, k})].push_back(f);
        }
    }

    //- The faces that may lie within reach of x
    const std::vector<int>& faces(const Eigen::Vector3d& x) const
    {
        return bins_[index(binOf(x))];
    }

    double reach() const
    {
        return reach_;
    }
};

} // End namespace emp

#endif

// ************************************************************************* //
