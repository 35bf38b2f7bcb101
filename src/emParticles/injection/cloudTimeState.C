/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "cloudTimeState.H"
#include "IOdictionary.H"
#include "localIOdictionary.H"
#include "OSspecific.H"
#include "Time.H"
#include "IFstream.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

const Foam::word stateName("cloudState");

Foam::IOobject stateIO
(
    const Foam::objectRegistry& db,
    const Foam::word& cloudName,
    const Foam::IOobject::readOption r
)
{
    using namespace Foam;
    return IOobject
    (
        stateName,
        db.time().timeName(),
        "uniform"/cloud::prefix/cloudName,
        db,
        r,
        IOobject::NO_WRITE,
        false
    );
}


Foam::IOobject stateIO
(
    const Foam::Cloud<Foam::emParticle>& cloud,
    const Foam::IOobject::readOption r
)
{
    return stateIO(cloud.db(), cloud.name(), r);
}


//- An entry of the mesh signature as text, e.g. "128000" or "(0 0 0)"
std::string entryText(const Foam::dictionary& d, const Foam::word& key)
{
    using namespace Foam;
    OStringStream os;
    os.precision(12);
    if (key == "nCells")
    {
        os << d.get<label>(key);
    }
    else if (key == "bounds")
    {
        os << d.get<boundBox>(key);
    }
    else if (key == "meanCellCentre")
    {
        os << d.get<vector>(key);
    }
    else
    {
        os << d.get<scalar>(key);
    }
    return os.str();
}


//- What the marker records of a mesh: the same on any decomposition of it
//  (to round-off of the sums)
Foam::dictionary meshSignature(const Foam::polyMesh& mesh)
{
    using namespace Foam;
    const label n = returnReduce(mesh.nCells(), sumOp<label>());
    const vectorField& C = mesh.cellCentres();
    vector mean(gSum(C)/max(n, 1));
    scalar spread = 0;
    forAll(C, i)
    {
        spread += magSqr(C[i] - mean);
    }
    reduce(spread, sumOp<scalar>());
    dictionary d;
    d.add("nCells", n);
    d.add("bounds", mesh.bounds());
    d.add("meanCellCentre", mean);
    d.add("cellCentreSpread", Foam::sqrt(spread/max(n, 1)));
    return d;
}


Foam::fileName uniformDir(const Foam::Cloud<Foam::emParticle>& cloud)
{
    return
        cloud.db().time().timePath()/"uniform"/Foam::cloud::prefix
       /cloud.name();
}


void stopIncomplete
(
    const Foam::Cloud<Foam::emParticle>& cloud,
    const std::string& why
)
{
    using namespace Foam;
    FatalErrorInFunction
        << "Time " << cloud.db().time().timeName() << " of "
        << cloud.db().time().globalPath() << " holds an incomplete cloud '"
        << cloud.name() << "': " << why.c_str() << nl
        << "    The application that wrote it was interrupted while writing,"
        << " or its files were edited. Remove the time folder (in every"
        << " processor* folder of a decomposed case) and restart from the"
        << " time before it; at the start time, run emPlaceParticles again."
        << exit(FatalError);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

const Foam::word Foam::cloudWriterSolver("emParticleFoam");
const Foam::word Foam::cloudWriterPlacement("emPlaceParticles");


Foam::cloudSource Foam::currentCloudSource(const Cloud<emParticle>& cloud)
{
    const fileName uniform(uniformDir(cloud));
    const bool written =
        returnReduce(isFile(uniform/"cloudProperties"), orOp<bool>());
    if (!written)
    {
        const fileName dir
        (
            cloud.db().time().timePath()/cloud::prefix/cloud.name()
        );
        const bool found = returnReduce
        (
            isFile(dir/"positions") || isFile(dir/"coordinates"),
            orOp<bool>()
        );
        return found ? cloudSource::initial : cloudSource::inject;
    }
    if (!returnReduce(isFile(uniform/stateName), andOp<bool>()))
    {
        stopIncomplete
        (
            cloud,
            "no " + (uniform/stateName) + ", the marker written last"
        );
    }

    // The same writer on every processor (decomposePar copies the marker)
    const IOdictionary state(stateIO(cloud, IOobject::MUST_READ));
    const word writer
    (
        state.getOrDefault<word>("writtenBy", cloudWriterSolver)
    );
    const bool placed =
        returnReduce(writer == cloudWriterPlacement, orOp<bool>());
    return placed ? cloudSource::initial : cloudSource::restart;
}


std::string Foam::describeCloudFiles(const Cloud<emParticle>& cloud)
{
    const fileName dir
    (
        cloud.db().time().timePath()/cloud::prefix/cloud.name()
    );
    std::string format("no positions on this processor");
    for (const word file : {"coordinates", "positions"})
    {
        if (isFile(dir/file))
        {
            IFstream is(dir/file);
            IOobject io(file, cloud.db().time().timeName(), cloud.db());
            if (io.readHeader(is))
            {
                format = IOstream::formatNames[is.format()];
                break;
            }
        }
    }

    IOobject io(stateIO(cloud, IOobject::MUST_READ));
    std::string writer("written by another tool (no marker)");
    if (io.typeHeaderOk<IOdictionary>(true))
    {
        const IOdictionary state(io);
        writer =
            "written by "
          + state.getOrDefault<word>("writtenBy", cloudWriterSolver);
    }
    return format + ", " + writer;
}


const Foam::polyMesh& Foam::checkCloudMesh
(
    const polyMesh& mesh,
    const word& cloudName
)
{
    IOobject io(stateIO(mesh, cloudName, IOobject::MUST_READ));
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        return mesh;    // no cloud, or one without a marker
    }
    const IOdictionary state(io);
    const dictionary* written = state.findDict("mesh");
    if (!written)
    {
        return mesh;    // a marker written before it recorded the mesh
    }
    const dictionary here(meshSignature(mesh));
    const scalar L = max(mag(mesh.bounds().span()), VSMALL);

    // Which entry differs: sums over processors agree to round-off
    const scalar tol = 1e-9*L;
    auto differs = [&](const word& key) -> bool
    {
        if (key == "nCells")
        {
            return written->get<label>(key) != here.get<label>(key);
        }
        if (key == "bounds")
        {
            const boundBox a(written->get<boundBox>(key));
            const boundBox b(here.get<boundBox>(key));
            return mag(a.min() - b.min()) + mag(a.max() - b.max()) > tol;
        }
        if (key == "meanCellCentre")
        {
            return mag(written->get<vector>(key) - here.get<vector>(key)) > tol;
        }
        return mag(written->get<scalar>(key) - here.get<scalar>(key)) > tol;
    };
    word entry;
    for
    (
        const word key
      : {"nCells", "bounds", "meanCellCentre", "cellCentreSpread"}
    )
    {
        if (differs(key))
        {
            entry = key;
            break;
        }
    }
    if (!entry.empty())
    {
        FatalErrorInFunction
            << "The cloud '" << cloudName << "' of time "
            << mesh.time().timeName() << " was written on another mesh: "
            << state.objectPath() << " records mesh { " << entry << ' '
            << entryText(*written, entry).c_str() << "; } where the case's"
            << " mesh has " << entryText(here, entry).c_str() << "." << nl
            << "    Particle positions are stored relative to the cells of"
            << " the mesh they were written on (valid: the same mesh, any"
            << " decomposition of it). After changing the mesh, run"
            << " emPlaceParticles again for the start time, or restart from"
            << " a time written on this mesh." << exit(FatalError);
    }
    return mesh;
}


