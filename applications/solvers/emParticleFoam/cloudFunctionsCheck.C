/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "cloudFunctionsCheck.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::checkCloudFunctions(const Time& runTime)
{
    const dictionary* functions = runTime.controlDict().findDict("functions");
    if (!functions)
    {
        return;
    }
    // The function object types of OpenFOAM v1912 that look the cloud up
    // as a kinematicCloud
    const wordList needKinematicCloud{word("cloudInfo")};
    for (const entry& e : *functions)
    {
        if (!e.isDict())
        {
            continue;
        }
        const word type(e.dict().getOrDefault<word>("type", word::null));
        if (needKinematicCloud.found(type))
        {
            FatalIOErrorInFunction(e.dict())
                << "Function object '" << e.keyword() << "' (type " << type
                << ") of " << functions->name() << " looks the cloud up as"
                << " a kinematicCloud, which the cloud of emParticleFoam (a"
                << " Cloud<emParticle>) is not: it would stop the run at its"
                << " first step. Remove it; instead use the solver's time"
                << " series postProcessing/emParticleFoam/<startTime>/"
                << "timeSeries.dat (particle count, mean, min and max"
                << " velocity, momentum, every step), the cloud's"
                << " 'trajectories' function object (constant/"
                << "emCloudProperties), or 'probes' and 'fieldMinMax' for"
                << " the fluid" << exit(FatalIOError);
        }
    }
}


// ************************************************************************* //
