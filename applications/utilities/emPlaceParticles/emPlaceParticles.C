/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Application
    emPlaceParticles

Description
    Places N non-overlapping particles at random in a box inside the mesh
    (random sequential addition, seeded and reproducible: randomPacking.H)
    and writes them in one of two forms ('output'):

      - cloud: the cloud itself, as an OpenFOAM lagrangian cloud in the
        start time, <startTime>/lagrangian/<cloudName>/ (positions and
        coordinates, U, R, rho, Q, gamma, c, beta, id, origProcId, origId)
        with OpenFOAM's uniform/lagrangian/<cloudName>/cloudProperties and
        the marker cloudState ('writtenBy emPlaceParticles;'), in the case's
        writeFormat (binary when controlDict asks; ascii with 17
        significant digits, an exact round trip). The solver reads it as
        it reads a restart, in time linear in N, and checks it as it
        checks injected particles (initialCloud.H). The properties other
        than the radius (density, the charge, gamma, species, beta) are
        the defaults of initialParticles in constant/<cloudName>Properties
        (beta: else the dipole pair law's, particleProperties.H),
        which then lists no particles (its 'radius', if given, must be the
        one placed). decomposePar distributes the cloud of a decomposed
        case. An old cloud of the start time is replaced;

      - includeFile (the default): constant/emCloudPositions, a fragment to
        #include inside the initialParticles dictionary of
        constant/emCloudProperties,

            particles ( { position (x y z); U (u v w); } ... );

        with 'radius r;' in each entry when the radii differ; equal
        particles take the radius of initialParticles, which must then be
        the one placed (the file's header says which). Positions are
        written with 17 significant digits (exact round trip).

    Both forms hold the same particles in the same order (the random
    sequence does not depend on the form), and a run from either gives
    the same results to the last bit. The order is that of the cells the
    centres lie in (particles of one cell in the order of placement), the
    order the solver keeps its cloud in (cellOrder.H); the ids count in
    that order from 0.

    A centre is kept only if it lies in a mesh cell (cellLocator.H),
    and lies at least R from the region's faces in the non-periodic
    directions. Volume fractions refer to the mesh volume inside the
    region (cells' bounding boxes clipped to the region: exact for
    axis-aligned hexahedra). Every bad entry fails with a FatalIOError
    naming the file, the entry and the valid range, before anything is
    written, and so does a packing that cannot be reached (see
    randomPacking.H).

    In parallel (emPlaceParticles -parallel on a decomposed case, output
    cloud only) every processor runs the same random sequence; the trial
    centres are decided a batch at a time (randomPackingInBatches), each
    processor looking up only the centres inside its own bounding box, so
    the cell search, most of the serial time, is divided over the
    processors. The particles placed are the serial run's (the same
    centres, radii and trial count); a centre on a face between two
    processors goes to the lower-numbered one. Each processor writes its
    own particles in the order of its own cells, the ids counting over
    the processors in turn, so the ids differ from a serial placement's.

Usage
    system/emPlaceParticlesDict:
    \verbatim
    nParticles      200;            // > 0
    seed            1;              // >= 0
    radius                          // [m]
    {
        type        constant;       // constant | uniform | normal
        value       1e-3;           // constant: R > 0
        // uniform: min (> 0), max (>= min)
        // normal:  mean, sd (> 0), min (> 0), max (>= min): truncated
    }
    minGap          0;              // optional, >= 0 [m]: least gap
    region          box (0 0 0) (2 1 1);  // optional, default: mesh bounds
    velocity        (0 0 0);        // optional, U of every particle [m/s],
                                    // or 'fluid': the start time's fluid
                                    // velocity U in each particle's cell
    periodic        (true false false);   // optional, per direction; a
                                    // periodic direction's region spans
                                    // the mesh (one period)
    maxAttempts     100000;         // optional, >= 1: consecutive failed
                                    // trials for one particle
    output          cloud;          // optional: cloud | includeFile
                                    // (default includeFile)
    cloudName       emCloud;        // optional, output cloud: the cloud
    \endverbatim

    constant/emCloudProperties for output cloud (no particle list):
    \verbatim
    initialParticles
    {
        density         5000;
        specificCharge  1;
        gamma           0;
        species         1;
    }
    \endverbatim

    constant/emCloudProperties for output includeFile:
    \verbatim
    initialParticles
    {
        radius      1e-3;
        density     5000;
        ...
        #include "emCloudPositions"
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "fvMesh.H"
#include "volFields.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "Switch.H"
#include "checkedRead.H"
#include "eigenVector.H"
#include <algorithm>
#include "randomPacking.H"
#include "emParticle.H"
#include "Cloud.H"
#include "particleProperties.H"
#include "cloudTimeState.H"
#include "cellLocator.H"

#include <limits>

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

//- Read label 'key' and require value >= lower
label readLabelAtLeast
(
    const dictionary& dict,
    const word& key,
    const label lower
)
{
    const label value = dict.get<label>(key);
    if (value < lower)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in " << dict.name() << " is " << value
            << ", valid range is [" << lower << ", " << labelMax << "]"
            << exit(FatalIOError);
    }
    return value;
}


//- The radius distribution of sub-dictionary 'radius'
emp::RadiusDistribution readRadius(const dictionary& parent)
{
    const dictionary& dict = parent.subDict("radius");
    const word type = dict.get<word>("type");

    if (type == "constant")
    {
        checkKeys(dict, {"type", "value"});
        return emp::RadiusDistribution::constant(readPositive(dict, "value"));
    }
    if (type != "uniform" && type != "normal")
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'type' in " << dict.name() << " is '" << type
            << "', valid types are constant, uniform and normal"
            << exit(FatalIOError);
    }

    const scalar Rmin = readPositive(dict, "min");
    const scalar Rmax = readInRange(dict, "max", Rmin, GREAT);
    if (type == "uniform")
    {
        checkKeys(dict, {"type", "min", "max"});
        return emp::RadiusDistribution::uniform(Rmin, Rmax);
    }

    checkKeys(dict, {"type", "mean", "sd", "min", "max"});
    const scalar mean = dict.get<scalar>("mean");
    const scalar sd = readPositive(dict, "sd");
    try
    {
        return emp::RadiusDistribution::normal(mean, sd, Rmin, Rmax);
    }
    catch (const std::invalid_argument& e)
    {
        FatalIOErrorInFunction(dict)
            << "Entries mean, sd, min, max of " << dict.name() << ": "
            << e.what() << exit(FatalIOError);
    }
    return emp::RadiusDistribution::constant(Rmin);
}


