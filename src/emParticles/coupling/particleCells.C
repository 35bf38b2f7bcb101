/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "particleCells.H"
#include "cyclicPolyPatch.H"
#include "processorPolyPatch.H"
#include "convexCells.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(particleCellSearch, 0);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleCellSearch::particleCellSearch(const fvMesh& mesh)
:
    MeshObject<fvMesh, TopologicalMeshObject, particleCellSearch>(mesh),
    coupledCell_(mesh.nCells()),
    procPatches_(),
    procBounds_(),
    sameImage2_(sqr(1e-9*mag(mesh.bounds().span()))),
    stamp_(mesh.nCells(), 0),
    walk_(0),
    begin_(0),
    reach_(),
    tolerance_(convexCells::relativeTolerance*convexCells::coordinateSize(mesh))
{
    DynamicList<label> procPatches;
    DynamicList<boundBox> procBounds;
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (isA<cyclicPolyPatch>(pp) || isA<processorPolyPatch>(pp))
        {
            coupledCell_.set(pp.faceCells());
        }
        if (isA<processorPolyPatch>(pp))
        {
            procPatches.append(pp.index());
            procBounds.append
            (
                boundBox(mesh.cellCentres(), pp.faceCells(), false)
            );
        }
    }
    procPatches_.transfer(procPatches);
    procBounds_.transfer(procBounds);
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::particleCellSearch::reset(const point& x) const
{
    images_.clear();
    images_.append(x);
    if (++walk_ == labelMax)
    {
        stamp_ = 0;
        walk_ = 1;
    }
    visitedImage_.clear();
    next_.clear();
}


Foam::scalar Foam::particleCellSearch::cellReach(const label celli) const
{
    const fvMesh& mesh = this->mesh();
    if (!convexCells::planarAndConvex(mesh, celli, tolerance_))
    {
        return 0;
    }
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    const vectorField& C = mesh.C();
    const vectorField& Cf = mesh.faceCentres();
    const vectorField& Sf = mesh.faceAreas();
    const labelList& owner = mesh.faceOwner();
    const labelList& neighbour = mesh.faceNeighbour();

    // The smallest distance from a face plane of the centre the walk
    // tests across that face: (centre - face centre) . outward normal
    scalar least = GREAT;
    for (const label facei : mesh.cells()[celli])
    {
        const bool out = owner[facei] == celli;
        const vector n((out ? Sf[facei] : -Sf[facei])/mag(Sf[facei]));
        vector across(Zero);
        if (facei < mesh.nInternalFaces())
        {
            across = C[out ? neighbour[facei] : owner[facei]] - Cf[facei];
        }
        else
        {
            const polyPatch& pp = patches[patches.whichPatch(facei)];
            const label pf = facei - pp.start();
            if (isA<processorPolyPatch>(pp))
            {
                const processorPolyPatch& proc =
                    refCast<const processorPolyPatch>(pp);
                if (!proc.parallel())
                {
                    continue;
                }
                across =
                    proc.neighbFaceCellCentres()[pf]
                  - proc.neighbFaceCentres()[pf];
            }
            else if (isA<cyclicPolyPatch>(pp))
            {
                const cyclicPolyPatch& cyc =
                    refCast<const cyclicPolyPatch>(pp);
                if (!cyc.parallel())
                {
                    continue;
                }
                const label nbrFacei = cyc.neighbPatch().start() + pf;
                across = C[owner[nbrFacei]] - Cf[nbrFacei];
            }
            else
            {
                continue;   // the walk ends at other patches
            }
        }
        least = min(least, across & n);
    }
    return max(least - tolerance_, scalar(0));
}


Foam::label Foam::particleCellSearch::image
(
    const point& x,
    DynamicList<label>& cells
) const
{
    forAll(images_, i)
    {
        if (magSqr(images_[i] - x) < sameImage2_)
        {
            return i;
        }
    }
    if (images_.size() == 1)
    {
        // From now on a cell accepted for one image is not taken again
        accepted_.clear();
        accepted_.insert(SubList<label>(cells, cells.size() - begin_, begin_));
    }
    images_.append(x);
    return images_.size() - 1;
}


void Foam::particleCellSearch::visit
(
    const label n,
    const label i,
    const scalar R2,
    DynamicList<label>& cells
) const
{
    if (i == 0)
    {
        if (stamp_[n] == walk_)
        {
            return;
        }
        stamp_[n] = walk_;
    }
    else if (!visitedImage_.insert(labelPair(n, i)))
    {
        return;
    }
    if (magSqr(mesh().C()[n] - images_[i]) > R2)
    {
        return;
    }
    // Inside: walk on from it in this image; count it once
    if (images_.size() == 1 || accepted_.insert(n))
    {
        cells.append(n);
    }
    next_.append(labelPair(n, i));
}


