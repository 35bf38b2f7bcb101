/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "incompleteTimes.H"
#include "Time.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "Switch.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- A free name beside the time folder: <time>.incomplete, then
//  <time>.incomplete1, ...
Foam::fileName asideName(const Foam::fileName& dir)
{
    using namespace Foam;
    fileName aside(dir + ".incomplete");
    for (label n = 1; exists(aside); ++n)
    {
        aside = dir + ".incomplete" + Foam::name(n);
    }
    return aside;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::moveIncompleteTimes(const argList& args)
{
    const fileName controlDictPath
    (
        args.rootPath()/args.globalCaseName()/"system"/"controlDict"
    );
    IFstream is(controlDictPath);
    if (!is.good())
    {
        return;     // Time reports it
    }
    const dictionary controls(is);
    if (controls.getOrDefault<word>("startFrom", "latestTime") != "latestTime")
    {
        return;
    }
    const bool move = controls.getOrDefault<Switch>("moveIncompleteTime", true);

    // The processors agree on the time: the latest of any of them (a run
    // killed while writing may have created it on some processors only)
    const fileName path(args.path());
    for (;;)
    {
        const instantList times(Time::findTimes(path));
        scalar latest = times.size() ? times.last().value() : -GREAT;
        scalar first = times.size() ? times.first().value() : GREAT;
        reduce(latest, maxOp<scalar>());
        reduce(first, minOp<scalar>());
        if (!(latest > first))
        {
            return;     // the initial conditions only
        }
        fileName dir;
        for (const instant& t : times)
        {
            if (t.value() == latest)
            {
                dir = path/t.name();
            }
        }
        const bool complete =
            !dir.empty() && isFile(dir/"uniform"/"emParticleFoam");
        if (returnReduce(complete, andOp<bool>()))
        {
            return;
        }
        if (!move)
        {
            FatalErrorInFunction
                << "The latest time " << latest << " of "
                << args.rootPath()/args.globalCaseName() << " is incomplete"
                << " (no uniform/emParticleFoam, written last): the run that"
                << " wrote it was interrupted. With moveIncompleteTime no in "
                << controlDictPath << " the run stops; move the folder aside"
                << " (in every processor* folder) or set moveIncompleteTime"
                << " yes" << exit(FatalError);
        }
        word aside;
        if (!dir.empty())
        {
            const fileName to(asideName(dir));
            if (!mv(dir, to))
            {
                FatalErrorInFunction
                    << "Cannot move the incomplete latest time " << dir
                    << " aside to " << to << exit(FatalError);
            }
            aside = to.name();
        }
        Warning
            << "The latest time " << latest << " was incomplete (the run"
            << " that wrote it was interrupted while writing): moved aside"
            << " to " << aside
            << (Pstream::parRun() ? " in every processor* folder" : "")
            << "; the run resumes from the time before it" << nl << endl;
    }
}


// ************************************************************************* //