//- The region: the mesh bounds, or 'region box (lower) (upper);'
boundBox readRegion(const dictionary& dict, const boundBox& bounds)
{
    if (!dict.found("region"))
    {
        return bounds;
    }

    ITstream& is = dict.lookup("region");
    const token type(is);
    if (type.isWord() && type.wordToken() == "mesh"
     && !is.nRemainingTokens())
    {
        return bounds;
    }
    if (!type.isWord() || type.wordToken() != "box")
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'region' in " << dict.name() << " must be "
            << "'box (xmin ymin zmin) (xmax ymax zmax)' or 'mesh'"
            << exit(FatalIOError);
    }

    const point lower(is);
    const point upper(is);
    if (is.nRemainingTokens())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'region' in " << dict.name() << " has extra tokens "
            << "after 'box (lower) (upper)'" << exit(FatalIOError);
    }
    if (!(lower.x() < upper.x() && lower.y() < upper.y()
        && lower.z() < upper.z()))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'region' in " << dict.name() << ": lower " << lower
            << " must be below upper " << upper << " in every direction"
            << exit(FatalIOError);
    }
    return boundBox(lower, upper);
}


//- Per-direction periodicity, 'periodic (x y z);' of true/false; a
//  periodic direction's region must be the mesh bounds (the period)
std::array<bool, 3> readPeriodic
(
    const dictionary& dict,
    const boundBox& region,
    const boundBox& bounds
)
{
    std::array<bool, 3> periodic{{false, false, false}};
    if (!dict.found("periodic"))
    {
        return periodic;
    }

    const wordList flags(dict.get<wordList>("periodic"));
    forAll(flags, dir)
    {
        const Switch flag(flags[dir], true);
        if (flags.size() != 3 || !flag.valid())
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'periodic' in " << dict.name() << " is " << flags
                << ", valid is three of true/false, e.g. (true false false)"
                << exit(FatalIOError);
        }
        periodic[dir] = flag;

        const scalar tol = 1e-9*bounds.span()[dir];
        if
        (
            flag
         && (
                mag(region.min()[dir] - bounds.min()[dir]) > tol
             || mag(region.max()[dir] - bounds.max()[dir]) > tol
            )
        )
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'periodic' in " << dict.name() << " makes "
                << "direction " << dir << " periodic: the region must then "
                << "span the mesh in it, [" << bounds.min()[dir] << ", "
                << bounds.max()[dir] << "], not [" << region.min()[dir]
                << ", " << region.max()[dir] << "]" << exit(FatalIOError);
        }
    }
    return periodic;
}


