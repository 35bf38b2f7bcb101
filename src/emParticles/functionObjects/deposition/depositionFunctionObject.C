/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "depositionFunctionObject.H"
#include "checkedRead.H"
#include "gatherAll.H"
#include "OSspecific.H"
#include "Time.H"
#include "boundBox.H"
#include "addToRunTimeSelectionTable.H"
#include <algorithm>

namespace Foam
{
    defineTypeNameAndDebug(depositionFunctionObject, 0);
    addToRunTimeSelectionTable
    (
        cloudFunctionObject,
        depositionFunctionObject,
        dictionary
    );
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::depositionFunctionObject::region
Foam::depositionFunctionObject::readRegion
(
    const word& name,
    const dictionary& dict
) const
{
    typedef particlePatchInteraction::interactionType interactionType;
    checkKeys(dict, {"patch", "faceZone", "box"});
    const fvMesh& mesh = cloud_.fluid.mesh();
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();

    const word patchName(dict.get<word>("patch"));
    const label patchi = pbm.findPatchID(patchName);
    if (patchi < 0 || cloud_.patches.type(patchi) != interactionType::stick)
    {
        wordList stick;
        for (const label i : stickPatches_)
        {
            stick.append(pbm[i].name());
        }
        FatalIOErrorInFunction(dict)
            << "Entry 'patch' in " << dict.name() << ": '" << patchName
            << "' is " << (patchi < 0 ? "not a patch of the mesh" : "not a"
            " stick patch") << "; the stick patches are "
            << flatOutput(stick) << exit(FatalIOError);
    }
    if (dict.found("faceZone") == dict.found("box"))
    {
        FatalIOErrorInFunction(dict)
            << "Region '" << name << "' in " << dict.name() << " needs"
            << " exactly one of 'faceZone <name>;' and 'box (min) (max);'"
            << exit(FatalIOError);
    }

    const polyPatch& pp = pbm[patchi];
    DynamicList<label> faces;
    word key("box");
    if (dict.found("faceZone"))
    {
        key = "faceZone";
        const word zoneName(dict.get<word>("faceZone"));
        const label zonei = mesh.faceZones().findZoneID(zoneName);
        if (zonei < 0)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'faceZone' in " << dict.name() << ": '" << zoneName
                << "' is not a face zone of the mesh; its zones are "
                << flatOutput(mesh.faceZones().names()) << exit(FatalIOError);
        }
        for (const label facei : mesh.faceZones()[zonei])
        {
            if (pp.whichFace(facei) >= 0 && pp.whichFace(facei) < pp.size())
            {
                faces.append(pp.whichFace(facei));
            }
        }
        std::sort(faces.begin(), faces.end());
    }
    else
    {
        const boundBox box(dict.get<boundBox>("box"));
        if (!box.valid())
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'box' in " << dict.name() << " is " << box
                << ": its min must not exceed its max in any direction"
                << exit(FatalIOError);
        }
        const vectorField Cf(pp.faceCentres());
        forAll(Cf, facei)
        {
            if (box.contains(Cf[facei]))
            {
                faces.append(facei);
            }
        }
    }
    if (returnReduce(faces.size(), sumOp<label>()) == 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in " << dict.name() << " (region '"
            << name << "') holds no face of patch " << patchName
            << exit(FatalIOError);
    }
    return {name, patchi, labelList(faces)};
}


Foam::label Foam::depositionFunctionObject::patchSum
(
    const volScalarField& perFace,
    const label patchi,
    const labelList* faces
) const
{
    const scalarField& values = perFace.boundaryField()[patchi];
    scalar n = 0;
    if (faces)
    {
        for (const label facei : *faces)
        {
            n += values[facei];
        }
    }
    else
    {
        n = sum(values);
    }
    // Counts of whole particles: exact in a double below 2^53
    return label(returnReduce(n, sumOp<scalar>()) + 0.5);
}


void Foam::depositionFunctionObject::openFiles()
{
    const Cloud<emParticle>& particles = cloud_.particles;
    const Time& time = particles.db().time();
    const polyBoundaryMesh& pbm = cloud_.fluid.mesh().boundaryMesh();
    const fileName dir
    (
        time.globalPath()/"postProcessing"/particles.name()/time.timeName()
    );
    mkDir(dir);

    counts_.reset(new OFstream(dir/"deposition.csv"));
    counts_().precision(12);
    OFstream& os = counts_();
    os  << "t,introduced,inFlight,deposited,escaped,lost";
    for (const label patchi : stickPatches_)
    {
        os  << ",deposited_" << pbm[patchi].name();
    }
    for (const region& r : regions_)
    {
        os  << ",region_" << r.name;
    }
    for (const label patchi : escapePatches_)
    {
        os  << ",escaped_" << pbm[patchi].name();
    }
    os  << nl;

    if (writeLandings_)
    {
        landings_.reset(new OFstream(dir/"landings.csv"));
        landings_().precision(15);
        landings_() << "id,t,x,y,z,Ux,Uy,Uz,patch" << nl;
        escapes_.reset(new OFstream(dir/"escapes.csv"));
        escapes_().precision(15);
        escapes_() << "id,t,x,y,z,Ux,Uy,Uz,patch" << nl;
    }
}