void Foam::particleCellSearch::crossCoupled
(
    const label c,
    const label i,
    const scalar R2,
    DynamicList<label>& cells,
    DynamicList<processorReach>* reach
) const
{
    const fvMesh& mesh = this->mesh();
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    const vectorField& Cf = mesh.faceCentres();
    for (const label facei : mesh.cells()[c])
    {
        if (facei < mesh.nInternalFaces())
        {
            continue;
        }
        const polyPatch& pp = patches[patches.whichPatch(facei)];
        const label pf = facei - pp.start();
        if (isA<processorPolyPatch>(pp))
        {
            const processorPolyPatch& proc =
                refCast<const processorPolyPatch>(pp);
            if (!reach || !proc.parallel())
            {
                continue;
            }
            // The centre as the neighbour sees it (shifted by a
            // processorCyclic; unchanged, to round-off, otherwise)
            const point x =
                images_[i] + proc.neighbFaceCentres()[pf] - Cf[facei];
            if (magSqr(proc.neighbFaceCellCentres()[pf] - x) > R2)
            {
                continue;
            }
            bool known = false;
            for (const processorReach& r : *reach)
            {
                known = known
                 || (r.proc == proc.neighbProcNo()
                  && magSqr(r.x - x) < sameImage2_);
            }
            if (!known)
            {
                reach->append({proc.neighbProcNo(), x});
            }
        }
        else if (isA<cyclicPolyPatch>(pp))
        {
            const cyclicPolyPatch& cyc = refCast<const cyclicPolyPatch>(pp);
            if (!cyc.parallel())
            {
                continue;
            }
            const label nbrFacei = cyc.neighbPatch().start() + pf;
            const point x = images_[i] + Cf[nbrFacei] - Cf[facei];
            visit(mesh.faceOwner()[nbrFacei], image(x, cells), R2, cells);
        }
    }
}


void Foam::particleCellSearch::walk
(
    const scalar R2,
    DynamicList<label>& cells,
    DynamicList<processorReach>* reach
) const
{
    const labelListList& cellCells = mesh().cellCells();
    while (next_.size())
    {
        front_.swap(next_);
        next_.clear();
        for (const labelPair& ci : front_)
        {
            const label c = ci.first();
            for (const label n : cellCells[c])
            {
                visit(n, ci.second(), R2, cells);
            }
            if (coupledCell_.test(c))
            {
                crossCoupled(c, ci.second(), R2, cells, reach);
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::particleCellSearch::find
(
    const point& x,
    const scalar R,
    const label celli,
    DynamicList<label>& cells,
    DynamicList<processorReach>* reach
) const
{
    cells.clear();
    if (reach)
    {
        reach->clear();
    }
    if (smallerThanCell(R, mesh().V()[celli]))
    {
        cells.append(celli);
        return;
    }
    // Below the cell's reach the walk would find no other cell; with the
    // debug switch it walks and checks that
    const bool withinReach = R < reachOf(celli);
    if (withinReach && !debug)
    {
        cells.append(celli);
        return;
    }

    // Walk outwards while the cells reached have centres inside; the walk
    // starts from the containing cell even when its own centre is outside
    const scalar R2 = sqr(R);
    reset(x);
    begin_ = 0;
    if (magSqr(mesh().C()[celli] - x) <= R2)
    {
        cells.append(celli);
    }
    stamp_[celli] = walk_;
    next_.append(labelPair(celli, 0));
    walk(R2, cells, reach);

    if (cells.empty() && !(reach && reach->size()))
    {
        cells.append(celli);
    }
    if
    (
        withinReach
     && (cells.size() != 1 || cells[0] != celli || (reach && reach->size()))
    )
    {
        FatalErrorInFunction
            << "The walk from cell " << celli << " found " << cells.size()
            << " cells (and " << (reach ? reach->size() : 0)
            << " processors) inside the sphere at " << x << " of radius "
            << R << ", below the cell's reach " << reachOf(celli)
            << exit(FatalError);
    }
}


void Foam::particleCellSearch::findFromProcessorFaces
(
    const UList<point>& images,
    const scalar R,
    DynamicList<label>& cells
) const
{
    const scalar R2 = sqr(R);
    reset(images[0]);
    begin_ = cells.size();
    DynamicList<label> seedImages(images.size());
    for (const point& x : images)
    {
        seedImages.append(image(x, cells));
    }

    // Seeds: the cells behind this processor's processor faces inside an
    // image (each image's box test first)
    const labelUList& owner = mesh().faceOwner();
    forAll(procPatches_, k)
    {
        const polyPatch& pp = mesh().boundaryMesh()[procPatches_[k]];
        for (const label i : seedImages)
        {
            if (procBounds_[k].overlaps(images_[i], R2))
            {
                forAll(pp, pf)
                {
                    visit(owner[pp.start() + pf], i, R2, cells);
                }
            }
        }
    }
    walk(R2, cells, nullptr);
}


// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

void Foam::cellsInsideParticle
(
    const fvMesh& mesh,
    const point& x,
    const scalar R,
    const label celli,
    DynamicList<label>& cells
)
{
    particleCellSearch::New(mesh).find(x, R, celli, cells);
}


Foam::vector Foam::meanOverParticle
(
    const volVectorField& U,
    const point& x,
    const scalar R,
    const label celli,
    DynamicList<label>& work
)
{
    const fvMesh& mesh = U.mesh();
    cellsInsideParticle(mesh, x, R, celli, work);
    if (work.size() == 1)
    {
        return U[work[0]];
    }
    vector sum(Zero);
    scalar V = 0;
    for (const label c : work)
    {
        sum += mesh.V()[c]*U[c];
        V += mesh.V()[c];
    }
    return sum/V;
}


// ************************************************************************* //