//- Mesh volume inside region: each cell's volume times the fraction of
//  its bounding box inside the region
scalar meshVolumeIn(const polyMesh& mesh, const boundBox& region)
{
    const scalarField& V = mesh.cellVolumes();
    scalar total = 0;
    forAll(V, celli)
    {
        const boundBox cell(mesh.points(), mesh.cellPoints()[celli], false);
        scalar fraction = 1;
        for (direction dir = 0; dir < vector::nComponents; ++dir)
        {
            const scalar inside =
                min(cell.max()[dir], region.max()[dir])
              - max(cell.min()[dir], region.min()[dir]);
            fraction *= max(inside, scalar(0))/max(cell.span()[dir], VSMALL);
        }
        total += V[celli]*min(fraction, scalar(1));
    }
    return returnReduce(total, sumOp<scalar>());
}


//- "constant 0.001", "uniform in [a, b], mean m", "normal(mu, sd) in
//  [a, b], mean m"
std::string describe(const emp::RadiusDistribution& radius)
{
    typedef emp::RadiusDistribution::Type Type;
    OStringStream os;
    if (radius.type() == Type::constant)
    {
        os  << "constant " << radius.Rmin();
        return os.str();
    }
    if (radius.type() == Type::normal)
    {
        os  << "normal(" << radius.normalMean() << ", " << radius.normalSd()
            << ") in ";
    }
    else
    {
        os  << "uniform in ";
    }
    os  << "[" << radius.Rmin() << ", " << radius.Rmax() << "], mean "
        << radius.mean();
    return os.str();
}


//- Everything read from system/emPlaceParticlesDict, checked (call
//  checkKeys(dict, placementInput::keys()) first)
struct placementInput
{
    static wordList keys()
    {
        return
        {
            "nParticles", "seed", "radius", "minGap", "region", "velocity",
            "periodic", "maxAttempts", "output", "cloudName"
        };
    }

    label n;
    emp::RadiusDistribution radius;
    emp::PackingControls controls;
    boundBox region;
    std::array<bool, 3> periodic;
    vector U;
    bool fluidU;
    bool cloud;
    word cloudName;

    placementInput(const dictionary& dict, const polyMesh& mesh)
    :
        n(readLabelAtLeast(dict, "nParticles", 1)),
        radius(readRadius(dict)),
        controls(readLabelAtLeast(dict, "seed", 0)),
        region(readRegion(dict, mesh.bounds())),
        periodic(readPeriodic(dict, region, mesh.bounds())),
        U(Zero),
        fluidU(readFluidVelocity(dict, U)),
        cloud(readOutput(dict)),
        cloudName(dict.getOrDefault<word>("cloudName", "emCloud"))
    {
        if (dict.found("minGap"))
        {
            controls.minGap = readInRange(dict, "minGap", 0, GREAT);
        }
        if (dict.found("maxAttempts"))
        {
            controls.maxAttempts = readLabelAtLeast(dict, "maxAttempts", 1);
        }
        controls.regionVolume = meshVolumeIn(mesh, region);
        if (!(controls.regionVolume > 0))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'region' in " << dict.name() << ": the box "
                << region << " holds no mesh volume; the mesh bounds are "
                << mesh.bounds() << exit(FatalIOError);
        }
        try
        {
            emp::checkPackingInput(box(), n, radius.Rmax(), controls);
        }
        catch (const std::invalid_argument& e)
        {
            FatalIOErrorInFunction(dict)
                << "Entries region, periodic, radius and minGap of "
                << dict.name() << " do not fit: " << e.what()
                << exit(FatalIOError);
        }
    }

    //- velocity: a vector (into U), or 'fluid' (returns true)
    static bool readFluidVelocity(const dictionary& dict, vector& U)
    {
        const entry* e = dict.findEntry("velocity", keyType::LITERAL);
        if (!e)
        {
            return false;
        }
        if (e->stream()[0].isWord())
        {
            const word v(dict.get<word>("velocity"));
            if (v != "fluid")
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'velocity' in " << dict.name() << " is '" << v
                    << "', valid are fluid and a vector [m/s]"
                    << exit(FatalIOError);
            }
            return true;
        }
        U = dict.get<vector>("velocity");
        return false;
    }

    static bool readOutput(const dictionary& dict)
    {
        const word output(dict.getOrDefault<word>("output", "includeFile"));
        if (output != "cloud" && output != "includeFile")
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'output' in " << dict.name() << " is '" << output
                << "', valid are cloud and includeFile" << exit(FatalIOError);
        }
        if (output != "cloud" && Pstream::parRun())
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'output' in " << dict.name() << " is '" << output
                << "': in parallel emPlaceParticles writes the cloud only,"
                << " valid is cloud" << exit(FatalIOError);
        }
        return output == "cloud";
    }

    emp::Box box() const
    {
        return emp::Box(toEigen(region.min()), toEigen(region.max()), periodic);
    }
};