void Foam::checkCloudCount(const Cloud<emParticle>& cloud)
{
    IOobject io(stateIO(cloud, IOobject::MUST_READ));
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        return;     // an initial cloud (emPlaceParticles): nothing to check
    }
    // Each processor's own count: an IOdictionary is global, read by the
    // master only, and would give every processor the master's count
    const localIOdictionary state(io);
    const label n = state.get<label>("nParticles");

    // emPlaceParticles counts the whole cloud (serial, copied by decomposePar
    // to every processor, or in parallel), a run the particles of each
    // processor. A run's marker checks this processor's particles where
    // this processor of this decomposition wrote it; where decomposePar or
    // reconstructPar copied it (one marker for every processor, or processor
    // 0's for the reconstructed case) it checks the whole cloud's count
    const bool whole =
        state.getOrDefault<word>("writtenBy", cloudWriterSolver)
     == cloudWriterPlacement;
    const bool own = returnReduce
    (
        !whole
     && state.getOrDefault<label>("processor", Pstream::myProcNo())
     == Pstream::myProcNo()
     && state.getOrDefault<label>("nProcessors", Pstream::nProcs())
     == Pstream::nProcs(),
        andOp<bool>()
    );
    const label expected =
        own || whole ? n : state.getOrDefault<label>("nParticlesTotal", n);
    const label have =
        own ? cloud.size() : returnReduce(cloud.size(), sumOp<label>());
    if (returnReduce(expected != have, orOp<bool>()))
    {
        stopIncomplete
        (
            cloud,
            "it holds " + Foam::name(have) + " particles"
          + (own ? std::string() : std::string(" over all processors"))
          + " where " + state.objectPath() + " says "
          + Foam::name(expected)
        );
    }
}


void Foam::writeCloudState
(
    const Cloud<emParticle>& cloud,
    const word& writtenBy
)
{
    IOdictionary state(stateIO(cloud, IOobject::NO_READ));
    // emPlaceParticles counts the whole cloud, in parallel too (as the
    // marker decomposePar copies of a serial placement), a run its own
    state.add
    (
        "nParticles",
        writtenBy == cloudWriterPlacement
      ? returnReduce(cloud.size(), sumOp<label>())
      : cloud.size()
    );
    // Which processor of which decomposition wrote it, and the whole
    // cloud's count: what a marker copied by decomposePar or reconstructPar
    // checks (checkCloudCount)
    state.add("nParticlesTotal", returnReduce(cloud.size(), sumOp<label>()));
    state.add("processor", Pstream::myProcNo());
    state.add("nProcessors", Pstream::nProcs());
    state.add("writtenBy", writtenBy);
    state.add("mesh", meshSignature(cloud.pMesh()));
    state.regIOobject::writeObject
    (
        IOstream::ASCII,
        IOstream::currentVersion,
        IOstream::UNCOMPRESSED,
        true
    );
}


// ************************************************************************* //
