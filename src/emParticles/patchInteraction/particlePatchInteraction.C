/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "particlePatchInteraction.H"
#include "matchPoints.H"
#include "gatherAll.H"
#include "emParticle.H"
#include "checkedRead.H"
#include "coupledPolyPatch.H"
#include "cyclicPolyPatch.H"
#include "symmetryPlanePolyPatch.H"
#include "symmetryPolyPatch.H"
#include "wedgePolyPatch.H"
#include "emptyPolyPatch.H"
#include "calculatedFvPatchFields.H"
#include "surfaceFields.H"
#include "indexedOctree.H"
#include "treeDataCell.H"
#include "HashSet.H"
#include "eigenVector.H"
#include "gatherAll.H"
#include "largestRadius.H"
#include "labelVector.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::particlePatchInteraction::interactionType>
Foam::particlePatchInteraction::interactionTypeNames
({
    { interactionType::rebound, "rebound" },
    { interactionType::escape, "escape" },
    { interactionType::stick, "stick" },
    { interactionType::reinsert, "reinsert" },
    { interactionType::contact, "contact" },
});


const Foam::Enum<Foam::particlePatchInteraction::stickAt>
Foam::particlePatchInteraction::stickAtNames
({
    { stickAt::centre, "centre" },
    { stickAt::surface, "surface" },
});


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

bool Foam::particlePatchInteraction::handledByOpenFOAM(const polyPatch& pp)
{
    return
        isA<coupledPolyPatch>(pp)
     || isA<symmetryPlanePolyPatch>(pp)
     || isA<symmetryPolyPatch>(pp)
     || isA<wedgePolyPatch>(pp)
     || isA<emptyPolyPatch>(pp);
}


void Foam::particlePatchInteraction::readPatch
(
    const label patchi,
    const dictionary& dict
)
{
    type_[patchi] = interactionTypeNames.get("type", dict);
    if (type_[patchi] == interactionType::rebound)
    {
        checkKeys(dict, {"type", "e"});
        e_[patchi] = readInRange(dict, "e", 0, 1);
    }
    else if (type_[patchi] == interactionType::reinsert)
    {
        checkKeys(dict, {"type", "neighbourPatch"});
        readReinsert(patchi, dict);
    }
    else if (type_[patchi] == interactionType::stick)
    {
        checkKeys(dict, {"type", "at"});
        if
        (
            readChoice(dict, "at", stickAtNames, stickAt::centre)
         == stickAt::surface
        )
        {
            stickAtSurface_.append(patchi);
        }
    }
    else if (type_[patchi] == interactionType::contact)
    {
        // The laws are read and checked by wallInteraction
        checkKeys(dict, {"type", "law", "friction"});
        contact_.set(patchi, new dictionary(dict));
    }
    else
    {
        checkKeys(dict, {"type"});
    }
}


Foam::vector Foam::particlePatchInteraction::planeNormal
(
    const polyPatch& pp,
    const dictionary& dict,
    const word& role,
    point& origin
) const
{
    // Over all processors: a decomposed patch may have no face here
    const vectorField Sf(pp.faceAreas());
    const vectorField Cf(pp.faceCentres());
    if (returnReduce(Sf.size(), sumOp<label>()) == 0)
    {
        FatalIOErrorInFunction(dict)
            << role << " '" << pp.name() << "' in " << dict.name()
            << " has no faces" << exit(FatalIOError);
    }

    // The face normals are all one when the summed area vector is as
    // long as the summed areas (checked before normalising: faces facing
    // opposite ways, e.g. the four walls of a box, sum to zero)
    const vector Stot(gSum(Sf));
    const scalar area = gSum(mag(Sf));
    bool planar = mag(Stot) >= (1 - 1e-6)*area;
    const vector n(planar ? Stot/mag(Stot) : vector::zero);
    origin = gAverage(Cf);
    const scalar tol = 1e-6*mag(mesh_.bounds().span());
    forAll(Cf, facei)
    {
        if (mag((Cf[facei] - origin) & n) > tol)
        {
            planar = false;
            break;
        }
    }
    if (!returnReduce(planar, andOp<bool>()))
    {
        FatalIOErrorInFunction(dict)
            << role << " '" << pp.name() << "' in " << dict.name()
            << " is not planar: type reinsert needs a plane patch and the"
            << " parallel, opposite plane patch as its neighbourPatch"
            << exit(FatalIOError);
    }
    return n;
}


