/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "emParticleCloud.H"
#include "particleProperties.H"
#include "particleCells.H"
#include "dragParticleForce.H"
#include "eigenVector.H"
#include "parityRatio.H"
#include "checkedRead.H"
#include "fvMesh.H"
#include "OSspecific.H"
#include "ListListOps.H"
#include "Map.H"
#include "indexedOctree.H"
#include "treeDataCell.H"
#include <ctime>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::emParticleCloud::motionType>
Foam::emParticleCloud::motionTypeNames
({
    { motionType::tracer, "tracer" },
    { motionType::ballistic, "ballistic" },
    { motionType::dynamic, "dynamic" },
});


const Foam::Enum<Foam::emParticleCloud::couplingType>
Foam::emParticleCloud::couplingTypeNames
({
    { couplingType::oneWay, "oneWay" },
    { couplingType::twoWay, "twoWay" },
});


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

bool Foam::emParticleCloud::readFromTime() const
{
    const fileName dir
    (
        mesh_.time().timePath()/cloud::prefix/name()
    );
    return returnReduce
    (
        isFile(dir/"positions") || isFile(dir/"coordinates"),
        orOp<bool>()
    );
}


void Foam::emParticleCloud::injectInitialParticles(const dictionary& dict)
{
    const List<dictionary> entries(dict.get<List<dictionary>>("particles"));

    forAll(entries, i)
    {
        dictionary pdict(dict);
        pdict.remove("particles");
        pdict.merge(entries[i]);
        pdict.name() = dict.name() + "/particles[" + Foam::name(i) + "]";

        const particleProperties props(pdict);
        const vector position = pdict.get<vector>("position");
        const label celli = mesh_.findCell(position);

        if (returnReduce(celli, maxOp<label>()) < 0)
        {
            FatalIOErrorInFunction(pdict)
                << "Particle " << i << " of " << dict.name()
                << " has position " << position
                << ", which is outside the mesh" << exit(FatalIOError);
        }

        // Of the processors holding the position, the lowest adds it
        const label owner =
            returnReduce(celli >= 0 ? Pstream::myProcNo() : Pstream::nProcs(),
                minOp<label>());

        if (owner == Pstream::myProcNo())
        {
            addParticle
            (
                new emParticle
                (
                    mesh_, position, celli, pdict.get<vector>("U"),
                    props.R, props.rho, props.Q, props.gamma, props.c, i
                )
            );
        }
    }
}


void Foam::emParticleCloud::checkOverlaps() const
{
    // Over the particles gathered on the master: initial clouds only
    const label me = Pstream::myProcNo();
    List<List<vector>> centres(Pstream::nProcs());
    List<scalarList> radii(Pstream::nProcs());
    List<labelList> ids(Pstream::nProcs());
    centres[me].setSize(size());
    radii[me].setSize(size());
    ids[me].setSize(size());
    label n = 0;
    for (const emParticle& p : *this)
    {
        centres[me][n] = p.position();
        radii[me][n] = p.R();
        ids[me][n] = p.id();
        ++n;
    }
    Pstream::gatherList(centres);
    Pstream::gatherList(radii);
    Pstream::gatherList(ids);

    // Minimum image across the periodic (cyclic, reinsert) directions when
    // the mesh fills its bounding box
    const boundBox& bb = mesh_.bounds();
    const bool boxMesh =
        mag(gSum(mesh_.V()) - bb.volume()) <= 1e-9*bb.volume();
    const Vector<bool> periodic =
        boxMesh ? patchInteraction_.periodicDirections()
                : Vector<bool>(false, false, false);

    if (!Pstream::master())
    {
        return;
    }
    const List<vector> x(ListListOps::combine<List<vector>>
        (centres, accessOp<List<vector>>()));
    const scalarList R(ListListOps::combine<scalarList>
        (radii, accessOp<scalarList>()));
    const labelList id(ListListOps::combine<labelList>
        (ids, accessOp<labelList>()));

    const emp::Box box
    (
        toEigen(bb.min()),
        toEigen(bb.max()),
        {periodic.x(), periodic.y(), periodic.z()}
    );
    std::vector<Eigen::Vector3d> xe(x.size());
    scalar Rmax = 0;
    forAll(x, i)
    {
        xe[i] = toEigen(x[i]);
        Rmax = max(Rmax, R[i]);
    }

    label nOverlaps = 0;
    OStringStream pairs;
    auto visit = [&](const int i, const int j, const Eigen::Vector3d& rij)
    {
        const scalar d = rij.norm();
        if (d < R[i] + R[j] && nOverlaps++ < 10)
        {
            pairs<< "    particles " << id[i] << " and " << id[j]
                << ": distance " << d << " < R_i + R_j = " << R[i] + R[j]
                << nl;
        }
    };
    const scalar range = max(2*Rmax, SMALL);
    bool searched = false;
    if (x.size() > 1000)
    {
        try
        {
            emp::NeighbourSearch search(box, range, 0);
            search.build(xe);
            search.forEachPair(xe, visit);
            searched = true;
        }
        catch (const std::invalid_argument&)
        {
            // A periodic box shorter than 3 ranges: the direct sum below
        }
    }
    if (!searched)
    {
        emp::forEachPairDirect(box, range, xe, visit);
    }

    if (nOverlaps)
    {
        FatalIOErrorInFunction(properties_)
            << nOverlaps << " overlapping pairs of initial particles in "
            << properties_.objectPath() << nl << pairs.str()
            << exit(FatalIOError);
    }
}


