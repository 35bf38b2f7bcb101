/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::wallForcesFunctionObject

Description
    The particles' contact force on each wall of type contact
    (wallInteraction.H), the counterpart of OpenFOAM's 'forces' function
    object for the fluid: a row every 'interval' steps of
    postProcessing/<cloudName>/<startTime>/wallForces.csv (master only),

        t, Fx_<patch>, Fy_<patch>, Fz_<patch>, contacts_<patch>, ...

    for each contact patch: the force the particles exert on the patch,
    minus the sum of its contact force (normal law and friction) on every
    particle, and the number of particles touching it, evaluated at the
    accepted state of the step's end (positions and velocities; the
    friction of Eq. (5.6) with the last particle sub-step). It samples
    the contact force at step ends, not its mean over the step: average
    the rows over many steps (a contact lasts several steps) for a mean
    stress. With frictionless walls the force is normal to each wall.

    Nothing crosses steps: a restart opens the file of its start time, a
    parallel run sums the processors' particles (the serial run's sum, to
    the round-off of its order). A cloud without contact walls stops the
    run, naming the dictionary.

Usage
    In constant/<cloud>Properties:
    \verbatim
    wallForces
    {
        interval    1;          // steps between rows, >= 1 (default 1)
    }
    \endverbatim

SourceFiles
    wallForcesFunctionObject.C

\*---------------------------------------------------------------------------*/

#ifndef wallForcesFunctionObject_H
#define wallForcesFunctionObject_H

#include "cloudFunctionObject.H"
#include "OFstream.H"

namespace Foam
{

class wallInteraction;

class wallForcesFunctionObject
:
    public cloudFunctionObject
{
    //- Steps between rows
    const label interval_;

    //- The contact walls
    const wallInteraction& walls_;

    //- Steps since the start
    label steps_;

    //- The file (master only), opened at the start
    autoPtr<OFstream> file_;


    // Private Member Functions

        //- The contact walls of the cloud, or stop naming dict
        static const wallInteraction& findWalls
        (
            const context& cloud,
            const dictionary& dict
        );

        //- Write the row of the present time
        void writeRow();


public:

    TypeName("wallForces");

    wallForcesFunctionObject(const context& cloud, const dictionary& dict);

    virtual void report();

    virtual void atStart();

    virtual void postMove();
};

} // End namespace Foam

#endif

// ************************************************************************* //
