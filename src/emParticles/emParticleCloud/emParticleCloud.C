/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "emParticleCloud.H"
#include "particleProperties.H"
#include "fvMesh.H"
#include "OSspecific.H"
#include "ListListOps.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::emParticleCloud::motionType>
Foam::emParticleCloud::motionTypeNames
({
    { motionType::tracer, "tracer" },
    { motionType::ballistic, "ballistic" },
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


void Foam::emParticleCloud::updateVelocities(const volVectorField& Uf)
{
    for (emParticle& p : *this)
    {
        p.U0() = p.U();
        switch (motion_)
        {
            case motionType::tracer:
            {
                p.U() = Uf[p.cell()];
                p.U0() = p.U();
                break;
            }
            case motionType::ballistic:
            {
                break;
            }
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::emParticleCloud::emParticleCloud
(
    const fvMesh& mesh,
    const word& cloudName
)
:
    Cloud<emParticle>(mesh, cloudName, false),
    mesh_(mesh),
    properties_
    (
        IOobject
        (
            cloudName + "Properties",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    motion_(motionTypeNames.get("motion", properties_)),
    patchInteraction_(mesh, properties_.subDict("patchInteraction"))
{
    if (readFromTime())
    {
        emParticle::readFields(*this);
        Info<< "Cloud " << name() << ": read " << nTotal()
            << " particles from time " << mesh.time().timeName() << endl;
    }
    else
    {
        injectInitialParticles(properties_.subDict("initialParticles"));
        checkOverlaps();
        Info<< "Cloud " << name() << ": injected " << nTotal()
            << " particles from " << properties_.name() << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::emParticleCloud::evolve(const volVectorField& Uf)
{
    updateVelocities(Uf);
    emParticle::trackingData td(*this, 0.5);
    Cloud<emParticle>::move(*this, td, mesh_.time().deltaTValue());
}


void Foam::emParticleCloud::info() const
{
    Info<< "Cloud " << name() << ": " << nTotal() << " particles, "
        << returnReduce(patchInteraction_.nEscaped(), sumOp<label>())
        << " escaped, " << patchInteraction_.nDeposited() << " deposited"
        << endl;
}


// ************************************************************************* //
