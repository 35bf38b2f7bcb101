/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "patchInjector.H"
#include "injectionSeed.H"
#include "overlapGrid.H"
#include "checkedRead.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"
#include "Time.H"
#include <algorithm>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(patchInjector, 0);
    addToRunTimeSelectionTable(particleInjector, patchInjector, dictionary);
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The keys of a patch injector
Foam::wordList injectorKeys()
{
    using namespace Foam;
    wordList keys
    ({
        "type", "patch", "numberRate", "numberRateCoeffs", "massFlowRate",
        "massFlowRateCoeffs", "start", "end", "U", "sizeDistribution",
        "seed", "maxAttempts"
    });
    for (const word& k : particleProperties::keys())
    {
        if (k != "radius")
        {
            keys.append(k);
        }
    }
    return keys;
}


//- A point as the overlap grid takes it
emp::OverlapGrid::Point gridPoint(const Foam::point& x)
{
    return {{x.x(), x.y(), x.z()}};
}

} // End anonymous namespace


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::label Foam::patchInjector::readPatch(const dictionary& dict) const
{
    const word patch(dict.get<word>("patch"));
    const label patchi = mesh_.boundaryMesh().findPatchID(patch);
    if (patchi < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'patch' in " << dict.name() << " is '" << patch
            << "', which is no patch of the mesh; valid are "
            << mesh_.boundaryMesh().names() << exit(FatalIOError);
    }
    return patchi;
}


void Foam::patchInjector::collectTriangles()
{
    const polyPatch& pp = mesh_.boundaryMesh()[patchi_];
    const pointField& points = mesh_.points();

    // This processor's triangles: corners and the face's unit normal
    List<List<point>> corners(Pstream::nProcs());
    List<vectorField> normals(Pstream::nProcs());
    DynamicList<point> mine;
    DynamicList<vector> myNormals;
    forAll(pp, i)
    {
        const face& f = pp[i];
        const point c(pp.faceCentres()[i]);
        const vector n(pp.faceAreas()[i]/max(mag(pp.faceAreas()[i]), VSMALL));
        forAll(f, e)
        {
            mine.append(c);
            mine.append(points[f[e]]);
            mine.append(points[f.nextLabel(e)]);
            myNormals.append(n);
        }
    }
    corners[Pstream::myProcNo()].transfer(mine);
    normals[Pstream::myProcNo()].transfer(myNormals);
    Pstream::gatherList(corners);
    Pstream::scatterList(corners);
    Pstream::gatherList(normals);
    Pstream::scatterList(normals);

    List<FixedList<point, 3>> all;
    vectorField allNormals;
    forAll(corners, proc)
    {
        forAll(normals[proc], t)
        {
            FixedList<point, 3> tri;
            tri[0] = corners[proc][3*t];
            tri[1] = corners[proc][3*t + 1];
            tri[2] = corners[proc][3*t + 2];
            all.append(tri);
            allNormals.append(normals[proc][t]);
        }
    }

    // Sorted by centroid: the same list for any decomposition
    labelList order(all.size());
    forAll(order, i)
    {
        order[i] = i;
    }
    auto centroid = [&all](const label i)
    {
        return (all[i][0] + all[i][1] + all[i][2])/3;
    };
    std::sort
    (
        order.begin(), order.end(),
        [&](const label a, const label b)
        {
            const point ca(centroid(a)), cb(centroid(b));
            for (direction d = 0; d < 3; ++d)
            {
                if (ca[d] != cb[d])
                {
                    return ca[d] < cb[d];
                }
            }
            return false;
        }
    );

    triangles_.setSize(all.size());
    normals_.setSize(all.size());
    cumulativeArea_.setSize(all.size());
    scalar area = 0;
    forAll(order, i)
    {
        const FixedList<point, 3>& t = all[order[i]];
        triangles_[i] = t;
        normals_[i] = allNormals[order[i]];
        area += 0.5*mag((t[1] - t[0]) ^ (t[2] - t[0]));
        cumulativeArea_[i] = area;
    }
    if (!(area > 0))
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'patch' in " << dict_.name() << ": patch '"
            << pp.name() << "' has no area" << exit(FatalIOError);
    }
}


