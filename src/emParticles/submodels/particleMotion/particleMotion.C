/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "particleMotion.H"
#include "selectModel.H"
#include "particleForce.H"
#include "checkedRead.H"

namespace Foam
{
    defineTypeNameAndDebug(particleMotion, 0);
    defineRunTimeSelectionTable(particleMotion, dictionary);
}


Foam::autoPtr<Foam::particleMotion> Foam::particleMotion::New
(
    const dictionary& cloudProperties,
    const context& cloud
)
{
    const word name(cloudProperties.get<word>("motion"));
    if (readYesNo(cloudProperties, "writeForces", false) && name != "dynamic")
    {
        FatalIOErrorInFunction(cloudProperties)
            << "Entry 'writeForces' in " << cloudProperties.name()
            << " is yes, but motion " << name << " has no forces to write:"
            << " it needs motion dynamic" << exit(FatalIOError);
    }
    forAll(cloud.fluid.mesh().boundaryMesh(), patchi)
    {
        if (name != "dynamic" && cloud.patches.contactDict(patchi))
        {
            FatalIOErrorInFunction(cloudProperties)
                << "Patch " << cloud.fluid.mesh().boundaryMesh()[patchi].name()
                << " has type contact in " << cloudProperties.name()
                << ", but motion " << name << " has no forces: contact"
                << " walls need motion dynamic" << exit(FatalIOError);
        }
    }
    return selectModel
    (
        dictionaryConstructorTablePtr_, name, cloudProperties, "motion"
    )(cloudProperties, cloud);
}


void Foam::particleMotion::describeEffects(Ostream& os) const
{
    os  << "    not simulated:";
    for
    (
        const word& name
      : particleForce::dictionaryConstructorTablePtr_->sortedToc()
    )
    {
        os  << ' ' << name;
    }
    os  << " pairInteractions" << nl;
}


// ************************************************************************* //
