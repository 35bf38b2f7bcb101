/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::cloudFunctionObject

Description
    Output and reports of a cloud that do not change it (OpenFOAM's
    CloudFunctionObject): hooks the cloud calls as it is constructed (a
    report to the log, no file), at the start of the time loop once the
    solver has checked every input (the first output) and after every
    step's move. Each is selected by a dictionary of its own
    name in the cloud properties (e.g. 'trajectories { interval 10; }');
    the parity report (parityRatio) runs without one.

    Models: trajectories (trajectoriesFunctionObject.H), parityRatio
    (parityRatioFunctionObject.H), deposition (depositionFunctionObject.H).

SourceFiles
    cloudFunctionObject.C

\*---------------------------------------------------------------------------*/

#ifndef cloudFunctionObject_H
#define cloudFunctionObject_H

#include "emParticle.H"
#include "Cloud.H"
#include "incompressibleFluid.H"
#include "externalFieldTable.H"
#include "particleMotion.H"
#include "runTimeSelectionTables.H"
#include "PtrList.H"
#include "particleInjectorList.H"

namespace Foam
{

class cloudFunctionObject
{
public:

    //- What of the cloud a function object may read
    struct context
    {
        const Cloud<emParticle>& particles;
        const incompressibleFluid& fluid;
        const externalFieldTable& fields;
        const particleMotion& motion;
        const dictionary& properties;

        //- The patch interactions (counts; landings are taken from it)
        particlePatchInteraction& patches;

        //- The injectors and the count of particles introduced
        const particleInjectorList& injectors;
    };


protected:

    const context cloud_;


public:

    TypeName("cloudFunctionObject");

    declareRunTimeSelectionTable
    (
        autoPtr,
        cloudFunctionObject,
        dictionary,
        (
            const context& cloud,
            const dictionary& dict
        ),
        (cloud, dict)
    );


    explicit cloudFunctionObject(const context& cloud)
    :
        cloud_(cloud)
    {}

    virtual ~cloudFunctionObject() = default;


    // Member Functions

        //- As the cloud is constructed, the particles complete: a report
        //  to the log only (the solver may still refuse an input)
        virtual void report()
        {}

        //- At the start of the time loop, every input checked
        //  (emParticleCloud::start): the first output
        virtual void atStart()
        {}

        //- After the particles moved over a step
        virtual void postMove()
        {}
};


/*---------------------------------------------------------------------------*\
                   Class cloudFunctionObjectList Declaration
\*---------------------------------------------------------------------------*/

class cloudFunctionObjectList
:
    public PtrList<cloudFunctionObject>
{
public:

    //- Construct every function object the cloud properties name, and the
    //  parity report
    explicit cloudFunctionObjectList
    (
        const cloudFunctionObject::context& cloud
    );

    void report();

    void atStart();

    void postMove();
};

} // End namespace Foam

#endif

// ************************************************************************* //
