/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "meshFieldInterpolation.H"
#include "checkedRead.H"
#include "fvcGrad.H"
#include "volPointInterpolation.H"
#include "cellPointWeight.H"

const Foam::Enum<Foam::meshFieldInterpolation::scheme>
Foam::meshFieldInterpolation::schemeNames
({
    { scheme::cell, "cell" },
    { scheme::cellPoint, "cellPoint" },
    { scheme::linear, "linear" },
});


Foam::meshFieldInterpolation::meshFieldInterpolation
(
    const scheme s,
    const fvMesh& mesh
)
:
    scheme_(s),
    field_(nullptr),
    grad_(),
    pointValues_()
{
    // Built on first use otherwise: inside the first step (at 1e5 cells
    // several times the particle phase of a step)
    if (scheme_ == scheme::cellPoint)
    {
        (void)volPointInterpolation::New(mesh);
        (void)mesh.tetBasePtIs();
    }
}


Foam::meshFieldInterpolation::scheme Foam::meshFieldInterpolation::read
(
    const dictionary& dict,
    const scheme deflt
)
{
    return readChoice(dict, "interpolation", schemeNames, deflt);
}


bool Foam::meshFieldInterpolation::sameValues(const volVectorField& F) const
{
    bool same = field_ && F.primitiveField() == cellValues_;
    label k = 0;
    for (const fvPatchVectorField& pf : F.boundaryField())
    {
        for (label facei = 0; same && facei < pf.size(); ++facei)
        {
            same =
                k < boundaryValues_.size()
             && boundaryValues_[k++] == pf[facei];
        }
    }
    same = same && k == boundaryValues_.size();
    return returnReduce(same, andOp<bool>());
}


void Foam::meshFieldInterpolation::update(const volVectorField& F)
{
    if (scheme_ == scheme::cell || sameValues(F))
    {
        field_ = &F;
        return;
    }
    field_ = &F;
    cellValues_ = F.primitiveField();
    DynamicList<vector> boundary(F.mesh().nBoundaryFaces());
    for (const fvPatchVectorField& pf : F.boundaryField())
    {
        boundary.append(pf);
    }
    boundaryValues_.transfer(boundary);
    if (scheme_ == scheme::linear)
    {
        grad_ = fvc::grad(F)().primitiveField();
    }
    else
    {
        // Not OpenFOAM's cached point field: it is keyed by the field's
        // name, and U is changed in place by each fluid iterate
        pointValues_ =
            volPointInterpolation::New(F.mesh()).interpolate(F)()
           .primitiveField();
    }
}


void Foam::meshFieldInterpolation::update
(
    const volVectorField& F,
    const meshFieldInterpolation& other
)
{
    if
    (
        scheme_ != scheme::cell
     && other.scheme_ == scheme_
     && other.sameValues(F)
    )
    {
        cellValues_ = other.cellValues_;
        boundaryValues_ = other.boundaryValues_;
        grad_ = other.grad_;
        pointValues_ = other.pointValues_;
        field_ = &F;
        return;
    }
    update(F);
}


Foam::meshFieldInterpolation::tetWeights
Foam::meshFieldInterpolation::locate
(
    const fvMesh& mesh,
    const vector& x,
    const label celli,
    const particle* at
)
{
    if (at)
    {
        return {at->coordinates(), at->currentTetIndices().faceTriIs(mesh)};
    }
    const cellPointWeight cpw(mesh, x, celli);
    return {cpw.weights(), cpw.faceVertices()};
}


Foam::vector Foam::meshFieldInterpolation::value
(
    const vector& x,
    const label celli,
    const tetWeights& tw
) const
{
    const volVectorField& F = *field_;
    switch (scheme_)
    {
        case scheme::cell:
        {
            return F[celli];
        }
        case scheme::linear:
        {
            return F[celli] + ((x - F.mesh().C()[celli]) & grad_[celli]);
        }
        case scheme::cellPoint:
        {
            const barycentric& w = tw.w;
            return
                w[0]*F[celli] + w[1]*pointValues_[tw.tri[0]]
              + w[2]*pointValues_[tw.tri[1]] + w[3]*pointValues_[tw.tri[2]];
        }
    }
    return F[celli];
}


// ************************************************************************* //
