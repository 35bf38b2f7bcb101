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

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

const Foam::word stateName("cloudState");

Foam::IOobject stateIO
(
    const Foam::Cloud<Foam::emParticle>& cloud,
    const Foam::IOobject::readOption r
)
{
    using namespace Foam;
    return IOobject
    (
        stateName,
        cloud.db().time().timeName(),
        "uniform"/cloud::prefix/cloud.name(),
        cloud.db(),
        r,
        IOobject::NO_WRITE,
        false
    );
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
        << "    The run that wrote it was interrupted while writing. Remove"
        << " the time folder (in every processor* folder of a decomposed"
        << " case) and restart from the time before it." << exit(FatalError);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

bool Foam::cloudInCurrentTime(const Cloud<emParticle>& cloud)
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
        return returnReduce
        (
            isFile(dir/"positions") || isFile(dir/"coordinates"),
            orOp<bool>()
        );
    }
    if (!returnReduce(isFile(uniform/stateName), andOp<bool>()))
    {
        stopIncomplete
        (
            cloud,
            "no " + (uniform/stateName) + ", the marker written last"
        );
    }
    return true;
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
    if (returnReduce(n != cloud.size(), orOp<bool>()))
    {
        stopIncomplete
        (
            cloud,
            "it holds " + Foam::name(cloud.size()) + " particles where "
          + state.objectPath() + " says " + Foam::name(n)
        );
    }
}


void Foam::writeCloudState(const Cloud<emParticle>& cloud)
{
    IOdictionary state(stateIO(cloud, IOobject::NO_READ));
    state.add("nParticles", cloud.size());
    state.regIOobject::writeObject
    (
        IOstream::ASCII,
        IOstream::currentVersion,
        IOstream::UNCOMPRESSED,
        true
    );
}


// ************************************************************************* //
