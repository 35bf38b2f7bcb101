/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "emParticleCloud.H"
#include "particleInjection.H"
#include "cloudTimeState.H"
#include "initialOverlaps.H"
#include "initialCloud.H"
#include "parallelReinsertion.H"
#include "checkedRead.H"
#include "particleProperties.H"
#include "cellOrder.H"
#include "moveParticles.H"
#include "IOPosition.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The cloud properties, every top-level key checked first: the cloud's
//  own, the motion's, the fields' and the function objects' dictionaries
//  (the keys inside each are checked by the class that reads it)
const Foam::IOdictionary& checkedProperties(const Foam::IOdictionary& dict)
{
    Foam::wordList valid
    ({
        "motion", "integration", "coupling", "forces", "pairInteractions",
        "electricField", "magneticField", "initialParticles",
        "patchInteraction", "writeForces", "fluidVelocity", "tracking",
        "injectors", "initialOverlaps"
    });
    valid.append
    (
        Foam::cloudFunctionObject::dictionaryConstructorTablePtr_
            ->sortedToc()
    );
    Foam::checkKeys(dict, valid);
    return dict;
}

enum class trackingMode { lazy, always };

const Foam::Enum<trackingMode> trackingModeNames
({
    { trackingMode::lazy, "lazy" },
    { trackingMode::always, "always" },
});

} // End anonymous namespace


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::emParticleCloud::createParticles()
{
    const cloudSource source = currentCloudSource(*this);
    const fileName dir
    (
        mesh_.time().timeName()/cloud::prefix/name()
    );
    if (source == cloudSource::inject)
    {
        injectInitialParticles
        (
            *this, mesh_, properties_.subDict("initialParticles"),
            particleProperties::cloudContrast(properties_)
        );
        checkInitialOverlaps
        (
            *this, mesh_, patchInteraction_.periodicDirections(),
            properties_.objectPath(), readInitialOverlapsMode(properties_)
        );
        Info<< "Cloud " << name() << ": injected " << nTotal()
            << " particles from " << properties_.name() << endl;
        return;
    }

    if (source == cloudSource::initial)
    {
        readPositionsFormat(*this);
    }
    emParticle::readFields
    (
        *this, particleProperties::cloudContrast(properties_)
    );
    checkCloudCount(*this);
    if (source == cloudSource::restart)
    {
        Info<< "Cloud " << name() << ": read " << nTotal()
            << " particles from time " << mesh_.time().timeName()
            << " (" << dir << ", " << describeCloudFiles(*this).c_str()
            << ")" << endl;
        return;
    }

    checkInitialCloud
    (
        *this, mesh_, patchInteraction_.periodicDirections(), properties_
    );
    Info<< "Cloud " << name() << ": read the initial cloud of "
        << nTotal() << " particles from " << dir << " ("
        << describeCloudFiles(*this).c_str() << "); checked as a particle"
        << " list is (radius, density, charge, gamma, species, beta, unique"
        << " ids,"
        << " no overlaps); initialParticles is not read" << endl;
}


void Foam::emParticleCloud::describe() const
{
    Info<< "Cloud " << name() << ": ";
    motion_->describe(Info);
    Info<< ", " << exchange_.couplingName() << " coupling" << nl;
    motion_->describeEffects(Info);
    injectors_->describe(Info);
    if (fastCells_.valid())
    {
        Info<< "    tracking lazy: "
            << returnReduce(fastCells_->nConvex(), sumOp<label>()) << " of "
            << returnReduce(mesh_.nCells(), sumOp<label>())
            << " cells planar and convex (a move inside one is not tracked; "
            << returnReduce(fastCells_->nBoxes(), sumOp<label>())
            << " of them axis-aligned boxes)" << nl;
    }
    else
    {
        Info<< "    tracking always" << nl;
    }
    Info<< flush;
}


// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * //

