/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "wallForcesFunctionObject.H"
#include "wallInteraction.H"
#include "checkedRead.H"
#include "eigenVector.H"
#include "OSspecific.H"
#include "Time.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(wallForcesFunctionObject, 0);
    addToRunTimeSelectionTable
    (
        cloudFunctionObject,
        wallForcesFunctionObject,
        dictionary
    );
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

const Foam::wallInteraction& Foam::wallForcesFunctionObject::findWalls
(
    const context& cloud,
    const dictionary& dict
)
{
    const wallInteraction* walls = cloud.motion.walls();
    if (!walls)
    {
        FatalIOErrorInFunction(dict)
            << "Dictionary " << dict.name() << " asks for the particles'"
            << " force on the contact walls, and the cloud has none: give"
            << " a patch 'type contact;' in patchInteraction (with motion"
            << " dynamic) or remove the dictionary" << exit(FatalIOError);
    }
    return *walls;
}


void Foam::wallForcesFunctionObject::writeRow()
{
    const wordList& names = walls_.patchNames();
    std::vector<Eigen::Vector3d> perPatch
    (
        names.size(), Eigen::Vector3d::Zero()
    );
    labelList contacts(names.size(), 0);
    std::vector<Eigen::Vector3d> one(names.size());
    for (const emParticle& p : cloud_.particles)
    {
        one.assign(names.size(), Eigen::Vector3d::Zero());
        walls_.addPatchForces(p, toEigen(p.r()), toEigen(p.U()), one);
        forAll(names, k)
        {
            perPatch[k] -= one[k];
            contacts[k] += one[k].squaredNorm() > 0 ? 1 : 0;
        }
    }
    List<vector> F(names.size());
    forAll(names, k)
    {
        F[k] = toFoam(perPatch[k]);
    }
    Pstream::listCombineGather(F, plusEqOp<vector>());
    Pstream::listCombineGather(contacts, plusEqOp<label>());
    if (!Pstream::master())
    {
        return;
    }
    OFstream& os = file_();
    os  << cloud_.particles.db().time().value();
    forAll(names, k)
    {
        os  << ',' << F[k].x() << ',' << F[k].y() << ',' << F[k].z() << ','
            << contacts[k];
    }
    os  << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wallForcesFunctionObject::wallForcesFunctionObject
(
    const context& cloud,
    const dictionary& dict
)
:
    cloudFunctionObject(cloud),
    interval_(label(readInRange(dict, "interval", 1, labelMax, 1))),
    walls_(findWalls(cloud, dict)),
    steps_(0),
    file_()
{
    checkKeys(dict, {"interval"});
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::wallForcesFunctionObject::report()
{
    Info<< "    wallForces: the particles' contact force on "
        << flatOutput(walls_.patchNames()) << " every " << interval_
        << " steps" << nl;
}


void Foam::wallForcesFunctionObject::atStart()
{
    if (Pstream::master())
    {
        const Time& time = cloud_.particles.db().time();
        const fileName dir
        (
            time.globalPath()/"postProcessing"/cloud_.particles.name()
           /time.timeName()
        );
        mkDir(dir);
        file_.reset(new OFstream(dir/"wallForces.csv"));
        file_().precision(12);
        OFstream& os = file_();
        os  << 't';
        for (const word& name : walls_.patchNames())
        {
            os  << ",Fx_" << name << ",Fy_" << name << ",Fz_" << name
                << ",contacts_" << name;
        }
        os  << nl;
    }
    writeRow();
}


void Foam::wallForcesFunctionObject::postMove()
{
    if (++steps_ % interval_ == 0)
    {
        writeRow();
    }
}


// ************************************************************************* //