void Foam::emParticleCloud::readIntegrationControls()
{
    if (motion_ != motionType::dynamic)
    {
        return;
    }
    const dictionary& dict = properties_.subDict("integration");
    controls_.phi = readInRange(dict, "phi", 0, 1);
    controls_.tolerance = readInRange(dict, "tolerance", SMALL*SMALL, 0.1);
    controls_.maxIterations =
        label(readInRange(dict, "maxIterations", 1, labelMax));
    controls_.subSteps = label(readInRange(dict, "subSteps", 1, 1e6, 1));
}


void Foam::emParticleCloud::readPairInteractions()
{
    const dictionary* dictPtr = properties_.findDict("pairInteractions");
    if (!dictPtr || motion_ != motionType::dynamic)
    {
        return;
    }
    const dictionary& dict = *dictPtr;
    withPairs_ = true;

    // Contact
    const dictionary& contact = dict.subDict("contact");
    const word model = contact.get<word>("model");
    try
    {
        pairCoeffs_.contactModel = emp::contactModel(model);
    }
    catch (const std::invalid_argument& err)
    {
        FatalIOErrorInFunction(contact)
            << err.what() << " (" << contact.name() << ")"
            << exit(FatalIOError);
    }
    if (pairCoeffs_.contactModel == emp::ContactModel::overlap)
    {
        pairCoeffs_.overlap.Kp = readPositive(contact, "Kp");
        pairCoeffs_.overlap.pp = readPositive(contact, "pp");
    }
    else if (pairCoeffs_.contactModel == emp::ContactModel::Hertz)
    {
        pairCoeffs_.hertz.Estar = readPositive(contact, "Estar");
    }

    // Friction
    const dictionary* friction = dict.findDict("friction");
    pairCoeffs_.withFriction = friction;
    if (friction)
    {
        pairCoeffs_.friction.Kf = readPositive(*friction, "Kf");
        pairCoeffs_.friction.muS = readInRange(*friction, "muS", 0, 10);
        pairCoeffs_.friction.muD =
            readInRange(*friction, "muD", 0, pairCoeffs_.friction.muS);
        pairCoeffs_.friction.dt = 0;
    }

    // Near field
    const dictionary* nf = dict.findDict("nearField");
    pairCoeffs_.withNearField = nf;
    emp::NearFieldBasis basis = emp::NearFieldBasis::mass;
    if (nf)
    {
        try
        {
            basis = emp::nearFieldBasis(nf->get<word>("basis"));
        }
        catch (const std::invalid_argument& err)
        {
            FatalIOErrorInFunction(*nf)
                << err.what() << " (" << nf->name() << ")"
                << exit(FatalIOError);
        }
        pairCoeffs_.nearField.a1 = readInRange(*nf, "a1", 0, GREAT);
        pairCoeffs_.nearField.beta1 = readInRange(*nf, "beta1", 0, 100);
        pairCoeffs_.nearField.a2 = readInRange(*nf, "a2", 0, GREAT);
        pairCoeffs_.nearField.beta2 = readInRange(*nf, "beta2", 0, 100);
        pairCoeffs_.nearField.cutoff = readPositive(*nf, "cutoff");
    }

    nearFieldBasis_ = basis;
    scalar Rmax = 0;
    for (const emParticle& p : *this)
    {
        Rmax = max(Rmax, p.R());
    }
    reduce(Rmax, maxOp<scalar>());

    // The box and its periodic directions
    const boundBox& bb = mesh_.bounds();
    if (mag(gSum(mesh_.V()) - bb.volume()) > 1e-9*bb.volume())
    {
        FatalIOErrorInFunction(dict)
            << "pairInteractions (" << dict.name() << ") need a mesh that"
            << " fills an axis-aligned box: the cell volumes sum to "
            << gSum(mesh_.V()) << ", the bounding box " << bb << " holds "
            << bb.volume() << exit(FatalIOError);
    }
    const Vector<bool> periodic = patchInteraction_.periodicDirections();

    const scalar range = emp::interactionRange(Rmax, pairCoeffs_);
    const scalar skin = readInRange(dict, "skin", 0, 10, 0.2)*Rmax;
    const label refresh =
        label(readInRange(dict, "refreshInterval", 0, labelMax, 0));
    try
    {
        search_.reset
        (
            new emp::NeighbourSearch
            (
                emp::Box
                (
                    toEigen(bb.min()),
                    toEigen(bb.max()),
                    {periodic.x(), periodic.y(), periodic.z()}
                ),
                max(range, SMALL),
                skin,
                int(refresh)
            )
        );
    }
    catch (const std::invalid_argument& err)
    {
        FatalIOErrorInFunction(dict)
            << "pairInteractions (" << dict.name() << "): " << err.what()
            << exit(FatalIOError);
    }
}


