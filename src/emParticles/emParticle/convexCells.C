/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "convexCells.H"
#include "convexCell.H"
#include "eigenVector.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::scalar Foam::convexCells::coordinateSize(const polyMesh& mesh)
{
    const boundBox& bb = mesh.bounds();
    return max(mag(bb.min()), mag(bb.max()));
}


bool Foam::convexCells::planarAndConvex
(
    const polyMesh& mesh,
    const label celli,
    const scalar tolerance
)
{
    const pointField& points = mesh.points();
    const faceList& faces = mesh.faces();
    const vectorField& Cf = mesh.faceCentres();
    const vectorField& Sf = mesh.faceAreas();
    const labelList& owner = mesh.faceOwner();
    const cell& c = mesh.cells()[celli];

    const labelList cellPoints(c.labels(faces));
    for (const label facei : c)
    {
        const Eigen::Vector3d centre(toEigen(Cf[facei]));
        const Eigen::Vector3d S
        (
            toEigen(owner[facei] == celli ? Sf[facei] : -Sf[facei])
        );
        for (const label pointi : cellPoints)
        {
            if
            (
                emp::planeDistance(toEigen(points[pointi]), centre, S)
              > tolerance
            )
            {
                return false;
            }
        }
    }
    return true;
}


Foam::convexCells::convexCells(const polyMesh& mesh)
:
    mesh_(mesh),
    cells_(mesh.cells()),
    convex_(std::size_t(mesh.nCells()), 0),
    tolerance_(0),
    margin_(0),
    nConvex_(0),
    nBoxes_(0)
{
    const scalar size = coordinateSize(mesh);
    tolerance_ = relativeTolerance*size;
    margin_ = relativeMargin*size;
    forAll(cells_, celli)
    {
        const bool convex = planarAndConvex(mesh, celli, tolerance_);
        convex_[celli] = convex;
        nConvex_ += convex;
    }

    // The axis-aligned boxes among them, their planes in one flat list
    double planes[6];
    label faces[6];
    forAll(cells_, celli)
    {
        if (convex_[celli] && boxPlanes(celli, planes, faces))
        {
            if (boxes_.empty())
            {
                boxes_.resize(6*std::size_t(cells_.size()), 0);
                boxFaces_.resize(6*std::size_t(cells_.size()), -1);
            }
            std::copy(planes, planes + 6, boxes_.begin() + 6*celli);
            std::copy(faces, faces + 6, boxFaces_.begin() + 6*celli);
            convex_[celli] = 2;
            ++nBoxes_;
        }
    }
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

bool Foam::convexCells::boxPlanes
(
    const label celli,
    double planes[6],
    label boxFaces[6]
) const
{
    const labelList& faces = cells_[celli];
    if (faces.size() != 6)
    {
        return false;
    }
    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();
    const labelList& owner = mesh_.faceOwner();
    // Each of the six outward directions exactly once
    bool seen[6] = {false, false, false, false, false, false};
    for (const label facei : faces)
    {
        const vector S(owner[facei] == celli ? Sf[facei] : -Sf[facei]);
        const scalar area = mag(S);
        direction along = 0;
        for (direction d = 1; d < 3; ++d)
        {
            along = mag(S[d]) > mag(S[along]) ? d : along;
        }
        for (direction d = 0; d < 3; ++d)
        {
            if (d != along && !(mag(S[d]) <= 1e-12*area))
            {
                return false;
            }
        }
        const label k = along + (S[along] > 0 ? 3 : 0);
        if (seen[k])
        {
            return false;
        }
        seen[k] = true;
        planes[k] = Cf[facei][along];
        boxFaces[k] = facei;
    }
    return true;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::convexCells::clearance
(
    const label celli,
    const vector& x
) const
{
    if (!convex_[celli])
    {
        return -1;
    }
    scalar axes[3];
    if (boxClearances(celli, x, axes))
    {
        // The nearest of the six planes, at least margin behind each (the
        // margin's subtraction is monotonic: the smallest per axis is the
        // nearest plane's, less the margin)
        const scalar nearest = min(axes[0], min(axes[1], axes[2]));
        return nearest > 0 ? nearest : -1;
    }
    const vector* Cf = mesh_.faceCentres().cdata();
    const vector* Sf = mesh_.faceAreas().cdata();
    const label* owner = mesh_.faceOwner().cdata();
    const scalar m2 = margin_*margin_;
    scalar nearest2 = GREAT;
    for (const label facei : cells_[celli])
    {
        // d = (x - c_f) . S_f, outward: the neighbour's normal is -S_f
        const vector& c = Cf[facei];
        const vector& S = Sf[facei];
        scalar d =
            (x.x() - c.x())*S.x() + (x.y() - c.y())*S.y()
          + (x.z() - c.z())*S.z();
        d = owner[facei] == celli ? d : -d;
        const scalar S2 = magSqr(S);
        if (!emp::behindPlane(d, S2, m2))
        {
            return -1;
        }
        nearest2 = min(nearest2, d*d/S2);
    }
    return sqrt(nearest2) - margin_;
}


Foam::label Foam::convexCells::boxFace
(
    const label celli,
    const vector& x
) const
{
    // The ray from the centre C leaves the box by the axis along which x
    // is farthest from C relative to the width there
    const double* b = boxes_.data() + 6*celli;
    const point& C = mesh_.cellCentres()[celli];
    label k = 0;
    scalar farthest = -1;
    for (direction d = 0; d < 3; ++d)
    {
        const scalar s = (x[d] - C[d])/(b[3 + d] - b[d]);
        if (mag(s) > farthest)
        {
            farthest = mag(s);
            k = d + (s > 0 ? 3 : 0);
        }
    }
    return boxFaces_[6*celli + k];
}


void Foam::convexCells::prefetchFaces
(
    const int stage,
    const label celli
) const
{
    const labelList& faces = cells_[celli];
    if (stage == 0)
    {
        __builtin_prefetch(&faces);
    }
    else if (stage == 1)
    {
        __builtin_prefetch(faces.cdata());
    }
    else
    {
        const vector* Cf = mesh_.faceCentres().cdata();
        const vector* Sf = mesh_.faceAreas().cdata();
        const label* owner = mesh_.faceOwner().cdata();
        for (const label facei : faces)
        {
            __builtin_prefetch(Cf + facei);
            __builtin_prefetch(Sf + facei);
            __builtin_prefetch(owner + facei);
        }
    }
}


void Foam::convexCells::prefetchTet
(
    const int stage,
    const label celli,
    const vector& x
) const
{
    const unsigned char kind = convex_[celli];
    if (kind == 0 || (kind == 2 && stage < 2))
    {
        return;
    }
    if (stage < 3)
    {
        if (kind == 2)
        {
            const double* b = boxes_.data() + 6*celli;
            __builtin_prefetch(b);
            __builtin_prefetch(b + 5);
            __builtin_prefetch(boxFaces_.data() + 6*celli);
            __builtin_prefetch(boxFaces_.data() + 6*celli + 5);
            __builtin_prefetch(mesh_.cellCentres().cdata() + celli);
        }
        else
        {
            if (stage == 0)
            {
                __builtin_prefetch(mesh_.cellCentres().cdata() + celli);
            }
            prefetchFaces(stage, celli);
        }
        return;
    }
    const label facei = kind == 2 ? boxFace(celli, x) : exitFace(celli, x);
    const face& f = mesh_.faces()[facei];
    if (stage == 3)
    {
        __builtin_prefetch(&f);
        __builtin_prefetch(mesh_.tetBasePtIs().cdata() + facei);
        __builtin_prefetch(mesh_.faceOwner().cdata() + facei);
        if (facei < mesh_.nInternalFaces())
        {
            __builtin_prefetch(mesh_.faceNeighbour().cdata() + facei);
        }
    }
    else if (stage == 4)
    {
        __builtin_prefetch(f.cdata());
    }
    else
    {
        const pointField& points = mesh_.points();
        for (const label pointi : f)
        {
            __builtin_prefetch(points.cdata() + pointi);
        }
        if (facei < mesh_.nInternalFaces())
        {
            const label owner = mesh_.faceOwner()[facei];
            const label other =
                owner == celli ? mesh_.faceNeighbour()[facei] : owner;
            __builtin_prefetch(mesh_.cellCentres().cdata() + other);
        }
    }
}


Foam::label Foam::convexCells::exitFace
(
    const label celli,
    const vector& x
) const
{
    // The face whose plane the ray C + s (x - C), s > 0, meets first: of
    // the faces it approaches ((x - C) . S > 0, S outward), the least
    // s = (c_f - C) . S/((x - C) . S)
    const point& C = mesh_.cellCentres()[celli];
    const vector dx(x - C);
    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();
    const labelList& owner = mesh_.faceOwner();
    label first = -1;
    scalar least = GREAT;
    for (const label facei : cells_[celli])
    {
        const vector S(owner[facei] == celli ? Sf[facei] : -Sf[facei]);
        const scalar approach = dx & S;
        if (approach > 0)
        {
            const scalar s = ((Cf[facei] - C) & S)/approach;
            if (s < least)
            {
                least = s;
                first = facei;
            }
        }
    }
    // x at C: any face's cone holds it
    return first >= 0 ? first : cells_[celli][0];
}


bool Foam::convexCells::tetHolding
(
    const label celli,
    const vector& x,
    label& facei,
    label& tetPti
) const
{
    if (!convex_[celli])
    {
        return false;
    }

    facei = convex_[celli] == 2 ? boxFace(celli, x) : exitFace(celli, x);
    const point& C = mesh_.cellCentres()[celli];
    const vector dx(x - C);

    // The triangle: OpenFOAM's t-th (t = 1 .. n - 2) spans the face's
    // points base, base + t, base + t + 1; the planes through C, the base
    // point and each fan point divide the face's cone in turn, so the
    // first t with x on the side of point base + t of the plane through
    // base + t + 1 is x's
    const face& f = mesh_.faces()[facei];
    const pointField& points = mesh_.points();
    const label n = f.size();
    const label base = max(mesh_.tetBasePtIs()[facei], 0);
    const vector db(points[f[base]] - C);
    tetPti = n - 2;
    for (label t = 1; t < n - 2; ++t)
    {
        const vector normal(db ^ (points[f[(base + t + 1) % n]] - C));
        const scalar side = (points[f[(base + t) % n]] - C) & normal;
        if (side*(dx & normal) >= 0)
        {
            tetPti = t;
            break;
        }
    }
    return true;
}


// ************************************************************************* //