void Foam::patchInjector::readRate(const dictionary& dict)
{
    const bool number = dict.found("numberRate");
    massRate_ = dict.found("massFlowRate");
    if (number == massRate_)
    {
        FatalIOErrorInFunction(dict)
            << "Give exactly one of 'numberRate' [1/s] and 'massFlowRate'"
            << " [kg/s] in " << dict.name() << exit(FatalIOError);
    }
    const word key(massRate_ ? "massFlowRate" : "numberRate");
    rate_ = Function1<scalar>::New(key, dict);

    // Checked where the run can reach: start to the earlier of end and
    // the end time
    const scalar t1 = min(end_, mesh_.time().endTime().value());
    const label n = 1000;
    for (label i = 0; i <= n && t1 > start_; ++i)
    {
        const scalar t = start_ + (t1 - start_)*i/n;
        const scalar r = rate_->value(t);
        if (!(r >= 0 && r < VGREAT))
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << key << "' in " << dict.name() << " is "
                << r << " at t = " << t << ", valid range is [0, inf)"
                << exit(FatalIOError);
        }
    }
    const scalar total = t1 > start_ ? rate_->integrate(start_, t1) : 0;
    if (!(total >= 0 && total < VGREAT))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in " << dict.name() << " integrates"
            << " to " << total << " over [" << start_ << ", " << t1
            << "], valid range is [0, inf)" << exit(FatalIOError);
    }
}


void Foam::patchInjector::readSizes(const dictionary& dict)
{
    // The models stop with errors of their own (no file named): caught
    // and reported with the file and the key
    const bool throwing = FatalError.throwExceptions();
    const bool throwingIO = FatalIOError.throwExceptions();
    try
    {
        sizes_ = distributionModel::New
        (
            dict.subDict("sizeDistribution"), rndGen_
        );
    }
    catch (const Foam::error& e)
    {
        FatalError.throwExceptions(throwing);
        FatalIOError.throwExceptions(throwingIO);
        FatalIOErrorInFunction(dict)
            << "Entry 'sizeDistribution' in " << dict.name() << ": "
            << e.message().c_str() << exit(FatalIOError);
    }
    FatalError.throwExceptions(throwing);
    FatalIOError.throwExceptions(throwingIO);

    // The duct's width: the patch's second largest extent
    boundBox box;
    for (const FixedList<point, 3>& t : triangles_)
    {
        box.add(t[0]);
        box.add(t[1]);
        box.add(t[2]);
    }
    vector span(box.span());
    std::sort(span.begin(), span.end());
    const scalar dmax = min(span[1], 2*Rmax_);
    if (!(sizes_->minValue() > 0 && sizes_->maxValue() <= dmax))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'sizeDistribution' in " << dict.name() << " gives"
            << " diameters in [" << sizes_->minValue() << ", "
            << sizes_->maxValue() << "], valid range is (0, " << dmax
            << "] (patch '" << mesh_.boundaryMesh()[patchi_].name()
            << "' is " << span[1] << " wide; a particle's radius is at"
            << " most " << Rmax_ << ")" << exit(FatalIOError);
    }
}


void Foam::patchInjector::reseed
(
    const label step,
    const label k,
    const label attempt
) const
{
    rndGen_.reset
    (
        label
        (
            emp::injectionSeed
            (
                seed_, emp::nameHash(name_), step, k, attempt
            )
        )
    );
}


Foam::point Foam::patchInjector::drawOnPatch(vector& normal) const
{
    const scalar a = rndGen_.sample01<scalar>()*cumulativeArea_.last();
    const label t = min
    (
        label
        (
            std::upper_bound
            (
                cumulativeArea_.begin(), cumulativeArea_.end(), a
            )
          - cumulativeArea_.begin()
        ),
        cumulativeArea_.size() - 1
    );
    const scalar s = Foam::sqrt(rndGen_.sample01<scalar>());
    const scalar w = rndGen_.sample01<scalar>();
    const FixedList<point, 3>& tri = triangles_[t];
    normal = normals_[t];
    return (1 - s)*tri[0] + s*(1 - w)*tri[1] + s*w*tri[2];
}


Foam::scalar Foam::patchInjector::amountTo(const scalar t) const
{
    const scalar t1 = min(t, end_);
    return t1 > start_ ? rate_->integrate(start_, t1) : 0;
}