void Foam::particlePatchInteraction::readReinsert
(
    const label patchi,
    const dictionary& dict
)
{
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    const word nbrName = dict.get<word>("neighbourPatch");
    const label nbri = pbm.findPatchID(nbrName);
    if (nbri < 0 || nbri == patchi)
    {
        FatalIOErrorInFunction(dict)
            << "neighbourPatch '" << nbrName << "' in " << dict.name()
            << " is not another patch of the mesh; patches: "
            << flatOutput(pbm.names()) << exit(FatalIOError);
    }
    point origin, originNbr;
    const vector n = planeNormal(pbm[patchi], dict, "Patch", origin);
    const vector nNbr =
        planeNormal(pbm[nbri], dict, "neighbourPatch", originNbr);
    if ((n & nNbr) > -1 + 1e-6)
    {
        FatalIOErrorInFunction(dict)
            << "neighbourPatch '" << nbrName << "' in " << dict.name()
            << " is not parallel and opposite to patch "
            << pbm[patchi].name() << ": normals " << n << " and " << nNbr
            << exit(FatalIOError);
    }
    const vector translation(((originNbr - origin) & n)*n);

    // The patch moved across the domain must cover its neighbour: the same
    // area and the same bounding box (else re-inserted particles would
    // land outside the mesh)
    const scalar area = gSum(mag(pbm[patchi].faceAreas()));
    const scalar areaNbr = gSum(mag(pbm[nbri].faceAreas()));
    const boundBox bb(pbm[patchi].localPoints(), true);
    const boundBox bbNbr(pbm[nbri].localPoints(), true);
    const scalar tol = 1e-6*mag(mesh_.bounds().span());
    if
    (
        mag(area - areaNbr) > 1e-6*max(area, areaNbr)
     || mag(bb.min() + translation - bbNbr.min()) > tol
     || mag(bb.max() + translation - bbNbr.max()) > tol
    )
    {
        FatalIOErrorInFunction(dict)
            << "neighbourPatch '" << nbrName << "' in " << dict.name()
            << " is not the opposite of patch " << pbm[patchi].name()
            << ": moved by " << translation << " onto its plane, "
            << pbm[patchi].name() << " (area " << area << ", bounds " << bb
            << ") does not cover " << nbrName << " (area " << areaNbr
            << ", bounds " << bbNbr << ")" << exit(FatalIOError);
    }
    neighbour_[patchi] = nbri;
    normal_[patchi] = n;
    translation_[patchi] = translation;
}


Foam::label Foam::particlePatchInteraction::reinsertCell
(
    const emParticle& p,
    point& x
) const
{
    const label patchi = p.patch();
    x = p.position() + translation_[patchi] + nudge_*normal_[patchi];

    // The cell behind the matching face of the neighbour patch: x lies in
    // it (a box's matching faces), or locate() tracks there from its
    // centre. Only without matching faces does a cell octree (cellLocator),
    // built on first use (about a second for 1e5 cells), find the cell
    const labelList& image = imageCells_[patchi];
    const label facei = p.face() - mesh_.boundaryMesh()[patchi].start();
    return image.size() ? image[facei] : cells().find(x);
}


void Foam::particlePatchInteraction::rebound(emParticle& p) const
{
    // normal() points out of the domain at the face being hit
    const vector n = p.normal();
    const scalar e = e_[p.patch()];
    for (vector* Up : {&p.U(), &p.Ustep()})
    {
        const scalar Un = (*Up & n);
        if (Un > 0)
        {
            *Up -= (1 + e)*Un*n;
        }
    }
}


