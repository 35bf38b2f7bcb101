/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "parityRatioFunctionObject.H"
#include "checkedRead.H"
#include "dragParticleForce.H"
#include "particleCells.H"
#include "parityRatio.H"
#include "eigenVector.H"
#include "MinMax.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(parityRatioFunctionObject, 0);
    addToRunTimeSelectionTable
    (
        cloudFunctionObject,
        parityRatioFunctionObject,
        dictionary
    );
}


Foam::parityRatioFunctionObject::parityRatioFunctionObject
(
    const context& cloud,
    const dictionary& dict
)
:
    cloudFunctionObject(cloud)
{
    checkKeys(dict, {});     // no settings: it runs without a dictionary
}


void Foam::parityRatioFunctionObject::report()
{
    if (!cloud_.motion.force("drag"))
    {
        Info<< "Parity ratio L (Eq. 3.4): undefined, no drag force" << endl;
        return;
    }
    const emp::DragLaw law
    (
        dragParticleForce::readLaw
        (
            cloud_.properties.subDict("forces").subDict("drag")
        )
    );
    const externalField* E = cloud_.fields.find("electricField");
    const externalField* B = cloud_.fields.find("magneticField");
    const incompressibleFluid& fluid = cloud_.fluid;
    const scalar rhoF = fluid.rho();
    const scalar mu = rhoF*fluid.nu();

    scalarMinMax L, Lbound;
    label nStill = 0;
    DynamicList<label> work;
    for (const emParticle& p : cloud_.particles)
    {
        const vector x = p.r();
        const Eigen::Vector3d vf(toEigen
        (
            meanOverParticle(fluid.U(), x, p.R(), p.cell(), work)
        ));
        if (!(vf.norm() > 0))
        {
            ++nStill;
            continue;
        }
        const scalar Re = emp::reynoldsNumber(p.R(), rhoF, 0.5*vf.norm(), mu);
        const scalar Cd = law.Cd(Re);
        const Eigen::Vector3d Ex(E ? toEigen(E->value(x, p.cell())) : vf*0);
        const Eigen::Vector3d Bx(B ? toEigen(B->value(x, p.cell())) : vf*0);
        const scalar q = p.Q()/p.volume();

        L.add(emp::parityRatioAtHalfFluidVelocity(q, p.R(), Ex, Bx, vf, Cd, rhoF));
        Lbound.add
        (
            emp::parityRatioBoundAtHalfFluidVelocity
            (
                q, p.R(), Ex, Bx, vf, Cd, rhoF
            )
        );
    }
    reduce(L, minMaxOp<scalar>());
    reduce(Lbound, minMaxOp<scalar>());
    reduce(nStill, sumOp<label>());
    const label n = returnReduce(cloud_.particles.size(), sumOp<label>());
    if (nStill == n)
    {
        Info<< "Parity ratio L (Eq. 3.4): undefined, the fluid is at rest at"
            << " every particle (no drag at v_p = v_f/2)" << endl;
        return;
    }

    Info<< "Parity ratio at v_p = v_f/2 over " << n << " particles:"
        << " L (Eq. 3.4) " << L.min();
    if (L.max() > L.min())
    {
        Info<< " to " << L.max();
    }
    Info<< ", bound (Eq. 3.5) " << Lbound.min();
    if (Lbound.max() > Lbound.min())
    {
        Info<< " to " << Lbound.max();
    }
    Info<< "  (L > 1: electromagnetic forces dominate drag)";
    if (nStill)
    {
        Info<< "; undefined for " << nStill << " particles in fluid at rest";
    }
    Info<< endl;
}


// ************************************************************************* //