namespace Foam
{
    defineDebugSwitchWithName(emParticleCloud, "emParticleCloud", 0);
    registerDebugSwitchWithName
    (
        emParticleCloud, emParticleCloud, "emParticleCloud"
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::emParticleCloud::emParticleCloud
(
    incompressibleFluid& fluid,
    const word& cloudName
)
:
    Cloud<emParticle>
    (
        checkCloudMesh(fluid.mesh(), cloudName), cloudName, false
    ),
    mesh_(fluid.mesh()),
    fluid_(fluid),
    properties_
    (
        IOobject
        (
            cloudName + "Properties",
            mesh_.time().constant(),
            mesh_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    patchInteraction_
    (
        mesh_,
        checkedProperties(properties_).subDict("patchInteraction")
    ),
    fields_(mesh_, properties_),
    exchange_(fluid, properties_),
    motion_(),
    functions_(),
    injectors_(),
    fastCells_(),
    moveSpace_(),
    nLazyMoves_(0),
    nCellTests_(0),
    movedDescents_(0),
    movedSize_(-1),
    nOrderChecks_(0),
    checkedDescents_(0)
{
    // Build the geometry the particles use lazily on every processor now:
    // the cell-centre field exchanges processor-patch values, and a
    // processor without particles would otherwise miss the exchange
    (void)mesh_.C();
    (void)mesh_.cellCells();

    // ... and the cells' faces, which tracking needs at the first face a
    // particle crosses (a particle list builds them when it locates its
    // particles, a cloud read from a time does not): built here, in the
    // set-up, not inside the first step (0.1-0.5 s at 1e5 cells)
    (void)mesh_.cells();

    // ... and the faces' tet base points (the decomposition tracking and
    // convexCells::tetHolding use), about 0.02 s at 1.3e5 cells, in the
    // set-up rather than at the first track
    (void)mesh_.tetBasePtIs();

    if
    (
        readChoice
        (
            properties_, "tracking", trackingModeNames, trackingMode::lazy
        )
     == trackingMode::lazy
    )
    {
        fastCells_.reset(new convexCells(mesh_));
    }

    createParticles();
    if
    (
        currentCloudSource(*this) != cloudSource::restart
     && cellOrderDescents(*this) > 0
    )
    {
        // In cell order from the first step (emPlaceParticles writes it
        // so); a restart keeps the written order, the continuous run's
        sortByCell(*this);
    }
    injectors_.reset
    (
        new particleInjectorList(*this, fluid_.U(), properties_)
    );
    motion_ = particleMotion::New
    (
        properties_,
        {*this, fluid_, fields_, patchInteraction_, exchange_, fastCells_.get()}
    );
    functions_.reset
    (
        new cloudFunctionObjectList
        (
            {
                *this, fluid_, fields_, *motion_, properties_,
                patchInteraction_, *injectors_
            }
        )
    );
    describe();
    functions_->report();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::emParticleCloud::start()
{
    // ParaView's reader reads 'positions': a start time that holds only
    // 'coordinates' (decomposePar writes no other) shows no particles.
    // Written here, after every input was checked, as the run writes it
    const fileName dir(mesh_.time().timePath()/cloud::prefix/name());
    if
    (
        size()
     && particle::writeLagrangianPositions
     && isFile(dir/"coordinates")
     && !isFile(dir/"positions")
    )
    {
        IOPosition<Cloud<emParticle>> positions
        (
            *this, cloud::geometryType::POSITIONS
        );
        positions.write();
        Pout<< "Cloud " << name() << ": wrote " << (dir/"positions")
            << " (ParaView reads it) beside the coordinates" << endl;
    }
    functions_->atStart();
}


void Foam::emParticleCloud::beginStep()
{
    // The count of the last move, if the list is still the one it
    // left (only a removal changes it until here: deposits at surfaces);
    // else a pass of its own. The count is exact either way, so that a
    // restarted run sorts at the same steps
    const bool counted = movedSize_ >= 0 && movedSize_ == size();
    movedSize_ = -1;
    if (debug && counted)
    {
        const label passed = cellOrderDescents(*this);
        if (passed != movedDescents_)
        {
            FatalErrorInFunction
                << "The move counted " << movedDescents_ << " cell-order"
                << " descents of " << size() << " particles, a pass "
                << passed << abort(FatalError);
        }
        ++nOrderChecks_;
        checkedDescents_ += passed;
    }
    keepInCellOrder
    (
        *this, counted ? movedDescents_ : cellOrderDescents(*this)
    );
    motion_->beginStep();
}


Foam::emParticleCloud::iterationChange
Foam::emParticleCloud::solveParticles()
{
    return motion_->solve();
}


void Foam::emParticleCloud::endStep()
{
    const scalar dt = mesh_.time().deltaTValue();
    emParticle::trackingData td
    (
        *this, patchInteraction_, false, fastCells_.get()
    );
    // One pass over the cloud (moveParticles.H): each particle's tracking
    // velocities set as the move reaches it, the cell order of the
    // particles kept counted on the way (then the re-inserted ones')
    motion_->acceptStep();
    cellOrderCount order;
    moveParticles(*this, td, dt, motion_.get(), order, moveSpace_);
    if (Pstream::parRun())
    {
        reinsertPending(*this, patchInteraction_, dt, order);
    }
    movedDescents_ = order.descents();
    movedSize_ = size();
    nLazyMoves_ += td.lazyMoves;
    nCellTests_ += td.cellTests;
    patchInteraction_.depositAtSurface(*this);

    // The particles due by the end of this accepted step (not at its
    // start: a rejected attempt, retried with a smaller dt, would have
    // added particles due by a later time); they take the next step with
    // the others
    injectors_->inject(*this);
    functions_->postMove();
}


void Foam::emParticleCloud::evolve()
{
    beginStep();
    solveParticles();
    endStep();
}


bool Foam::emParticleCloud::writeObject
(
    IOstream::streamFormat fmt,
    IOstream::versionNumber ver,
    IOstream::compressionType cmp,
    const bool valid
) const
{
    // The lag is a cache of the tracking, not state: written and
    // continued alike, a restart equals the continuous run bit for bit
    for (emParticle& p : const_cast<emParticleCloud&>(*this))
    {
        p.settle(fastCells_.get());
    }
    const bool ok = Cloud<emParticle>::writeObject(fmt, ver, cmp, valid);
    motion_->writeFields(*this);
    injectors_->write(*this);
    writeCloudState(*this);
    return ok;
}


void Foam::emParticleCloud::info() const
{
    Info<< "Cloud " << name() << ": " << nTotal() << " particles, "
        << returnReduce(patchInteraction_.nEscaped(), sumOp<label>())
        << " escaped, " << patchInteraction_.nDeposited() << " deposited, "
        << returnReduce(patchInteraction_.nReinserted(), sumOp<label>())
        << " re-inserted";
    if (injectors_->size())
    {
        Info<< ", " << injectors_->nIntroduced() << " introduced, "
            << injectors_->nRefused() << " refused";
    }
    motion_->info(Info);
    if (debug)
    {
        Info<< ", cell order checked in "
            << returnReduce(nOrderChecks_, minOp<label>()) << " steps ("
            << returnReduce(checkedDescents_, sumOp<label>())
            << " descents), " << returnReduce(nLazyMoves_, sumOp<label>())
            << " lazy moves, " << returnReduce(nCellTests_, sumOp<label>())
            << " in-cell tests";
    }
    Info<< endl;
}


// ************************************************************************* //
