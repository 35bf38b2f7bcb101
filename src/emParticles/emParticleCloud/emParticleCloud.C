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

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::emParticleCloud::motionType>
Foam::emParticleCloud::motionTypeNames
({
    { motionType::tracer, "tracer" },
    { motionType::ballistic, "ballistic" },
    { motionType::dynamic, "dynamic" },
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
    // All-pairs over the gathered particles: initial clouds only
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

    label nOverlaps = 0;
    OStringStream pairs;
    forAll(x, i)
    {
        for (label j = i + 1; j < x.size(); ++j)
        {
            if (mag(x[i] - x[j]) < R[i] + R[j])
            {
                if (nOverlaps++ < 10)
                {
                    pairs<< "    particles " << id[i] << " and " << id[j]
                        << ": distance " << mag(x[i] - x[j])
                        << " < R_i + R_j = " << R[i] + R[j] << nl;
                }
            }
        }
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
    }
    Info<< nl;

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
    Info<< (nInactive ? "" : " -") << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::emParticleCloud::emParticleCloud
(
    const incompressibleFluid& fluid,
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
    controls_{0.5, 0, 1},
    fields_(),
    forces_(),
    patchInteraction_(mesh_, properties_.subDict("patchInteraction")),
    maxIterationsUsed_(0),
    nNotConverged_(0),
    trajectoryInterval_(0),
    trajectoryFile_()
{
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
    emp::LinearizedForce F;
    F.Q = 0;
    F.B.setZero();
    F.beta = 0;
    F.u.setZero();
    F.Fexplicit.setZero();

    const particleForceInput in{p, x, v, p.cell(), Uf};
    for (const particleForce& f : forces_)
    {
        f.add(in, F);
    }
    return F;
}


void Foam::emParticleCloud::integrateParticles()
{
    const scalar dt = mesh_.time().deltaTValue();
    const scalar t1 = mesh_.time().value();
    const scalar phi = controls_.phi;
    const volVectorField& U = fluid_.U();
    DynamicList<label> work;

    // Old-time force F(t) of every particle, Eq. (5.11)
    setTime(t1 - dt);
    List<Eigen::Vector3d> F0(size());
    label i = 0;
    for (const emParticle& p : *this)
    {
        const vector Uf0 =
            meanOverParticle(U.oldTime(), p.position(), p.R(), p.cell(), work);
        F0[i++] = emp::linearizedForce
        (
            linearizedForce(p, p.position(), p.U(), Uf0),
            toEigen(p.U())
        );
    }

    // New-time state by fixed-point iteration over the nonlinear forces
    setTime(t1);
    maxIterationsUsed_ = 0;
    nNotConverged_ = 0;
    i = 0;
    for (emParticle& p : *this)
    {
        const vector Uf =
            meanOverParticle(U, p.position(), p.R(), p.cell(), work);
        const emp::ParticleState s0{toEigen(p.position()), toEigen(p.U())};
        emp::ParticleState s(s0);

        label iter = 0;
        bool converged = false;
        while (!converged && iter++ < controls_.maxIterations)
        {
            const emp::ParticleState next = emp::particleUpdate
            (
                s0,
                F0[i],
                linearizedForce(p, toFoam(s.r), toFoam(s.v), Uf),
                p.mass(),
                dt,
                phi
            );
            const scalar change = (next.v - s.v).norm();
            converged =
                change
             <= controls_.tolerance*max(next.v.norm(), s0.v.norm());
            s = next;
        }

        maxIterationsUsed_ = max(maxIterationsUsed_, iter);
        if (!converged)
        {
            ++nNotConverged_;
        }
        p.U0() = p.U();
        p.U() = toFoam(s.v);
        ++i;
    }
}


void Foam::emParticleCloud::prescribeVelocities()
{
    for (emParticle& p : *this)
    {
        if (motion_ == motionType::tracer)
        {
            p.U() = fluid_.U()[p.cell()];
        }
        p.U0() = p.U();
    }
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


void Foam::emParticleCloud::evolve()
{
    if (motion_ == motionType::dynamic)
    {
        integrateParticles();
    }
    else
    {
        prescribeVelocities();
    }
    emParticle::trackingData td(*this, controls_.phi);
    Cloud<emParticle>::move(*this, td, mesh_.time().deltaTValue());
    writeTrajectories();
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
    DynamicList<label> work;
    for (const emParticle& p : *this)
    {
        const vector x = p.position();
        const Eigen::Vector3d vf(toEigen
        (
            meanOverParticle(fluid_.U(), x, p.R(), p.cell(), work)
        ));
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
    Info<< "  (L > 1: electromagnetic forces dominate drag)" << endl;
}


void Foam::emParticleCloud::info() const
{
    Info<< "Cloud " << name() << ": " << nTotal() << " particles, "
        << returnReduce(patchInteraction_.nEscaped(), sumOp<label>())
        << " escaped, " << patchInteraction_.nDeposited() << " deposited";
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