bool Foam::particlePatchInteraction::reinsert(emParticle& p)
{
    const label patchi = p.patch();
    if (Pstream::parRun())
    {
        // The new position may lie on another processor: the particle is
        // handed over after the move (parallelReinsertion.H)
        const labelList& cells = imageCells_[patchi];
        const label facei = p.face() - mesh_.boundaryMesh()[patchi].start();
        pending_.append
        ({
            p.position() + translation_[patchi] + nudge_*normal_[patchi],
            p.U(), p.Ustep(),
            {p.R(), p.rho(), p.Q(), p.gamma(), p.c(), p.beta()},
            p.id(), 1 - p.stepFraction(),
            cells.size() ? imageProcs_[patchi][facei] : -1,
            cells.size() ? cells[facei] : -1
        });
        return false;
    }

    point x;
    const label celli = reinsertCell(p, x);
    if (celli < 0)
    {
        FatalErrorInFunction
            << "Particle " << p.id() << " leaving patch "
            << mesh_.boundaryMesh()[patchi].name() << " at " << p.position()
            << " maps to " << x << ", outside the mesh: the reinsert pair"
            << " must be the two faces of a box-like domain"
            << exit(FatalError);
    }
    p.relocate(x, celli);
    return true;
}


Foam::volScalarField Foam::particlePatchInteraction::depositField
(
    const word& name,
    const dimensionSet& dims
)
{
    return volScalarField
    (
        IOobject
        (
            name,
            mesh_.time().timeName(),
            mesh_,
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        ),
        mesh_,
        dimensionedScalar(dims, Zero),
        calculatedFvPatchScalarField::typeName
    );
}