void Foam::depositionFunctionObject::writeCounts()
{
    const Time& time = cloud_.particles.db().time();
    const label inFlight =
        returnReduce(cloud_.particles.size(), sumOp<label>());
    const volScalarField& deposited = cloud_.patches.depositedNumber();
    const volScalarField& escaped = cloud_.patches.escapedNumber();

    labelList perStick(stickPatches_.size());
    label nDeposited = 0;
    forAll(stickPatches_, i)
    {
        perStick[i] = patchSum(deposited, stickPatches_[i]);
        nDeposited += perStick[i];
    }
    labelList perRegion(regions_.size());
    forAll(regions_, i)
    {
        perRegion[i] =
            patchSum(deposited, regions_[i].patch, &regions_[i].faces);
    }
    labelList perEscape(escapePatches_.size());
    label nEscaped = 0;
    forAll(escapePatches_, i)
    {
        perEscape[i] = patchSum(escaped, escapePatches_[i]);
        nEscaped += perEscape[i];
    }

    if (!Pstream::master())
    {
        return;
    }
    OFstream& os = counts_();
    os  << time.value() << ',' << introduced() << ',' << inFlight << ','
        << nDeposited << ',' << nEscaped << ','
        << introduced() - inFlight - nDeposited - nEscaped;
    for (const labelList* counts : {&perStick, &perRegion, &perEscape})
    {
        for (const label n : *counts)
        {
            os  << ',' << n;
        }
    }
    os  << endl;
}


void Foam::depositionFunctionObject::writeRecords
(
    const DynamicList<particlePatchInteraction::landing>& mine,
    autoPtr<OFstream>& file
) const
{
    if (returnReduce(mine.size(), sumOp<label>()) == 0)
    {
        return;
    }
    // The step's landings in the order of id: the same on any number of
    // processors (the times of a step's landings differ by round-off)
    List<particlePatchInteraction::landing> all(masterGather(mine));
    if (!Pstream::master())
    {
        return;
    }
    std::sort
    (
        all.begin(), all.end(),
        [](const particlePatchInteraction::landing& a,
           const particlePatchInteraction::landing& b)
        {
            return a.id < b.id;
        }
    );
    const polyBoundaryMesh& pbm = cloud_.fluid.mesh().boundaryMesh();
    OFstream& os = file();
    for (const particlePatchInteraction::landing& l : all)
    {
        os  << l.id << ',' << l.t << ',' << l.x.x() << ',' << l.x.y() << ','
            << l.x.z() << ',' << l.U.x() << ',' << l.U.y() << ','
            << l.U.z() << ',' << pbm[l.patch].name() << nl;
    }
    os.flush();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::depositionFunctionObject::depositionFunctionObject
(
    const context& cloud,
    const dictionary& dict
)
:
    cloudFunctionObject(cloud),
    interval_(readWholeInRange(dict, "interval", 1, labelMax, 1)),
    writeLandings_(readYesNo(dict, "landings", true)),
    stickPatches_(),
    escapePatches_(),
    regions_()
{
    checkKeys(dict, {"interval", "landings", "regions"});
    typedef particlePatchInteraction::interactionType interactionType;
    const polyBoundaryMesh& pbm = cloud.fluid.mesh().boundaryMesh();
    DynamicList<label> stick, escape;
    for (label patchi = 0; patchi < pbm.nNonProcessor(); ++patchi)
    {
        if (cloud.patches.type(patchi) == interactionType::stick)
        {
            stick.append(patchi);
        }
        else if (cloud.patches.type(patchi) == interactionType::escape)
        {
            escape.append(patchi);
        }
    }
    stickPatches_.transfer(stick);
    escapePatches_.transfer(escape);

    const dictionary* regions = dict.findDict("regions");
    if (regions)
    {
        for (const entry& e : *regions)
        {
            if (!e.isDict())
            {
                FatalIOErrorInFunction(*regions)
                    << "Entry '" << e.keyword() << "' in " << regions->name()
                    << " is not a dictionary: write { patch <stick patch>;"
                    << " faceZone <name>; } or { patch <stick patch>; box"
                    << " (min) (max); }" << exit(FatalIOError);
            }
            regions_.append(readRegion(e.keyword(), e.dict()));
        }
    }
    if (writeLandings_)
    {
        cloud.patches.recordLandings();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::depositionFunctionObject::report()
{
    const fvMesh& mesh = cloud_.fluid.mesh();
    Info<< "Deposition: counts every " << interval_ << " steps"
        << (writeLandings_ ? ", each landing recorded" : "") << nl;
    for (const region& r : regions_)
    {
        scalar area = 0;
        for (const label facei : r.faces)
        {
            area += mesh.magSf().boundaryField()[r.patch][facei];
        }
        Info<< "    region " << r.name << ": "
            << returnReduce(r.faces.size(), sumOp<label>()) << " faces of "
            << mesh.boundaryMesh()[r.patch].name() << ", "
            << returnReduce(area, sumOp<scalar>()) << " m^2" << nl;
    }
}


void Foam::depositionFunctionObject::atStart()
{
    if (Pstream::master())
    {
        openFiles();
    }
    writeCounts();
}


void Foam::depositionFunctionObject::postMove()
{
    if (writeLandings_)
    {
        writeRecords(cloud_.patches.takeLandings(), landings_);
        writeRecords(cloud_.patches.takeEscapes(), escapes_);
    }
    if (cloud_.particles.db().time().timeIndex() % interval_ == 0)
    {
        writeCounts();
    }
}


// ************************************************************************* //
