/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "wallInteraction.H"
#include "eigenVector.H"
#include "gatherAll.H"
#include "checkedRead.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::wallInteraction::readLaws
(
    const fvMesh& mesh,
    const particlePatchInteraction& patches
)
{
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();
    DynamicList<label> wallPatches;
    forAll(pbm, patchi)
    {
        if (patches.contactDict(patchi))
        {
            wallPatches.append(patchi);
        }
    }
    wallPatches_.transfer(wallPatches);
    names_.setSize(wallPatches_.size());
    laws_.setSize(wallPatches_.size());
    friction_.setSize(wallPatches_.size());
    forAll(wallPatches_, k)
    {
        const dictionary& dict = *patches.contactDict(wallPatches_[k]);
        names_[k] = pbm[wallPatches_[k]].name();
        laws_.set(k, contactLaw::New(dict.subDict("law")));
        if (const dictionary* friction = dict.findDict("friction"))
        {
            const word model =
                friction->getOrDefault<word>("model", "stickSlip");
            if (model != "stickSlip")
            {
                FatalIOErrorInFunction(*friction)
                    << "Unknown wall friction model '" << model << "' in "
                    << friction->name() << ": at walls the valid model is"
                    << " stickSlip (the tangential spring is not available"
                    << " at walls yet)" << exit(FatalIOError);
            }
            friction_.set
            (
                k, pairLaw::New("friction", *friction, "pair law").ptr()
            );
        }
    }
}


void Foam::wallInteraction::gatherFaces
(
    const fvMesh& mesh,
    const scalar reach
)
{
    // Every processor's contact faces, as vertex lists, with their patch
    DynamicList<pointField> vertices;
    DynamicList<label> patchOf;
    forAll(wallPatches_, k)
    {
        const polyPatch& pp = mesh.boundaryMesh()[wallPatches_[k]];
        const pointField& pts = mesh.points();
        for (const face& f : pp)
        {
            vertices.append(f.points(pts));
            patchOf.append(k);
        }
    }
    label offset;
    const List<pointField> allVertices(allGather(vertices, offset));
    const labelList allPatch(allGather(patchOf, offset));

    // ... those within reach of this processor's mesh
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
        face labels(identity(allVertices[facei].size()));
        const vector n = labels.unitNormal(allVertices[facei]);
        bins_->insert(int(faces_.size()), toEigen(fb.min()), toEigen(fb.max()));
        faces_.push_back(f);
        facePatch_.push_back(allPatch[facei]);
        faceNormal_.push_back(toEigen(n));
    }
}


bool Foam::wallInteraction::behindWall
(
    const Eigen::Vector3d& x,
    const std::vector<emp::WallCandidate>& near
) const
{
    // The nearest point of the wall and the faces that hold it: the
    // centre is inside when it sees one of them from its inner side
    double dMin = GREAT;
    for (const emp::WallCandidate& c : near)
    {
        dMin = min(dMin, (c.point - x).norm());
    }
    if (near.empty())
    {
        return false;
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
            facing = max(facing, r.dot(faceNormal_[c.face])/r.norm());
        }
    }
    return facing <= 0;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wallInteraction::wallInteraction
(
    const fvMesh& mesh,
    const particlePatchInteraction& patches,
    const scalar Rmax
)
:
    laws_(),
    friction_(),
    wallPatches_(),
    names_(),
    faces_(),
    facePatch_(),
    faceNormal_(),
    bins_(),
    crossings_(0),
    warned_(false)
{
    readLaws(mesh, patches);
    gatherFaces(mesh, 1.2*Rmax);
}


Foam::autoPtr<Foam::wallInteraction> Foam::wallInteraction::New
(
    const fvMesh& mesh,
    const particlePatchInteraction& patches,
    const Cloud<emParticle>& particles
)
{
    bool any = false;
    forAll(mesh.boundaryMesh(), patchi)
    {
        any = any || patches.contactDict(patchi);
    }
    if (!any)
    {
        return nullptr;
    }
    scalar Rmax = 0;
    for (const emParticle& p : particles)
    {
        Rmax = max(Rmax, p.R());
    }
    reduce(Rmax, maxOp<scalar>());
    return autoPtr<wallInteraction>::New(mesh, patches, max(Rmax, SMALL));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::wallInteraction::setSubStep(const scalar h)
{
    forAll(friction_, k)
    {
        if (friction_.set(k))
        {
            friction_[k].setSubStep(h);
        }
    }
}


std::vector<emp::WallSite> Foam::wallInteraction::sites
(
    const Eigen::Vector3d& x,
    const scalar R
) const
{
    std::vector<emp::WallCandidate> near;
    for (const int f : bins_->faces(x))
    {
        near.push_back({emp::nearestPointOnFace(x, faces_[f]), f});
    }
    return emp::wallSites(x, R, near);
}


Eigen::Vector3d Foam::wallInteraction::force
(
    const emParticle& p,
    const Eigen::Vector3d& x,
    const Eigen::Vector3d& v
) const
{
    std::vector<emp::WallCandidate> near;
    for (const int f : bins_->faces(x))
    {
        near.push_back({emp::nearestPointOnFace(x, faces_[f]), f});
    }
    if (behindWall(x, near))
    {
        ++crossings_;
        return Eigen::Vector3d::Zero();
    }
    const scalar R = p.R();
    const scalar m = p.mass();
    Eigen::Vector3d F = Eigen::Vector3d::Zero();
    for (const emp::WallSite& s : emp::wallSites(x, R, near))
    {
        const label k = facePatch_[s.face];
        emp::PairResult sum
        {
            Eigen::Vector3d::Zero(), laws_[k].wallNormalForce(s, R, m, v)
        };
        sum.F = -sum.fn*s.n;
        if (friction_.set(k))
        {
            // The wall as the partner j: at rest, touched at the site's
            // point (R_j = 0: R_i + R_j - d is the overlap), m_j unread
            const emp::PairInput wall
            {
                s.point - x, s.d, s.n, -v, R, 0, m, 0, 1, p.id(), -1
            };
            friction_[k].add(wall, sum);
        }
        F += sum.F;
    }
    return F;
}


Foam::label Foam::wallInteraction::takeCrossings()
{
    const label n = returnReduce(crossings_, sumOp<label>());
    crossings_ = 0;
    if (n && !warned_)
    {
        warned_ = true;
        Info<< "Warning: an iterate put a particle's centre on or behind a"
            << " contact wall (" << n << " iterates): the step is rejected"
            << " and retried with a smaller dt (this warning once)" << nl;
    }
    return n;
}


void Foam::wallInteraction::describe(Ostream& os) const
{
    os  << "wall contact:";
    forAll(wallPatches_, k)
    {
        os  << nl << "        " << names_[k] << ": ";
        laws_[k].describe(os);
        if (friction_.set(k))
        {
            os  << ", ";
            friction_[k].describe(os);
        }
    }
    os  << nl << "        " << faces_.size() << " wall faces within reach "
        << bins_->reach() << " of this processor";
}


// ************************************************************************* //