void Foam::emParticleCloud::constructForces()
{
    if (motion_ != motionType::dynamic)
    {
        return;
    }
    const dictionary& dict = properties_.subDict("forces");
    for (const entry& e : dict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << e.keyword() << "' in " << dict.name()
                << " is not a dictionary: write " << e.keyword() << " {}"
                << exit(FatalIOError);
        }
        forces_.append(particleForce::New(e.keyword(), *this, e.dict()));
    }
}


void Foam::emParticleCloud::describeEffects() const
{
    Info<< "Cloud " << name() << ": motion " << motionTypeNames[motion_];
    if (motion_ == motionType::dynamic)
    {
        Info<< ", phi-scheme phi = " << controls_.phi
            << ", tolerance " << controls_.tolerance
            << ", at most " << controls_.maxIterations << " iterations";
        if (controls_.subSteps > 1)
        {
            Info<< ", " << controls_.subSteps << " sub-steps per fluid step";
        }
    }
    Info<< ", " << couplingTypeNames[coupling_] << " coupling" << nl;

    wordList active;
    for (const particleForce& f : forces_)
    {
        Info<< "    force: ";
        f.describe(Info);
        Info<< nl;
        active.append(f.type());
    }
    forAllConstIters(fields_, iter)
    {
        Info<< "    field ";
        iter.val()->describe(Info);
        Info<< nl;
    }

    if (withPairs_)
    {
        const Vector<bool> periodic = patchInteraction_.periodicDirections();
        Info<< "    pair interactions: contact "
            << emp::contactModelName(pairCoeffs_.contactModel)
            << (pairCoeffs_.withFriction ? ", friction" : "")
            << (pairCoeffs_.withNearField ? ", near field" : "")
            << "; neighbour search range " << search_->range()
            << " skin " << search_->skin() << ", periodic ("
            << periodic.x() << ' ' << periodic.y() << ' ' << periodic.z()
            << ")" << nl;
        active.append("pairInteractions");
    }
    Info<< "    not simulated:";
    label nInactive = 0;
    for (const word& name : particleForce::dictionaryConstructorTablePtr_
        ->sortedToc())
    {
        if (!active.found(name))
        {
            Info<< ' ' << name;
            ++nInactive;
        }
    }
    if (!withPairs_)
    {
        Info<< " pairInteractions";
        ++nInactive;
    }
    Info<< (nInactive ? "" : " -") << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::emParticleCloud::emParticleCloud
(
    incompressibleFluid& fluid,
    const word& cloudName
)
:
    Cloud<emParticle>(fluid.mesh(), cloudName, false),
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
    motion_(motionTypeNames.get("motion", properties_)),
    controls_{0.5, 0, 1, 1},
    fields_(),
    forces_(),
    patchInteraction_(mesh_, properties_.subDict("patchInteraction")),
    coupling_
    (
        couplingTypeNames.getOrDefault
        (
            "coupling", properties_, couplingType::oneWay
        )
    ),
    withPairs_(false),
    pairCoeffs_(),
    search_(),
    nearFieldBasis_(emp::NearFieldBasis::mass),
    pairOffset_(0),
    rebuildSearch_(true),
    pairTime_(0),
    maxIterationsUsed_(0),
    nNotConverged_(0),
    trajectoryInterval_(0),
    trajectoryFile_()
{
    // Build the geometry the particles use lazily on every processor now:
    // the cell-centre field exchanges processor-patch values, and a
    // processor without particles would otherwise miss the exchange
    (void)mesh_.C();
    (void)mesh_.cellCells();

    if (const dictionary* dict = properties_.findDict("trajectories"))
    {
        trajectoryInterval_ =
            label(readInRange(*dict, "interval", 1, labelMax));
    }
    readIntegrationControls();
    constructForces();

    if (readFromTime())
    {
        emParticle::readFields(*this);
        Info<< "Cloud " << name() << ": read " << nTotal()
            << " particles from time " << mesh_.time().timeName() << endl;
    }
    else
    {
        injectInitialParticles(properties_.subDict("initialParticles"));
        checkOverlaps();
        Info<< "Cloud " << name() << ": injected " << nTotal()
            << " particles from " << properties_.name() << endl;
    }
    if (coupling_ == couplingType::twoWay && fluid_.prescribed())
    {
        FatalIOErrorInFunction(properties_)
            << "coupling twoWay in " << properties_.name() << " needs a solved"
            << " fluid; constant/transportProperties has flow prescribed"
            << exit(FatalIOError);
    }
    readPairInteractions();
    describeEffects();
    writeTrajectories();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::externalField* Foam::emParticleCloud::externalFieldPtr
(
    const word& dictName
)
{
    if (!fields_.found(dictName))
    {
        const dictionary* dict = properties_.findDict(dictName);
        if (!dict)
        {
            return nullptr;
        }
        fields_.set
        (
            dictName,
            externalField::New(dictName, mesh_, *dict).ptr()
        );
    }
    return fields_[dictName];
}


Foam::externalField& Foam::emParticleCloud::externalFieldRef
(
    const word& dictName,
    const word& user
)
{
    externalField* fieldPtr = externalFieldPtr(dictName);
    if (!fieldPtr)
    {
        FatalIOErrorInFunction(properties_)
            << "The " << user << " force in " << properties_.name()
            << " needs a dictionary '" << dictName << "'"
            << exit(FatalIOError);
    }
    return *fieldPtr;
}


const Foam::particleForce* Foam::emParticleCloud::forcePtr
(
    const word& name
) const
{
    for (const particleForce& f : forces_)
    {
        if (f.type() == name)
        {
            return &f;
        }
    }
    return nullptr;
}


void Foam::emParticleCloud::setTime(const scalar t)
{
    forAllIters(fields_, iter)
    {
        iter.val()->setTime(t);
    }
    for (particleForce& f : forces_)
    {
        f.setTime(t);
    }
}


emp::LinearizedForce Foam::emParticleCloud::linearizedForce
(
    const emParticle& p,
    const vector& x,
    const vector& v,
    const vector& Uf
) const
{
    emp::LinearizedForce F = emp::noForce();

    const particleForceInput in{p, x, v, p.cell(), Uf};
    for (const particleForce& f : forces_)
    {
        f.add(in, F);
    }
    return F;
}


void Foam::emParticleCloud::evaluatePairForces
(
    const std::vector<emp::ParticleState>& s,
    const scalar dt
)
{
    const clock_t started = std::clock();
    const label n = label(s.size());

    if (Pstream::parRun())
    {
        // Every processor gets every particle, in processor order
        const label me = Pstream::myProcNo();
        List<List<vector>> x(Pstream::nProcs()), v(Pstream::nProcs());
        List<scalarList> R(Pstream::nProcs()), w(Pstream::nProcs());
        x[me].setSize(n);
        v[me].setSize(n);
        R[me].setSize(n);
        w[me].setSize(n);
        for (label i = 0; i < n; ++i)
        {
            x[me][i] = toFoam(s[i].r);
            v[me][i] = toFoam(s[i].v);
            R[me][i] = localR_[i];
            w[me][i] = localW_[i];
        }
        Pstream::gatherList(x);
        Pstream::scatterList(x);
        Pstream::gatherList(v);
        Pstream::scatterList(v);
        Pstream::gatherList(R);
        Pstream::scatterList(R);
        Pstream::gatherList(w);
        Pstream::scatterList(w);

        px_.clear();
        pv_.clear();
        pR_.clear();
        pw_.clear();
        forAll(x, proci)
        {
            if (proci == me)
            {
                pairOffset_ = label(px_.size());
            }
            forAll(x[proci], i)
            {
                px_.push_back(toEigen(x[proci][i]));
                pv_.push_back(toEigen(v[proci][i]));
                pR_.push_back(R[proci][i]);
                pw_.push_back(w[proci][i]);
            }
        }
    }
    else
    {
        px_.resize(n);
        pv_.resize(n);
        for (label i = 0; i < n; ++i)
        {
            px_[i] = s[i].r;
            pv_[i] = s[i].v;
        }
        pR_ = localR_;
        pw_ = localW_;
        pairOffset_ = 0;
    }
    pF_.assign(px_.size(), Eigen::Vector3d::Zero());

    pairCoeffs_.friction.dt = dt;
    if (rebuildSearch_)
    {
        search_->build(px_);
        rebuildSearch_ = false;
    }
    else
    {
        search_->update(px_);
    }
    search_->accumulatePairForces
    (
        px_, emp::PairForceOver{pv_, pR_, pw_, pairCoeffs_}, pF_
    );
    pairTime_ += scalar(std::clock() - started)/CLOCKS_PER_SEC;
}


Foam::vector Foam::emParticleCloud::meanFluidVelocity
(
    const volVectorField& U,
    const label i
) const
{
    const labelList& cells = cells_[i];
    if (cells.size() == 1)
    {
        return U[cells[0]];
    }
    vector sum(Zero);
    scalar V = 0;
    for (const label c : cells)
    {
        sum += mesh_.V()[c]*U[c];
        V += mesh_.V()[c];
    }
    return sum/V;
}


void Foam::emParticleCloud::setReverseDrag() const
{
    // Eq. (6.6): f = -F_drag/|Omega_f| per unit volume over the cells inside
    // the particle; particleForce is per unit fluid mass
    volVectorField& f = fluid_.particleForce();
    f.primitiveFieldRef() = Zero;
    const scalar rho = fluid_.rho();
    forAll(cells_, i)
    {
        scalar V = 0;
        for (const label c : cells_[i])
        {
            V += mesh_.V()[c];
        }
        const vector fi = -toFoam(stepDrag_[i])/(rho*V);
        for (const label c : cells_[i])
        {
            f[c] += fi;
        }
    }
    f.correctBoundaryConditions();
}


void Foam::emParticleCloud::beginStep()
{
    if (motion_ != motionType::dynamic)
    {
        return;
    }

    const scalar dt = mesh_.time().deltaTValue();
    const scalar t0 = mesh_.time().value() - dt;
    const volVectorField& U0 = fluid_.U().oldTime();
    const label n = size();

    start_.resize(n);
    F0_.resize(n);
    drag0_.resize(n);
    Uf0_.setSize(n);
    cells_.setSize(n);

    DynamicList<label> work;
    label i = 0;
    for (const emParticle& p : *this)
    {
        start_[i] = {toEigen(p.position()), toEigen(p.U())};
        cellsInsideParticle(mesh_, p.position(), p.R(), p.cell(), work);
        cells_[i] = work;
        ++i;
    }
    end_ = start_;

    if (withPairs_)
    {
        localR_.clear();
        localW_.clear();
        for (const emParticle& p : *this)
        {
            localR_.push_back(p.R());
            localW_.push_back
            (
                pairCoeffs_.withNearField
              ? emp::nearFieldStrength
                (
                    nearFieldBasis_, p.R(), p.mass(), p.Q(), p.c()
                )
              : 1.0
            );
        }
        rebuildSearch_ = rebuildSearch_ || Pstream::parRun();
    }

    // Old-time force F(t) of every particle, Eq. (5.11)
    setTime(t0);
    if (withPairs_)
    {
        evaluatePairForces(start_, dt/controls_.subSteps);
    }
    i = 0;
    for (const emParticle& p : *this)
    {
        Uf0_[i] = meanFluidVelocity(U0, i);
        emp::LinearizedForce F =
            linearizedForce(p, p.position(), p.U(), Uf0_[i]);
        if (withPairs_)
        {
            F.Fexplicit += pF_[pairOffset_ + i];
        }
        F0_[i] = emp::linearizedForce(F, start_[i].v);
        drag0_[i] = F.beta*(F.u - start_[i].v);
        ++i;
    }
}


Foam::emParticleCloud::iterationChange
Foam::emParticleCloud::solveParticles()
{
    iterationChange change{0, 0};
    if (motion_ != motionType::dynamic)
    {
        return change;
    }

    const scalar dt = mesh_.time().deltaTValue();
    const scalar t0 = mesh_.time().value() - dt;
    const label nSub = controls_.subSteps;
    const scalar h = dt/nSub;
    const scalar phi = controls_.phi;
    const volVectorField& U = fluid_.U();
    const label n = size();

    // Fluid velocity over each particle at t + dt (frozen fluid iterate)
    List<vector> Uf1(n);
    for (label i = 0; i < n; ++i)
    {
        Uf1[i] = meanFluidVelocity(U, i);
    }

    std::vector<emp::ParticleState> s(start_), next(start_);
    std::vector<Eigen::Vector3d> F0(F0_), drag0(drag0_), drag1(n);
    std::vector<emp::LinearizedForce> F1(n);
    stepDrag_.assign(n, Eigen::Vector3d::Zero());
    List<const emParticle*> particles(n);
    {
        label i = 0;
        for (const emParticle& p : *this)
        {
            particles[i++] = &p;
        }
    }

    maxIterationsUsed_ = 0;
    nNotConverged_ = 0;

    for (label sub = 0; sub < nSub; ++sub)
    {
        const scalar theta = scalar(sub + 1)/nSub;
        setTime(t0 + (sub + 1)*h);

        // Fixed-point iteration over the nonlinear forces: per particle
        // without pair forces, over the whole cloud with them
        List<bool> converged(n, false);
        label nUnconverged = n;
        label iter = 0;
        bool iterate = true;
        while (iterate && iter++ < controls_.maxIterations)
        {
            if (withPairs_)
            {
                evaluatePairForces(next, h);
            }
            nUnconverged = 0;
            for (label i = 0; i < n; ++i)
            {
                if (converged[i] && !withPairs_)
                {
                    continue;
                }
                const emParticle& p = *particles[i];
                const vector Uf = (1 - theta)*Uf0_[i] + theta*Uf1[i];
                F1[i] = linearizedForce
                (
                    p, toFoam(next[i].r), toFoam(next[i].v), Uf
                );
                if (withPairs_)
                {
                    F1[i].Fexplicit += pF_[pairOffset_ + i];
                }
                const emp::ParticleState trial = emp::particleUpdate
                (
                    s[i], F0[i], F1[i], p.mass(), h, phi
                );
                converged[i] =
                    (trial.v - next[i].v).norm()
                 <= controls_.tolerance
                   *max(trial.v.norm(), s[i].v.norm());
                next[i] = trial;
                if (!converged[i])
                {
                    ++nUnconverged;
                }
            }
            // With pair forces every processor iterates alike (each
            // evaluation exchanges the particles)
            iterate =
                withPairs_
              ? returnReduce(nUnconverged, sumOp<label>()) > 0
              : nUnconverged > 0;
        }
        maxIterationsUsed_ = max(maxIterationsUsed_, iter);
        nNotConverged_ = max(nNotConverged_, nUnconverged);

        // Close the sub-step: drag over it, F(t) of the next
        for (label i = 0; i < n; ++i)
        {
            drag1[i] = F1[i].beta*(F1[i].u - next[i].v);
            stepDrag_[i] += (phi*drag1[i] + (1 - phi)*drag0[i])/nSub;
            F0[i] = emp::linearizedForce(F1[i], next[i].v);
            drag0[i] = drag1[i];
            s[i] = next[i];
        }
    }

    // Change from the previous iterate (iterate 0: the state at t)
    for (label i = 0; i < n; ++i)
    {
        change.change += (s[i].v - end_[i].v).norm();
        change.magnitude += s[i].v.norm();
    }
    end_ = s;

    if (coupling_ == couplingType::twoWay)
    {
        setReverseDrag();
    }

    reduce(change.change, sumOp<scalar>());
    reduce(change.magnitude, sumOp<scalar>());
    return change;
}


void Foam::emParticleCloud::prescribeVelocities()
{
    for (emParticle& p : *this)
    {
        if (motion_ == motionType::tracer)
        {
            p.U() = fluid_.U()[p.cell()];
        }
        p.Ustep() = p.U();
    }
}


void Foam::emParticleCloud::endStep()
{
    const scalar dt = mesh_.time().deltaTValue();
    if (motion_ == motionType::dynamic)
    {
        label i = 0;
        for (emParticle& p : *this)
        {
            p.U() = toFoam(end_[i].v);
            p.Ustep() = toFoam(end_[i].r - start_[i].r)/dt;
            ++i;
        }
    }
    else
    {
        prescribeVelocities();
    }
    emParticle::trackingData td(*this);
    Cloud<emParticle>::move(*this, td, dt);
    if (Pstream::parRun())
    {
        reinsertPending();
    }
    writeTrajectories();
}


void Foam::emParticleCloud::reinsertPending()
{
    typedef particlePatchInteraction::pendingParticle pendingParticle;
    const scalar dt = mesh_.time().deltaTValue();
    const label me = Pstream::myProcNo();

    for (label round = 0; ; ++round)
    {
        // Every processor sees every pending particle
        List<List<pendingParticle>> all(Pstream::nProcs());
        all[me] = patchInteraction_.takePending();
        List<List<point>> x(Pstream::nProcs());
        List<List<vector>> U(Pstream::nProcs()), Us(Pstream::nProcs());
        List<scalarList> data(Pstream::nProcs());
        List<labelList> id(Pstream::nProcs());
        for (const pendingParticle& q : all[me])
        {
            x[me].append(q.x);
            U[me].append(q.U);
            Us[me].append(q.Ustep);
            for (const scalar v : {q.R, q.rho, q.Q, q.gamma, q.c, q.remaining})
            {
                data[me].append(v);
            }
            id[me].append(q.id);
        }
        Pstream::gatherList(x);
        Pstream::scatterList(x);
        Pstream::gatherList(U);
        Pstream::scatterList(U);
        Pstream::gatherList(Us);
        Pstream::scatterList(Us);
        Pstream::gatherList(data);
        Pstream::scatterList(data);
        Pstream::gatherList(id);
        Pstream::scatterList(id);

        label nPending = 0;
        forAll(x, proci)
        {
            nPending += x[proci].size();
        }
        if (nPending == 0)
        {
            return;
        }
        if (round > 100)
        {
            FatalErrorInFunction
                << nPending << " particles still pending re-insertion after "
                << round << " rounds" << exit(FatalError);
        }

        // The lowest processor holding the new position takes the particle
        List<label> cells;
        labelList owner;
        forAll(x, proci)
        {
            forAll(x[proci], i)
            {
                const label celli = mesh_.cellTree().findInside(x[proci][i]);
                cells.append(celli);
                owner.append(celli >= 0 ? me : Pstream::nProcs());
            }
        }
        Pstream::listCombineGather(owner, minEqOp<label>());
        Pstream::listCombineScatter(owner);

        // Track only the newcomers, for the rest of their step: the others
        // wait outside the cloud
        IDLList<emParticle> waiting;
        waiting.transfer(*this);
        Map<scalar> remaining;
        label k = 0;
        forAll(x, proci)
        {
            forAll(x[proci], i)
            {
                if (owner[k] == Pstream::nProcs())
                {
                    FatalErrorInFunction
                        << "Particle " << id[proci][i] << " re-inserted at "
                        << x[proci][i] << " lies in no processor's mesh"
                        << exit(FatalError);
                }
                if (owner[k] == me)
                {
                    const scalarList& d = data[proci];
                    const label j = 6*i;
                    emParticle* p = new emParticle
                    (
                        mesh_, x[proci][i], cells[k], U[proci][i],
                        d[j], d[j + 1], d[j + 2], d[j + 3], d[j + 4],
                        id[proci][i]
                    );
                    const scalar left = d[j + 5];
                    p->Ustep() = left*Us[proci][i];
                    remaining.set(id[proci][i], left);
                    addParticle(p);
                }
                ++k;
            }
        }

        emParticle::trackingData td(*this);
        Cloud<emParticle>::move(*this, td, dt);
        for (emParticle& p : *this)
        {
            const scalar left = remaining.lookup(p.id(), 1);
            if (left > 0)
            {
                p.Ustep() /= left;
            }
        }
        while (waiting.size())
        {
            addParticle(waiting.removeHead());
        }
    }
}


void Foam::emParticleCloud::evolve()
{
    beginStep();
    solveParticles();
    endStep();
}


Foam::emParticleCloud::statistics Foam::emParticleCloud::stats() const
{
    statistics s
    {
        0, Zero, Zero, vector::uniform(GREAT), vector::uniform(-GREAT), Zero
    };
    for (const emParticle& p : *this)
    {
        ++s.n;
        s.meanU += p.U();
        s.meanUstep += p.Ustep();
        s.minU = min(s.minU, p.U());
        s.maxU = max(s.maxU, p.U());
        s.momentum += p.mass()*p.U();
    }
    reduce(s.n, sumOp<label>());
    reduce(s.meanU, sumOp<vector>());
    reduce(s.meanUstep, sumOp<vector>());
    reduce(s.minU, minOp<vector>());
    reduce(s.maxU, maxOp<vector>());
    reduce(s.momentum, sumOp<vector>());
    if (s.n)
    {
        s.meanU /= s.n;
        s.meanUstep /= s.n;
    }
    else
    {
        s.minU = s.maxU = Zero;
    }
    return s;
}


Foam::scalar Foam::emParticleCloud::pairTime()
{
    const scalar t = pairTime_;
    pairTime_ = 0;
    return t;
}


void Foam::emParticleCloud::writeTrajectories()
{
    if
    (
        trajectoryInterval_ <= 0
     || mesh_.time().timeIndex() % trajectoryInterval_ != 0
    )
    {
        return;
    }

    const label me = Pstream::myProcNo();
    List<labelList> ids(Pstream::nProcs());
    List<List<vector>> x(Pstream::nProcs()), U(Pstream::nProcs());
    for (const emParticle& p : *this)
    {
        ids[me].append(p.id());
        x[me].append(p.position());
        U[me].append(p.U());
    }
    Pstream::gatherList(ids);
    Pstream::gatherList(x);
    Pstream::gatherList(U);
    if (!Pstream::master())
    {
        return;
    }

    if (!trajectoryFile_.valid())
    {
        const fileName dir
        (
            mesh_.time().globalPath()/"postProcessing"/name()
           /mesh_.time().timeName()
        );
        mkDir(dir);
        trajectoryFile_.reset(new OFstream(dir/"trajectories.dat"));
        trajectoryFile_().precision(12);
        trajectoryFile_()
            << "# Trajectories of cloud " << name() << ": one row per particle"
            << " every " << trajectoryInterval_ << " time steps" << nl
            << "# t id x y z Ux Uy Uz" << nl;
    }
    OFstream& os = trajectoryFile_();
    const scalar t = mesh_.time().value();
    forAll(ids, proci)
    {
        forAll(ids[proci], i)
        {
            const vector& xi = x[proci][i];
            const vector& Ui = U[proci][i];
            os  << t << ' ' << ids[proci][i] << ' '
                << xi.x() << ' ' << xi.y() << ' ' << xi.z() << ' '
                << Ui.x() << ' ' << Ui.y() << ' ' << Ui.z() << nl;
        }
    }
    os.flush();
}




void Foam::emParticleCloud::printParityRatio() const
{
    const externalField* E = fields_.lookup("electricField", nullptr);
    const externalField* B = fields_.lookup("magneticField", nullptr);
    const dragParticleForce* drag =
        dynamic_cast<const dragParticleForce*>(forcePtr("drag"));

    if (!drag)
    {
        Info<< "Parity ratio L (Eq. 3.4): undefined, no drag force" << endl;
        return;
    }

    const scalar rhoF = fluid_.rho();
    const scalar mu = rhoF*fluid_.nu();
    scalarMinMax L, Lbound;
    label nStill = 0;
    DynamicList<label> work;
    for (const emParticle& p : *this)
    {
        const vector x = p.position();
        const Eigen::Vector3d vf(toEigen
        (
            meanOverParticle(fluid_.U(), x, p.R(), p.cell(), work)
        ));
        if (!(vf.norm() > 0))
        {
            ++nStill;
            continue;
        }
        const scalar Re =
            emp::reynoldsNumber(p.R(), rhoF, 0.5*vf.norm(), mu);
        const scalar Cd = drag->law().Cd(Re);
        const Eigen::Vector3d Ex(E ? toEigen(E->value(x, p.cell())) : vf*0);
        const Eigen::Vector3d Bx(B ? toEigen(B->value(x, p.cell())) : vf*0);
        const scalar q = p.Q()/p.volume();

        L.add(emp::parityRatioAtHalfFluidVelocity(q, p.R(), Ex, Bx, vf, Cd, rhoF));
        Lbound.add
        (
            emp::parityRatioBoundAtHalfFluidVelocity(q, p.R(), Ex, Bx, vf, Cd, rhoF)
        );
    }
    reduce(L, minMaxOp<scalar>());
    reduce(Lbound, minMaxOp<scalar>());
    reduce(nStill, sumOp<label>());
    if (nStill == nTotal())
    {
        Info<< "Parity ratio L (Eq. 3.4): undefined, the fluid is at rest at"
            << " every particle (no drag at v_p = v_f/2)" << endl;
        return;
    }

    Info<< "Parity ratio at v_p = v_f/2 over " << nTotal() << " particles:"
        << " L (Eq. 3.4) " << L.min();
    if (L.max() > L.min())
    {
        Info<< " to " << L.max();
    }
    Info<< ", bound (Eq. 3.5) " << Lbound.min();
    if (Lbound.max() > Lbound.min())
    {
        Info<< " to " << Lbound.max();
    }
    Info<< "  (L > 1: electromagnetic forces dominate drag)";
    if (nStill)
    {
        Info<< "; undefined for " << nStill << " particles in fluid at rest";
    }
    Info<< endl;
}


void Foam::emParticleCloud::info() const
{
    Info<< "Cloud " << name() << ": " << nTotal() << " particles, "
        << returnReduce(patchInteraction_.nEscaped(), sumOp<label>())
        << " escaped, " << patchInteraction_.nDeposited() << " deposited, "
        << returnReduce(patchInteraction_.nReinserted(), sumOp<label>())
        << " re-inserted";
    if (motion_ == motionType::dynamic)
    {
        Info<< ", iterations <= "
            << returnReduce(maxIterationsUsed_, maxOp<label>());
        const label nBad = returnReduce(nNotConverged_, sumOp<label>());
        if (nBad)
        {
            Info<< ", " << nBad << " NOT CONVERGED";
        }
    }
    Info<< endl;
}


// ************************************************************************* //
