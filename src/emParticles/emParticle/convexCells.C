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
    forAll(cells_, celli)
    {
        if (convex_[celli] && boxPlanes(celli, planes))
        {
            if (boxes_.empty())
            {
                boxes_.resize(6*std::size_t(cells_.size()), 0);
            }
            std::copy(planes, planes + 6, boxes_.begin() + 6*celli);
            convex_[celli] = 2;
            ++nBoxes_;
        }
    }
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

bool Foam::convexCells::boxPlanes(const label celli, double planes[6]) const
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


// ************************************************************************* //