Foam::scalarList Foam::patchInjector::drawDiameters
(
    const label step,
    const scalar t
)
{
    // The amount due from the start, to round-off (an integral that
    // reaches an integer, or a particle's mass, to 1e-12 reaches it)
    const scalar due = amountTo(t)*(1 + 1e-12);
    DynamicList<scalar> d;
    if (!massRate_)
    {
        const label n = label(std::floor(due)) - (nInjected_ + nRefused_);
        for (label k = 0; k < n; ++k)
        {
            reseed(step, k, 0);
            d.append(sizes_->sample());
        }
        return scalarList(std::move(d));
    }
    for (label k = 0; ; ++k)
    {
        reseed(step, k, 0);
        const scalar dk = sizes_->sample();
        const scalar m = density_*constant::mathematical::pi/6*pow3(dk);
        if (massDrawn_ + m > due)
        {
            break;
        }
        massDrawn_ += m;
        d.append(dk);
    }
    return scalarList(std::move(d));
}


void Foam::patchInjector::nearPatch
(
    const Cloud<emParticle>& cloud,
    DynamicList<point>& x,
    DynamicList<scalar>& R
) const
{
    boundBox box;
    for (const FixedList<point, 3>& t : triangles_)
    {
        box.add(t[0]);
        box.add(t[1]);
        box.add(t[2]);
    }
    // A new particle lies within its diameter of the patch
    const scalar reach = 2*sizes_->maxValue();
    for (const emParticle& p : cloud)
    {
        const scalar r = reach + p.R();
        const point& y = p.r();
        if
        (
            y.x() > box.min().x() - r && y.x() < box.max().x() + r
         && y.y() > box.min().y() - r && y.y() < box.max().y() + r
         && y.z() > box.min().z() - r && y.z() < box.max().z() + r
        )
        {
            x.append(y);
            R.append(p.R());
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::patchInjector::patchInjector
(
    const word& name,
    const fvMesh& mesh,
    const volVectorField& U,
    const dictionary& dict
)
:
    particleInjector(name),
    mesh_(mesh),
    U_(U),
    dict_(dict),
    patchi_(readPatch(dict)),
    triangles_(),
    normals_(),
    cumulativeArea_(),
    rate_(),
    massRate_(false),
    start_(dict.getOrDefault<scalar>("start", 0)),
    end_(dict.getOrDefault<scalar>("end", VGREAT)),
    fluidVelocity_(false),
    velocity_(Zero),
    rndGen_(0),
    sizes_(),
    seed_(readWholeInRange(dict, "seed", 0, labelMax)),
    maxAttempts_(readWholeInRange(dict, "maxAttempts", 1, labelMax, 10)),
    properties_(),
    Rmax_(0.5*cmptMin(mesh.bounds().span())),
    betaDefault_(particleProperties::cloudContrast(dict.topDict())),
    density_(readPositive(dict, "density")),
    locator_(mesh),
    localBox_(mesh.points(), false),
    nInjected_(0),
    nRefused_(0),
    massDrawn_(0)
{
    checkKeys(dict, injectorKeys());
    if (!(end_ > start_))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'end' in " << dict.name() << " is " << end_
            << ", valid range is (start, inf) = (" << start_ << ", inf)"
            << exit(FatalIOError);
    }
    const entry& Ue = dict.lookupEntry("U", keyType::LITERAL);
    if (Ue.stream()[0].isWord())
    {
        const word u(dict.get<word>("U"));
        if (u != "fluid")
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'U' in " << dict.name() << " is '" << u
                << "', valid are fluid and a vector" << exit(FatalIOError);
        }
        fluidVelocity_ = true;
    }
    else
    {
        velocity_ = dict.get<vector>("U");
    }

    for (const word& k : particleProperties::keys())
    {
        if (dict.found(k, keyType::LITERAL))
        {
            properties_.add(dict.lookupEntry(k, keyType::LITERAL));
        }
    }
    properties_.name() = dict.name();

    collectTriangles();
    readRate(dict);
    readSizes(dict);

    // Every property checked now, before anything is written
    properties_.set("radius", 0.5*sizes_->maxValue());
    (void)particleProperties(properties_, Rmax_, betaDefault_);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::patchInjector::inject
(
    Cloud<emParticle>& cloud,
    const label firstId,
    const label step,
    const scalar t0,
    const scalar t1
)
{
    const scalarList d(drawDiameters(step, t1));
    if (d.empty())
    {
        // None due (the same on every processor): no look at the cloud
        return 0;
    }

    DynamicList<point> nearX;
    DynamicList<scalar> nearR;
    nearPatch(cloud, nearX, nearR);

    // The overlap tests: against the particles near the patch, and against
    // those placed in this step (cells of the largest contact distance)
    const scalar Rnew = 0.5*sizes_->maxValue();
    const scalar h = Rnew + max(Rnew, nearR.size() ? max(nearR) : 0);
    emp::OverlapGrid near(h);
    forAll(nearX, j)
    {
        near.insert(gridPoint(nearX[j]), nearR[j]);
    }
    emp::OverlapGrid placed(h);

    // Rounds of draws; all processors hold the same pending list, so enter
    // the same reductions
    const label n = d.size();
    List<point> x(n);
    labelList owner(n, -1);
    labelList cell(n, -1);
    labelList pending(identity(n));
    for (label attempt = 0; attempt < maxAttempts_ && pending.size(); ++attempt)
    {
        // -1: overlaps a particle here; else the lowest processor holding
        // the point (nProcs: none)
        labelList verdict(pending.size(), Pstream::nProcs());
        forAll(pending, j)
        {
            const label k = pending[j];
            reseed(step, k, attempt);
            if (attempt == 0)
            {
                (void)sizes_->sample();     // the draw of d[k]
            }
            vector normal(Zero);
            const point onPatch(drawOnPatch(normal));
            x[k] = onPatch - 0.5*d[k]*normal;
            if (!near.clear(gridPoint(x[k]), 0.5*d[k]))
            {
                verdict[j] = -1;
            }
            else if (localBox_.contains(x[k]))
            {
                cell[k] = locator_.find(x[k]);
                if (cell[k] >= 0)
                {
                    verdict[j] = Pstream::myProcNo();
                }
            }
        }
        Pstream::listCombineGather(verdict, minEqOp<label>());
        Pstream::listCombineScatter(verdict);

        DynamicList<label> again;
        forAll(pending, j)
        {
            const label k = pending[j];
            if
            (
                verdict[j] >= 0 && verdict[j] < Pstream::nProcs()
             && placed.clear(gridPoint(x[k]), 0.5*d[k])
            )
            {
                owner[k] = verdict[j];
                placed.insert(gridPoint(x[k]), 0.5*d[k]);
            }
            else
            {
                again.append(k);
            }
        }
        pending.transfer(again);
    }
    nRefused_ += pending.size();

    // Ids in the order of the draws
    label added = 0;
    for (label k = 0; k < n; ++k)
    {
        if (owner[k] < 0)
        {
            continue;
        }
        if (owner[k] == Pstream::myProcNo())
        {
            properties_.set("radius", 0.5*d[k]);
            const particleProperties p(properties_, Rmax_, betaDefault_);
            cloud.addParticle
            (
                new emParticle
                (
                    mesh_, x[k], cell[k],
                    fluidVelocity_ ? U_[cell[k]] : velocity_,
                    p.R, p.rho, p.Q, p.gamma, p.c, p.beta, firstId + added
                )
            );
        }
        ++added;
    }
    nInjected_ += added;
    return added;
}


Foam::dictionary Foam::patchInjector::state() const
{
    dictionary d;
    d.add("nInjected", nInjected_);
    d.add("nRefused", nRefused_);
    // The fraction (number) or mass not yet drawn: information only, the
    // count follows from the rate's integral
    const scalar t = mesh_.time().value();
    d.add
    (
        "carry",
        amountTo(t) - (massRate_ ? massDrawn_ : nInjected_ + nRefused_)
    );
    if (massRate_)
    {
        d.add("massDrawn", massDrawn_);
    }
    return d;
}


void Foam::patchInjector::readState(const dictionary& dict)
{
    nInjected_ = dict.get<label>("nInjected");
    nRefused_ = dict.get<label>("nRefused");
    if (massRate_)
    {
        massDrawn_ = dict.get<scalar>("massDrawn");
    }
}


void Foam::patchInjector::describe(Ostream& os) const
{
    os  << "injector " << name_ << ": patch "
        << mesh_.boundaryMesh()[patchi_].name() << ", "
        << (massRate_ ? "mass flow rate " : "number rate ")
        << rate_->type() << ", diameters " << sizes_->type() << " in ["
        << sizes_->minValue() << ", " << sizes_->maxValue() << "] m, "
        << "U " << (fluidVelocity_ ? word("fluid") : word("given"))
        << ", " << triangles_.size() << " triangles";
}


// ************************************************************************* //
