/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Application
    emParticleFoam

Description
    Transient solver for small charged and magnetizable particles carried by
    an incompressible Newtonian fluid, after T. I. Zohdi, "Embedded
    electromagnetically sensitive particle motion in functionalized fluids",
    Comp. Part. Mech. (2014) 1:27-45.

    Each time step: the fluid (incompressibleFluid: PISO, with the particle
    momentum source particleForce, or a prescribed flow), then the particles
    (emParticleCloud: the forces the case names, integrated with the
    phi-scheme). The parity ratio L of Eqs. (3.4), (3.5) is printed at start.

    Case files:
        constant/transportProperties    nu, rho (incompressibleFluid.H)
        constant/emCloudProperties      the cloud (emParticleCloud.H)
        0/U, 0/p                        fluid fields
        system/fvSolution               PISO dictionary
        system/controlDict              as usual, plus
            logInterval  1;             // steps between log lines (>= 1)

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "incompressibleFluid.H"
#include "emParticleCloud.H"
#include "checkedRead.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Charged and magnetizable particles carried by an incompressible"
        " fluid under electric and magnetic fields"
    );

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    incompressibleFluid fluid(mesh);
    emParticleCloud cloud(fluid);
    cloud.printParityRatio();

    const label logInterval =
        label(readInRange(runTime.controlDict(), "logInterval", 1, labelMax, 1));

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.loop())
    {
        const bool log =
            runTime.timeIndex() % logInterval == 0 || runTime.writeTime();
        if (log)
        {
            Info<< "Time = " << runTime.timeName()
                << "  Courant Number max: " << fluid.CourantNumber() << endl;
        }

        fluid.solve();
        cloud.evolve();

        runTime.write();
        if (log)
        {
            cloud.info();
            runTime.printExecutionTime(Info);
        }
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