//- Write the particles as the 'particles' entry of initialParticles
void writePositions
(
    const fileName& path,
    const placementInput& in,
    const emp::Packing& p,
    const List<vector>& U
)
{
    const bool withRadius = !in.radius.monodisperse();

    OFstream os(path);
    os  << "// Written by emPlaceParticles: " << p.x.size() << " particles, "
        << "radius " << describe(in.radius).c_str() << "," << nl
        << "// seed " << in.controls.seed << ", volume fraction "
        << p.volumeFraction << nl
        << "// #include it inside initialParticles of "
        << "constant/emCloudProperties" << nl;
    if (!withRadius)
    {
        os  << "// initialParticles must give radius " << in.radius.Rmin()
            << nl;
    }
    os.precision(std::numeric_limits<scalar>::max_digits10);
    os  << nl << "particles" << nl << "(" << nl;
    for (std::size_t i = 0; i < p.x.size(); ++i)
    {
        os  << "    { position " << toFoam(p.x[i]) << "; U " << U[i] << ";";
        if (withRadius)
        {
            os  << " radius " << p.R[i] << ";";
        }
        os  << " }" << nl;
    }
    os  << ");" << nl;
}

//- The properties of the particles placed as a cloud: the defaults of
//  initialParticles in the cloud properties, checked before placing
class cloudDefaults
{
    dictionary defaults_;

    scalar Rmax_;

    //- The contrast when initialParticles gives none: the cloud's
    scalar betaDefault_;

    //- Properties of the last radius asked for
    mutable scalar lastR_;
    mutable particleProperties last_;

public:

    cloudDefaults(const Time& runTime, const placementInput& in, const polyMesh& mesh)
    :
        defaults_(),
        Rmax_(0.5*cmptMin(mesh.bounds().span())),
        betaDefault_(0),
        lastR_(-1),
        last_()
    {
        const IOdictionary cloudProperties
        (
            IOobject
            (
                in.cloudName + "Properties",
                runTime.constant(),
                mesh,
                IOobject::MUST_READ,
                IOobject::NO_WRITE,
                false
            )
        );
        const dictionary& dict = cloudProperties.subDict("initialParticles");
        if (dict.found("particles"))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'particles' in " << dict.name() << ": with "
                << "'output cloud;' emPlaceParticles writes the particles "
                << "to the start time, and initialParticles gives only "
                << "their properties; remove the list (e.g. its #include)"
                << exit(FatalIOError);
        }
        checkKeys(dict, particleProperties::keys());
        if (dict.found("radius"))
        {
            const scalar R = dict.get<scalar>("radius");
            if (!in.radius.monodisperse() || R != in.radius.Rmin())
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'radius' in " << dict.name() << " is " << R
                    << ", the particles placed have radius "
                    << describe(in.radius).c_str() << ": remove the entry"
                    << " (the placed radii are written) or make it the one"
                    << " placed" << exit(FatalIOError);
            }
        }
        defaults_ = dict;
        defaults_.name() = dict.name();
        betaDefault_ = particleProperties::cloudContrast(cloudProperties);

        // Every entry checked now, before anything is placed or written
        (void)properties(in.radius.Rmin());
        (void)properties(in.radius.Rmax());
    }

    //- The properties of a particle of radius R
    const particleProperties& properties(const scalar R) const
    {
        if (R != lastR_)
        {
            dictionary dict(defaults_);
            dict.name() = defaults_.name();
            dict.set("radius", R);
            last_ = particleProperties(dict, Rmax_, betaDefault_);
            lastR_ = R;
        }
        return last_;
    }
};