Foam::volScalarField Foam::particlePatchInteraction::densityField
(
    const word& name,
    const volScalarField& perFace
) const
{
    volScalarField density
    (
        IOobject
        (
            name,
            mesh_.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh_,
        dimensionedScalar(perFace.dimensions()/dimArea, Zero),
        calculatedFvPatchScalarField::typeName
    );
    forAll(density.boundaryField(), patchi)
    {
        density.boundaryFieldRef()[patchi] =
            perFace.boundaryField()[patchi]
           /mesh_.magSf().boundaryField()[patchi];
    }
    return density;
}


Foam::particlePatchInteraction::landing
Foam::particlePatchInteraction::atFace
(
    const emParticle& p,
    const label patchi
) const
{
    // The time is t + dt during the step's move
    const Time& time = mesh_.time();
    return
    {
        p.id(),
        time.value() - (1 - p.stepFraction())*time.deltaTValue(),
        p.position(), p.U(), patchi,
        p.face() - mesh_.boundaryMesh()[patchi].start(), p.mass()
    };
}


void Foam::particlePatchInteraction::deposit(const landing& l)
{
    const scalar A = mesh_.magSf().boundaryField()[l.patch][l.face];
    depositedNumber_.boundaryFieldRef()[l.patch][l.face] += 1;
    depositedMass_.boundaryFieldRef()[l.patch][l.face] += l.mass;
    depositedNumberDensity_.boundaryFieldRef()[l.patch][l.face] += 1/A;
    depositedMassDensity_.boundaryFieldRef()[l.patch][l.face] += l.mass/A;
    if (recordLandings_)
    {
        landings_.append(l);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particlePatchInteraction::particlePatchInteraction
(
    const fvMesh& mesh,
    const dictionary& dict
)
:
    mesh_(mesh),
    type_(mesh.boundaryMesh().size(), interactionType::none),
    e_(mesh.boundaryMesh().size(), Zero),
    contact_(mesh.boundaryMesh().size()),
    neighbour_(mesh.boundaryMesh().size(), -1),
    translation_(mesh.boundaryMesh().size(), Zero),
    normal_(mesh.boundaryMesh().size(), Zero),
    nudge_(1e-9*mag(mesh.bounds().span())),
    nReinserted_(0),
    depositedNumber_(depositField("depositedNumber", dimless)),
    depositedMass_(depositField("depositedMass", dimMass)),
    depositedNumberDensity_
    (
        densityField("depositedNumberDensity", depositedNumber_)
    ),
    depositedMassDensity_(densityField("depositedMassDensity", depositedMass_)),
    escapedNumber_(depositField("escapedNumber", dimless)),
    recordLandings_(false),
    landings_(),
    escapes_()
{
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();
    wordList missing, named, byOpenFOAM;
    wordHashSet used;
    for (const polyPatch& pp : pbm)
    {
        if (handledByOpenFOAM(pp))
        {
            byOpenFOAM.append(pp.name());
            continue;
        }
        named.append(pp.name());
        const auto finder = dict.csearch(pp.name(), keyType::REGEX);
        if (!finder.found())
        {
            missing.append(pp.name());
            continue;
        }
        used.insert(finder.ref().keyword());
        if (!finder.isDict())
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << finder.ref().keyword() << "' in "
                << dict.name() << " (patch " << pp.name() << ") is not a"
                << " dictionary: write { type <"
                << flatOutput(interactionTypeNames.sortedToc()) << ">; }"
                << exit(FatalIOError);
        }
        readPatch(pp.index(), finder.dict());
    }

    if (missing.size())
    {
        FatalIOErrorInFunction(dict)
            << "No particle interaction given in " << dict.name()
            << " for patches " << missing << nl
            << "    add an entry per patch (name or regular expression): "
            << "{ type <" << interactionTypeNames.sortedToc() << ">; }"
            << exit(FatalIOError);
    }

    // Every entry is the interaction of at least one patch
    for (const entry& e : dict)
    {
        if (!used.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << e.keyword() << "' in " << dict.name()
                << " is the interaction of no patch: the patches that need"
                << " one are " << flatOutput(named) << " (each given by"
                << " one entry, a name before a regular expression)";
            if (byOpenFOAM.size())
            {
                FatalIOError
                    << "; OpenFOAM handles " << flatOutput(byOpenFOAM)
                    << " itself (coupled, symmetry, wedge, empty)";
            }
            FatalIOError << exit(FatalIOError);
        }
    }

    // A re-insertion pair is given both ways
    forAll(pbm, patchi)
    {
        const label nbri = neighbour_[patchi];
        if (nbri >= 0 && neighbour_[nbri] != patchi)
        {
            FatalIOErrorInFunction(dict)
                << "Patch " << pbm[patchi].name() << " in " << dict.name()
                << " has type reinsert with neighbourPatch "
                << pbm[nbri].name() << ", but " << pbm[nbri].name()
                << " is not re-inserted at " << pbm[patchi].name()
                << ": give the pair both ways, " << pbm[nbri].name()
                << " { type reinsert; neighbourPatch " << pbm[patchi].name()
                << "; }" << exit(FatalIOError);
        }
    }

    // Each reinsert face's image on the neighbour patch, matched by face
    // centres (to a tenth of the face's size; O(F log F)) against the
    // neighbour patch's faces on all processors: in parallel a particle
    // re-inserted through a face is handed to the processor behind the
    // image face (parallelReinsertion.C), with no search of the cells
    imageCells_.setSize(pbm.size());
    imageProcs_.setSize(pbm.size());
    bool allMatched = true;
    forAll(pbm, patchi)
    {
        const label nbri = neighbour_[patchi];
        if (nbri < 0)
        {
            continue;
        }
        const polyPatch& pp = pbm[patchi];
        const polyPatch& np = pbm[nbri];
        label offset;
        const pointField centres(allGather(np.faceCentres(), offset));
        const labelList cells(allGather(np.faceCells(), offset));
        const labelList procs
        (
            allGather(labelList(np.size(), Pstream::myProcNo()), offset)
        );
        const pointField images(pp.faceCentres() + translation_[patchi]);
        const scalarField tol(0.1*sqrt(mag(pp.faceAreas())));
        labelList toNbr;
        bool matched =
            returnReduce(pp.size(), sumOp<label>()) == centres.size()
         && matchPoints(images, centres, tol, false, toNbr);
        reduce(matched, andOp<bool>());
        if (matched)
        {
            imageCells_[patchi] = labelList(UIndirectList<label>(cells, toNbr));
            imageProcs_[patchi] = labelList(UIndirectList<label>(procs, toNbr));
        }
        allMatched = allMatched && matched;
        if (patchi < nbri)
        {
            Info<< "Patch interaction: re-insertion " << pp.name() << " <-> "
                << np.name()
                << (
                       matched
                     ? ": faces matched (a leaving particle enters the cell"
                       " behind the image face)"
                     : ": faces do not match (the cell is searched in the"
                       " mesh's cell octree)"
                   ) << nl;
        }
    }

    // Without matching faces a re-inserted particle is searched for on
    // every processor: the cell octree is built now, in the set-up, rather
    // than in the first step that re-inserts
    if (Pstream::parRun() && !allMatched)
    {
        (void)cells();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::particlePatchInteraction::correct(emParticle& p, bool& keepParticle)
{
    const label patchi = p.patch();
    switch (type_[patchi])
    {
        case interactionType::none:
        {
            return false;
        }
        case interactionType::rebound:
        {
            rebound(p);
            return true;
        }
        case interactionType::reinsert:
        {
            keepParticle = reinsert(p);
            ++nReinserted_;
            return true;
        }
        case interactionType::contact:
        {
            FatalErrorInFunction
                << "The centre of particle " << p.id() << " reached the"
                << " contact wall " << mesh_.boundaryMesh()[patchi].name()
                << " at " << p.position() << " while it was tracked: its"
                << " surface should have met the wall first. Lower"
                << " maxDeltaT or raise subSteps so that a step moves a"
                << " particle by less than its radius" << exit(FatalError);
            return true;
        }
        case interactionType::escape:
        {
            const landing l(atFace(p, patchi));
            escapedNumber_.boundaryFieldRef()[patchi][l.face] += 1;
            if (recordLandings_)
            {
                escapes_.append(l);
            }
            keepParticle = false;
            return true;
        }
        case interactionType::stick:
        {
            deposit(atFace(p, patchi));
            keepParticle = false;
            return true;
        }
    }
    return false;
}


void Foam::particlePatchInteraction::depositAtSurface
(
    Cloud<emParticle>& particles
)
{
    if (stickAtSurface_.empty())
    {
        return;
    }
    if (!stickFaces_.valid())
    {
        stickFaces_.reset
        (
            new wallFaces(mesh_, stickAtSurface_, largestRadius(particles))
        );
    }

    // Each deposit as a landing and the processor that holds its face
    const scalar t = mesh_.time().value();
    DynamicList<emParticle*> caught;
    DynamicList<label> owner;
    DynamicList<landing> landed;
    for (emParticle& p : particles)
    {
        const std::vector<emp::WallSite> sites =
            stickFaces_->sites(toEigen(p.r()), p.R());
        if (sites.empty())
        {
            continue;
        }
        const int f = sites.front().face;
        caught.append(&p);
        owner.append(stickFaces_->proc(f));
        landed.append
        ({
            p.id(), t, p.position(), p.U(),
            stickAtSurface_[stickFaces_->patch(f)], stickFaces_->patchFace(f),
            p.mass()
        });
    }
    for (emParticle* p : caught)
    {
        particles.deleteParticle(*p);
    }
    label offset;
    const labelList allOwners(allGather(owner, offset));
    const List<landing> allLanded(allGather(landed, offset));
    forAll(allLanded, k)
    {
        if (allOwners[k] == Pstream::myProcNo())
        {
            deposit(allLanded[k]);
        }
    }
}


bool Foam::particlePatchInteraction::probe
(
    emParticle& p,
    bool& keepParticle
) const
{
    // The geometric rule of the patch only: nothing is counted, deposited
    // or handed to another processor
    const interactionType type = type_[p.patch()];
    if (type == interactionType::none)
    {
        return false;
    }
    if (type == interactionType::rebound)
    {
        rebound(p);
        return true;
    }
    if (type == interactionType::reinsert && !Pstream::parRun())
    {
        point x;
        const label celli = reinsertCell(p, x);
        if (celli >= 0)
        {
            p.relocate(x, celli);
            return true;
        }
    }

    // escape, stick, a re-insertion in parallel (its new position may lie
    // on another processor) or outside the mesh: the probe stops here
    keepParticle = false;
    return true;
}


Foam::Vector<bool> Foam::particlePatchInteraction::periodicDirections() const
{
    Vector<bool> periodic(false, false, false);
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    auto mark = [&periodic](const vector& d)
    {
        if (mag(d) > 0)
        {
            const vector a(cmptMag(d));
            const direction dir =
                a.x() >= a.y() && a.x() >= a.z() ? 0 : (a.y() >= a.z() ? 1 : 2);
            periodic[dir] = true;
        }
    };
    forAll(pbm, patchi)
    {
        if (type_[patchi] == interactionType::reinsert)
        {
            mark(translation_[patchi]);
        }
        else if (isA<cyclicPolyPatch>(pbm[patchi]))
        {
            const cyclicPolyPatch& cpp =
                refCast<const cyclicPolyPatch>(pbm[patchi]);
            if (cpp.separated() && cpp.separation().size())
            {
                mark(cpp.separation()[0]);
            }
        }
    }
    // A cyclic pair may lie on other processors only
    for (direction dir = 0; dir < 3; ++dir)
    {
        reduce(periodic[dir], orOp<bool>());
    }
    return periodic;
}


Foam::List<Foam::vector>
Foam::particlePatchInteraction::periodicTranslations() const
{
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    // Per patch of the undecomposed mesh (the same on every processor,
    // before the processor patches); a cyclic with no faces here has its
    // translation on another processor
    const label nPatches = pbm.nNonProcessor();
    List<vector> t(nPatches, Zero);
    labelList found(nPatches, 0);
    for (label patchi = 0; patchi < nPatches; ++patchi)
    {
        if (type_[patchi] == interactionType::reinsert)
        {
            t[patchi] = translation_[patchi];
            found[patchi] = 1;
        }
        else if (isA<cyclicPolyPatch>(pbm[patchi]))
        {
            const cyclicPolyPatch& cpp =
                refCast<const cyclicPolyPatch>(pbm[patchi]);
            if (cpp.separated() && cpp.separation().size())
            {
                t[patchi] = cpp.separation()[0];
                found[patchi] = 1;
            }
        }
    }
    // The lowest processor that has it
    labelList from(nPatches, Pstream::nProcs());
    forAll(found, patchi)
    {
        if (found[patchi])
        {
            from[patchi] = Pstream::myProcNo();
        }
    }
    Pstream::listCombineGather(from, minEqOp<label>());
    Pstream::listCombineScatter(from);
    forAll(t, patchi)
    {
        if (from[patchi] != Pstream::myProcNo())
        {
            t[patchi] = Zero;
        }
    }
    Pstream::listCombineGather(t, plusEqOp<vector>());
    Pstream::listCombineScatter(t);
    DynamicList<vector> translations;
    forAll(t, patchi)
    {
        if (from[patchi] < Pstream::nProcs())
        {
            translations.append(t[patchi]);
        }
    }
    return List<vector>(translations);
}


Foam::label Foam::particlePatchInteraction::nEscaped() const
{
    scalar n = 0;
    for (const fvPatchScalarField& pf : escapedNumber_.boundaryField())
    {
        n += sum(pf);
    }
    return label(n + 0.5);
}


Foam::scalar Foam::particlePatchInteraction::nDeposited() const
{
    scalar n = 0;
    forAll(depositedNumber_.boundaryField(), patchi)
    {
        n += sum(depositedNumber_.boundaryField()[patchi]);
    }
    return returnReduce(n, sumOp<scalar>());
}


// ************************************************************************* //
