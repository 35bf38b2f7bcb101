/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "wallInteraction.H"
#include "eigenVector.H"
#include "checkedRead.H"
#include "largestRadius.H"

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
    crossings_(0),
    warned_(false)
{
    readLaws(mesh, patches);
    faces_.reset(new wallFaces(mesh, wallPatches_, Rmax));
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
    return autoPtr<wallInteraction>::New
    (
        mesh, patches, max(largestRadius(particles), SMALL)
    );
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


Eigen::Vector3d Foam::wallInteraction::force
(
    const emParticle& p,
    const Eigen::Vector3d& x,
    const Eigen::Vector3d& v
) const
{
    const std::vector<emp::WallCandidate> near(faces_->near(x));
    if (faces_->behind(x, near))
    {
        ++crossings_;
        return Eigen::Vector3d::Zero();
    }
    return siteForces(p, x, v, near, nullptr);
}


void Foam::wallInteraction::addPatchForces
(
    const emParticle& p,
    const Eigen::Vector3d& x,
    const Eigen::Vector3d& v,
    std::vector<Eigen::Vector3d>& perPatch
) const
{
    const std::vector<emp::WallCandidate> near(faces_->near(x));
    if (!faces_->behind(x, near))
    {
        (void)siteForces(p, x, v, near, &perPatch);
    }
}


Eigen::Vector3d Foam::wallInteraction::siteForces
(
    const emParticle& p,
    const Eigen::Vector3d& x,
    const Eigen::Vector3d& v,
    const std::vector<emp::WallCandidate>& near,
    std::vector<Eigen::Vector3d>* perPatch
) const
{
    const scalar R = p.R();
    const scalar m = p.mass();
    Eigen::Vector3d F = Eigen::Vector3d::Zero();
    for (const emp::WallSite& s : emp::wallSites(x, R, near))
    {
        const label k = faces_->patch(s.face);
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
        if (perPatch)
        {
            (*perPatch)[k] += sum.F;
        }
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
    os  << nl << "        " << faces_->size() << " wall faces within reach "
        << faces_->reach() << " of this processor";
}


// ************************************************************************* //
