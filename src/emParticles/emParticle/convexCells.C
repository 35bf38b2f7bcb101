/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "convexCells.H"
#include "convexCell.H"
#include "eigenVector.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::convexCells::convexCells(const polyMesh& mesh)
:
    mesh_(mesh),
    cells_(mesh.cells()),
    convex_(std::size_t(mesh.nCells()), 0),
    tolerance_(0),
    margin_(0),
    nConvex_(0)
{
    const boundBox& bb = mesh.bounds();
    const scalar size = max(mag(bb.min()), mag(bb.max()));
    tolerance_ = relativeTolerance*size;
    margin_ = relativeMargin*size;

    const pointField& points = mesh.points();
    const faceList& faces = mesh.faces();
    const cellList& cells = mesh.cells();
    const vectorField& Cf = mesh.faceCentres();
    const vectorField& Sf = mesh.faceAreas();
    const labelList& owner = mesh.faceOwner();

    forAll(cells, celli)
    {
        const labelList cellPoints(cells[celli].labels(faces));
        bool convex = true;
        for (const label facei : cells[celli])
        {
            const Eigen::Vector3d c(toEigen(Cf[facei]));
            const Eigen::Vector3d S
            (
                toEigen(owner[facei] == celli ? Sf[facei] : -Sf[facei])
            );
            for (const label pointi : cellPoints)
            {
                if
                (
                    emp::planeDistance(toEigen(points[pointi]), c, S)
                  > tolerance_
                )
                {
                    convex = false;
                    break;
                }
            }
            if (!convex)
            {
                break;
            }
        }
        convex_[celli] = convex;
        nConvex_ += convex;
    }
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
