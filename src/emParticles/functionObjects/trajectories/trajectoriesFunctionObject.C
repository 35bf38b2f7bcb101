/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "trajectoriesFunctionObject.H"
#include "checkedRead.H"
#include "gatherAll.H"
#include "OSspecific.H"
#include "Time.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(trajectoriesFunctionObject, 0);
    addToRunTimeSelectionTable
    (
        cloudFunctionObject,
        trajectoriesFunctionObject,
        dictionary
    );
}


Foam::trajectoriesFunctionObject::trajectoriesFunctionObject
(
    const context& cloud,
    const dictionary& dict
)
:
    cloudFunctionObject(cloud),
    interval_(readWholeInRange(dict, "interval", 1, labelMax)),
    file_()
{
    checkKeys(dict, {"interval"});
}


void Foam::trajectoriesFunctionObject::write()
{
    const Cloud<emParticle>& particles = cloud_.particles;
    const Time& time = particles.db().time();
    if (time.timeIndex() % interval_ != 0)
    {
        return;
    }

    labelList ids(particles.size());
    List<vector> x(particles.size()), U(particles.size());
    label i = 0;
    for (const emParticle& p : particles)
    {
        ids[i] = p.id();
        x[i] = p.r();
        U[i] = p.U();
        ++i;
    }
    const labelList allIds(masterGather(ids));
    const List<vector> allX(masterGather(x));
    const List<vector> allU(masterGather(U));
    if (!Pstream::master())
    {
        return;
    }

    if (!file_.valid())
    {
        const fileName dir
        (
            time.globalPath()/"postProcessing"/particles.name()
           /time.timeName()
        );
        mkDir(dir);
        file_.reset(new OFstream(dir/"trajectories.dat"));
        file_().precision(12);
        file_()
            << "# Trajectories of cloud " << particles.name()
            << ": one row per particle every " << interval_ << " time steps"
            << nl << "# t id x y z Ux Uy Uz" << nl;
    }
    OFstream& os = file_();
    const scalar t = time.value();
    forAll(allIds, k)
    {
        const vector& xk = allX[k];
        const vector& Uk = allU[k];
        os  << t << ' ' << allIds[k] << ' '
            << xk.x() << ' ' << xk.y() << ' ' << xk.z() << ' '
            << Uk.x() << ' ' << Uk.y() << ' ' << Uk.z() << nl;
    }
    os.flush();
}


// ************************************************************************* //