//- Write the particles as the cloud of the start time
void writeCloud
(
    const polyMesh& mesh,
    const placementInput& in,
    const cloudDefaults& defaults,
    const emp::Packing& p,
    const labelList& cellOf,
    const List<vector>& U,
    const label firstId
)
{
    const Time& runTime = mesh.time();

    // An old cloud of this time is replaced, never read
    for
    (
        const fileName& dir
      : {
            runTime.timePath()/cloud::prefix/in.cloudName,
            runTime.timePath()/"uniform"/cloud::prefix/in.cloudName
        }
    )
    {
        if (isDir(dir))
        {
            rmDir(dir);
        }
    }

    Cloud<emParticle> cloud(mesh, in.cloudName, false);
    for (std::size_t i = 0; i < p.x.size(); ++i)
    {
        const particleProperties& props = defaults.properties(p.R[i]);
        cloud.addParticle
        (
            new emParticle
            (
                mesh, toFoam(p.x[i]), cellOf[i], U[i],
                props.R, props.rho, props.Q, props.gamma, props.c,
                props.beta, firstId + label(i)
            )
        );
    }

    // ascii: every digit, so that the run reads the particles placed
    IOstream::defaultPrecision
    (
        max
        (
            IOstream::defaultPrecision(),
            unsigned(std::numeric_limits<scalar>::max_digits10)
        )
    );
    cloud.write();
    writeCloudState(cloud, cloudWriterPlacement);
}

//- Collective: for each trial centre, is it in a cell of some processor's
//  mesh? Each processor looks up only the centres inside its own bounding
//  box; a centre two processors hold goes to the lower-numbered one. For
//  the centres kept up to the first refused (those the packing keeps)
//  cellOf gets the cell here, or -1 where another processor holds it
std::vector<bool> keptInParallel
(
    const polyMesh& mesh,
    const cellLocator& cells,
    const std::vector<Eigen::Vector3d>& xs,
    DynamicList<label>& cellOf
)
{
    const label me = Pstream::myProcNo();
    const label none = Pstream::nProcs();
    const boundBox local(mesh.points(), false);
    labelList owner(xs.size(), none);
    labelList cell(xs.size(), -1);
    for (std::size_t i = 0; i < xs.size(); ++i)
    {
        const point x(toFoam(xs[i]));
        if (local.contains(x))
        {
            cell[i] = cells.find(x);
            if (cell[i] >= 0)
            {
                owner[i] = me;
            }
        }
    }
    Pstream::listCombineGather(owner, minEqOp<label>());
    Pstream::listCombineScatter(owner);

    std::vector<bool> kept(xs.size());
    bool allKept = true;
    for (std::size_t i = 0; i < xs.size(); ++i)
    {
        kept[i] = owner[i] < none;
        allKept = allKept && kept[i];
        if (allKept)
        {
            cellOf.append(owner[i] == me ? cell[i] : -1);
        }
    }
    return kept;
}


