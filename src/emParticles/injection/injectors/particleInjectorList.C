/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "particleInjectorList.H"
#include "IOdictionary.H"
#include "Time.H"
#include "writeEveryDigit.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

Foam::IOobject stateIO
(
    const Foam::Cloud<Foam::emParticle>& cloud,
    const Foam::IOobject::readOption r
)
{
    using namespace Foam;
    return IOobject
    (
        "injection",
        cloud.db().time().timeName(),
        "uniform"/cloud::prefix/cloud.name(),
        cloud.db(),
        r,
        IOobject::NO_WRITE,
        false
    );
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleInjectorList::particleInjectorList
(
    const Cloud<emParticle>& cloud,
    const volVectorField& U,
    const dictionary& properties
)
:
    injectors_(),
    nIntroduced_(returnReduce(cloud.size(), sumOp<label>())),
    nextId_(0)
{
    const fvMesh& mesh = refCast<const fvMesh>(cloud.pMesh());
    const dictionary* dict = properties.findDict("injectors");
    if (dict)
    {
        for (const word& name : dict->sortedToc())
        {
            if (!dict->isDict(name))
            {
                FatalIOErrorInFunction(*dict)
                    << "Entry '" << name << "' in " << dict->name()
                    << " is no dictionary: give each injector as"
                    << " name { type patch; ... }" << exit(FatalIOError);
            }
            injectors_.append
            (
                particleInjector::New(name, mesh, U, dict->subDict(name))
            );
        }
    }

    label largest = -1;
    for (const emParticle& p : cloud)
    {
        largest = max(largest, p.id());
    }
    nextId_ = returnReduce(largest, maxOp<label>()) + 1;

    IOobject io(stateIO(cloud, IOobject::MUST_READ));
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        return;
    }
    const IOdictionary state(io);
    nIntroduced_ = state.get<label>("nIntroduced");
    nextId_ = state.get<label>("nextId");
    const dictionary& written = state.subDict("injectors");
    for (particleInjector& inj : injectors_)
    {
        if (written.isDict(inj.name()))
        {
            inj.readState(written.subDict(inj.name()));
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::particleInjectorList::nRefused() const
{
    label n = 0;
    for (const particleInjector& inj : injectors_)
    {
        n += inj.nRefused();
    }
    return n;
}


Foam::label Foam::particleInjectorList::inject(Cloud<emParticle>& cloud)
{
    const Time& time = cloud.db().time();
    const scalar t1 = time.value();
    const scalar t0 = t1 - time.deltaTValue();
    label added = 0;
    for (particleInjector& inj : injectors_)
    {
        const label n = inj.inject
        (
            cloud, nextId_, time.timeIndex(), t0, t1
        );
        nextId_ += n;
        added += n;
    }
    nIntroduced_ += added;
    return added;
}


void Foam::particleInjectorList::write(const Cloud<emParticle>& cloud) const
{
    IOdictionary state(stateIO(cloud, IOobject::NO_READ));
    state.add("nIntroduced", nIntroduced_);
    state.add("nextId", nextId_);
    dictionary injectors;
    for (const particleInjector& inj : injectors_)
    {
        injectors.add(inj.name(), inj.state());
    }
    state.add("injectors", injectors);

    // Every digit of the carried fractions: the continuous run's
    writeEveryDigit(state);
}


void Foam::particleInjectorList::describe(Ostream& os) const
{
    for (const particleInjector& inj : injectors_)
    {
        os  << "    ";
        inj.describe(os);
        os  << nl;
    }
}


// ************************************************************************* //
