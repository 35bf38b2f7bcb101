/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "wallFaces.H"
#include "eigenVector.H"
#include "gatherAll.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wallFaces::wallFaces
(
    const fvMesh& mesh,
    const labelList& patches,
    const scalar Rmax
)
{
    // Every processor's faces of the patches, as vertex lists, with their
    // patch and index in it
    DynamicList<pointField> vertices;
    DynamicList<label> patchOf, faceOf;
    const pointField& pts = mesh.points();
    forAll(patches, k)
    {
        const polyPatch& pp = mesh.boundaryMesh()[patches[k]];
        forAll(pp, facei)
        {
            vertices.append(pp[facei].points(pts));
            patchOf.append(k);
            faceOf.append(facei);
        }
    }
    label offset;
    const List<pointField> allVertices(allGather(vertices, offset));
    const labelList allPatch(allGather(patchOf, offset));
    const labelList allFace(allGather(faceOf, offset));
    labelList procOf(vertices.size(), Pstream::myProcNo());
    const labelList allProc(allGather(procOf, offset));

    // ... those within reach of this processor's mesh
    const scalar reach = 1.2*Rmax;
    boundBox mine(mesh.points(), false);
    mine.min() -= vector::uniform(reach);
    mine.max() += vector::uniform(reach);
    bins_.reset
    (
        new emp::WallFaceBins(toEigen(mine.min()), toEigen(mine.max()), reach)
    );
    forAll(allVertices, facei)
    {
        const boundBox fb(allVertices[facei], false);
        if (!fb.overlaps(mine))
        {
            continue;
        }
        std::vector<Eigen::Vector3d> f;
        for (const point& p : allVertices[facei])
        {
            f.push_back(toEigen(p));
        }
        const face labels(identity(allVertices[facei].size()));
        bins_->insert(int(faces_.size()), toEigen(fb.min()), toEigen(fb.max()));
        faces_.push_back(f);
        normal_.push_back(toEigen(labels.unitNormal(allVertices[facei])));
        patch_.push_back(allPatch[facei]);
        proc_.push_back(allProc[facei]);
        patchFace_.push_back(allFace[facei]);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::vector<emp::WallCandidate> Foam::wallFaces::near
(
    const Eigen::Vector3d& x
) const
{
    std::vector<emp::WallCandidate> candidates;
    for (const int f : bins_->faces(x))
    {
        candidates.push_back({emp::nearestPointOnFace(x, faces_[f]), f});
    }
    return candidates;
}


bool Foam::wallFaces::behind
(
    const Eigen::Vector3d& x,
    const std::vector<emp::WallCandidate>& near
) const
{
    if (near.empty())
    {
        return false;
    }
    double dMin = GREAT;
    for (const emp::WallCandidate& c : near)
    {
        dMin = min(dMin, (c.point - x).norm());
    }
    if (dMin == 0)
    {
        return true;
    }
    const double tol = 1e-9*dMin + 1e-15*x.norm();
    double facing = -GREAT;
    for (const emp::WallCandidate& c : near)
    {
        const Eigen::Vector3d r = c.point - x;
        if (r.norm() <= dMin + tol)
        {
            facing = max(facing, r.dot(normal_[c.face])/r.norm());
        }
    }
    return facing <= 0;
}


// ************************************************************************* //
