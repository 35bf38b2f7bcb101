/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "initialCloud.H"
#include "initialOverlaps.H"
#include "Time.H"
#include "sharedId.H"
#include "particleProperties.H"
#include "IOPosition.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Stop naming the field file, the particle and what is valid
void stopField
(
    const Foam::Cloud<Foam::emParticle>& cloud,
    const Foam::word& field,
    const Foam::label i,
    const Foam::emParticle& p,
    const Foam::scalar value,
    const std::string& valid
)
{
    using namespace Foam;
    FatalErrorInFunction
        << "Particle " << i << " (id " << p.id() << ") of the initial cloud "
        << "has " << field << " = " << value << " in "
        << (cloud.db().time().timePath()/cloud::prefix/cloud.name()/field)
        << ", valid is " << valid.c_str();
    if (Pstream::parRun())
    {
        FatalError
            << " (the index on processor " << Pstream::myProcNo() << ")";
    }
    FatalError << exit(FatalError);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::readPositionsFormat(Cloud<emParticle>& cloud)
{
    const fileName dir
    (
        cloud.db().time().timePath()/cloud::prefix/cloud.name()
    );
    if (cloud.size() || isFile(dir/"coordinates") || !isFile(dir/"positions"))
    {
        return;
    }
    IOPosition<Cloud<emParticle>> positions
    (
        cloud, cloud::geometryType::POSITIONS
    );
    if (!positions.headerOk())
    {
        FatalErrorInFunction
            << "Cannot read " << (dir/"positions") << ": valid is an"
            << " OpenFOAM file of class Cloud<emParticle> (or any cloud"
            << " class) listing '(x y z) celli' per particle"
            << exit(FatalError);
    }
    Istream& is = positions.readStream(word::null, true);
    positions.readData(is, cloud);
    positions.close();

    // A position outside the mesh: OpenFOAM's locate() warns and leaves the
    // particle on the boundary face its track from the cell centre hit
    label i = 0;
    for (const emParticle& p : cloud)
    {
        if (p.onBoundaryFace())
        {
            FatalErrorInFunction
                << "Particle " << i << " of " << (dir/"positions")
                << " lies outside the mesh (tracked from the centre of the"
                << " cell it names, it leaves the mesh at " << p.position()
                << "): valid is a position inside the mesh and the cell"
                << " holding it (or -1: searched)"
                << exit(FatalError);
        }
        ++i;
    }
}


void Foam::checkInitialCloud
(
    const Cloud<emParticle>& cloud,
    const fvMesh& mesh,
    const Vector<bool>& periodic,
    const IOdictionary& properties
)
{
    const dictionary* initial = properties.findDict("initialParticles");
    if (initial && initial->found("particles"))
    {
        FatalIOErrorInFunction(*initial)
            << "Entry 'particles' of " << initial->name() << " lists "
            << "particles, and time " << cloud.db().time().timeName()
            << " holds an initial cloud (" << cloud::prefix/cloud.name()
            << "): remove the list (e.g. its #include) or the time's "
            << cloud::prefix/cloud.name() << " and "
            << "uniform"/cloud::prefix/cloud.name() << " folders"
            << exit(FatalIOError);
    }

    // A particle must fit in the mesh's bounding box (particleProperties.H)
    const scalar Rmax = 0.5*cmptMin(mesh.bounds().span());
    const std::string radii("(0, " + Foam::name(Rmax) + "]");

    label i = 0;
    for (const emParticle& p : cloud)
    {
        if (!(p.R() > 0 && p.R() <= Rmax))
        {
            stopField(cloud, "R", i, p, p.R(), radii);
        }
        if (!(p.rho() > 0 && p.rho() < VGREAT))
        {
            stopField(cloud, "rho", i, p, p.rho(), "> 0");
        }
        if (!std::isfinite(p.Q()))
        {
            stopField(cloud, "Q", i, p, p.Q(), "a finite charge");
        }
        if (!std::isfinite(p.gamma()))
        {
            stopField(cloud, "gamma", i, p, p.gamma(), "a finite value");
        }
        if (p.c() != 1 && p.c() != -1)
        {
            stopField(cloud, "c", i, p, p.c(), "1 or -1 (species)");
        }
        if (!particleProperties::isContrast(p.beta()))
        {
            stopField(cloud, "beta", i, p, p.beta(), "(-0.5, 1) (contrast)");
        }
        if (!(mag(p.U()) < VGREAT))
        {
            stopField(cloud, "U", i, p, mag(p.U()), "a finite velocity");
        }
        ++i;
    }

    // Ids unique over all processors (trajectories and messages use them)
    std::vector<label> ids;
    ids.reserve(cloud.size());
    for (const emParticle& p : cloud)
    {
        ids.push_back(p.id());
    }
    label repeated = -1;
    if (sharedId(ids, repeated))
    {
        FatalErrorInFunction
            << "Two particles of the initial cloud have id " << repeated
            << " in "
            << (cloud.db().time().timePath()/cloud::prefix/cloud.name()
               /"id")
            << ": ids must be unique" << exit(FatalError);
    }

    checkInitialOverlaps
    (
        cloud, mesh, periodic,
        cloud.db().time().timePath()/cloud::prefix/cloud.name(),
        readInitialOverlapsMode(properties)
    );
}


// ************************************************************************* //
