/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Application
    emParityRatio

Description
    Prints the parity ratio L of electromagnetic forces to drag, Eqs. (3.4)
    and (3.5) of Zohdi (2014), for the particles of a case at its start
    time, evaluated at v_p = v_f/2 as the paper does, without running it.
    L > 1: electromagnetic forces dominate; L < 1: the particles follow the
    fluid. The case needs a drag force (L is undefined without one).

Usage
    emParityRatio [-case dir] [-time t]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "incompressibleFluid.H"
#include "emParticleCloud.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Print the parity ratio L (Eqs. 3.4, 3.5) of a case's particles"
    );
    timeSelector::addOptions(false, true);

    #include "setRootCase.H"
    #include "createTime.H"

    // The selected time (-time, -latestTime, ...), else the start time
    // (controlDict), never 'constant', which holds no fields
    instantList times = timeSelector::select0(runTime, args);
    if (times.size() && times.first().name() == runTime.constant())
    {
        times = instantList(1, instant(runTime.startTime().value()));
    }
    runTime.setTime(times.first(), 0);

    #include "createMesh.H"

    // The cloud's parity report (parityRatioFunctionObject) prints L as
    // the cloud is constructed
    incompressibleFluid fluid(mesh);
    emParticleCloud cloud(fluid);

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