//- Keep the particles of this processor (cellOf >= 0), in packing order
void keepOwn(emp::Packing& p, DynamicList<label>& cellOf)
{
    label n = 0;
    forAll(cellOf, i)
    {
        if (cellOf[i] >= 0)
        {
            p.x[n] = p.x[i];
            p.R[n] = p.R[i];
            cellOf[n] = cellOf[i];
            ++n;
        }
    }
    p.x.resize(n);
    p.R.resize(n);
    cellOf.setSize(n);
}

} // End namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Place non-overlapping particles at random in the mesh: writes"
        " constant/emCloudPositions, or the cloud of the start time (output"
        " cloud), from system/emPlaceParticlesDict"
    );

    #include "setRootCase.H"
    #include "createTime.H"
    // An fvMesh: 'velocity fluid' reads the start time's U
    fvMesh mesh
    (
        IOobject
        (
            fvMesh::defaultRegion,
            runTime.timeName(),
            runTime,
            IOobject::MUST_READ
        )
    );

    const IOdictionary dict
    (
        IOobject
        (
            "emPlaceParticlesDict",
            runTime.system(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );
    checkKeys(dict, placementInput::keys());
    const placementInput in(dict, mesh);
    autoPtr<cloudDefaults> defaults;
    if (in.cloud)
    {
        defaults.reset(new cloudDefaults(runTime, in, mesh));
    }

    Info<< "Placing " << in.n << " particles, radius "
        << describe(in.radius).c_str() << ", seed " << in.controls.seed
        << ", minGap " << in.controls.minGap << nl
        << "    in region " << in.region << " (mesh volume "
        << in.controls.regionVolume << "), periodic ("
        << Switch(in.periodic[0]) << " " << Switch(in.periodic[1]) << " "
        << Switch(in.periodic[2]) << ")" << nl << endl;

    // The cell of each placed centre, found once: a trial accepted here is
    // placed, so the cells are in the order of the packing's centres
    emp::Packing packing;
    DynamicList<label> cellOf(in.n);
    const cellLocator cells(mesh);
    try
    {
        if (Pstream::parRun())
        {
            packing = emp::randomPackingInBatches
            (
                in.box(), in.n, in.radius, in.controls,
                [&mesh, &cells, &cellOf]
                (
                    const std::vector<Eigen::Vector3d>& xs
                )
                {
                    return keptInParallel(mesh, cells, xs, cellOf);
                }
            );
            keepOwn(packing, cellOf);
        }
        else
        {
            packing = emp::randomPacking
            (
                in.box(), in.n, in.radius, in.controls,
                [&cells, &cellOf](const Eigen::Vector3d& x)
                {
                    const label celli = cells.find(toFoam(x));
                    if (celli >= 0)
                    {
                        cellOf.append(celli);
                    }
                    return celli >= 0;
                }
            );
        }
    }
    catch (const std::runtime_error& e)
    {
        FatalIOErrorInFunction(dict)
            << e.what() << nl << "(entries nParticles, radius, region, "
            << "minGap and maxAttempts of " << dict.objectPath() << ")"
            << exit(FatalIOError);
    }

    // Both forms in cell order (stable: particles of one cell in the order
    // of placement), ids the order, which the solver keeps (cellOrder.H)
    {
        labelList order(packing.x.size());
        forAll(order, i)
        {
            order[i] = i;
        }
        std::stable_sort
        (
            order.begin(), order.end(),
            [&cellOf](const label a, const label b)
            {
                return cellOf[a] < cellOf[b];
            }
        );
        const emp::Packing placed(packing);
        const labelList placedCells(cellOf);
        forAll(order, i)
        {
            packing.x[i] = placed.x[order[i]];
            packing.R[i] = placed.R[order[i]];
            cellOf[i] = placedCells[order[i]];
        }
    }

    // Ids count over the processors in turn
    labelList counts(Pstream::nProcs(), 0);
    counts[Pstream::myProcNo()] = packing.x.size();
    Pstream::listCombineGather(counts, plusEqOp<label>());
    Pstream::listCombineScatter(counts);
    label firstId = 0;
    for (label proc = 0; proc < Pstream::myProcNo(); ++proc)
    {
        firstId += counts[proc];
    }
    const label nPlaced = sum(counts);

    // Each particle's velocity: the given one, or the fluid's in its cell
    List<vector> velocities(packing.x.size(), in.U);
    if (in.fluidU)
    {
        const volVectorField U
        (
            IOobject
            (
                "U", runTime.timeName(), mesh,
                IOobject::MUST_READ, IOobject::NO_WRITE, false
            ),
            mesh
        );
        forAll(velocities, i)
        {
            velocities[i] = U[cellOf[i]];
        }
    }

    fileName path(runTime.constantPath()/"emCloudPositions");
    if (in.cloud)
    {
        writeCloud(mesh, in, *defaults, packing, cellOf, velocities, firstId);
        path = runTime.timePath()/cloud::prefix/in.cloudName;
    }
    else
    {
        writePositions(path, in, packing, velocities);
    }

    Info<< "Placed " << nPlaced << " particles in "
        << packing.attempts << " trials: volume fraction "
        << packing.volumeFraction << ", seed " << in.controls.seed << nl
        << "Wrote " << path.c_str()
        << (in.cloud ? " (" : "")
        << (in.cloud ? IOstream::formatNames[runTime.writeFormat()] : word())
        << (in.cloud ? ")" : "") << nl;
    if (Pstream::parRun())
    {
        Info<< "Particles per processor: " << counts << nl;
    }
    Info<< nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
