/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "gravityParticleForce.H"
#include "gravityForce.H"
#include "eigenVector.H"
#include "checkedRead.H"
#include "uniformDimensionedFields.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(gravityParticleForce, 0);
    addToRunTimeSelectionTable(particleForce, gravityParticleForce, dictionary);
}


Foam::vector Foam::gravityParticleForce::readGravity(const fvMesh& mesh)
{
    const auto* registered =
        mesh.findObject<uniformDimensionedVectorField>("g");
    if (registered)
    {
        return registered->value();
    }
    IOobject io
    (
        "g",
        mesh.time().constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!io.typeHeaderOk<uniformDimensionedVectorField>(true))
    {
        FatalErrorInFunction
            << "The gravity force needs the gravitational acceleration "
            << io.objectPath() << " (class uniformDimensionedVectorField,"
            << " dimensions [0 1 -2 0 0 0 0], e.g. value (0 -9.81 0))"
            << exit(FatalError);
    }
    const uniformDimensionedVectorField g(io);
    if (g.dimensions() != dimAcceleration)
    {
        FatalErrorInFunction
            << "Entry 'dimensions' in " << io.objectPath() << " is "
            << g.dimensions() << ": an acceleration [0 1 -2 0 0 0 0] is"
            << " needed" << exit(FatalError);
    }
    return g.value();
}


Foam::gravityParticleForce::gravityParticleForce
(
    externalFieldTable&,
    const incompressibleFluid& fluid,
    const dictionary& dict
)
:
    g_(readGravity(fluid.mesh())),
    rhoF_(fluid.rho())
{
    checkKeys(dict, {});
}


void Foam::gravityParticleForce::add
(
    const particleForceInput& in,
    emp::LinearizedForce& F
) const
{
    F.Fexplicit +=
        emp::buoyantWeight(in.p.mass(), in.p.rho(), rhoF_, toEigen(g_));
}


void Foam::gravityParticleForce::describe(Ostream& os) const
{
    os  << "gravity m (1 - rho_f/rho_p) g, g " << g_ << " m/s^2 (constant/g),"
        << " rho_f " << rhoF_ << " kg/m^3";
}


// ************************************************************************* //
