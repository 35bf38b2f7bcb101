/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::trajectoriesFunctionObject

Description
    Per-particle time series: postProcessing/<cloudName>/<startTime>/
    trajectories.dat receives one row per particle every 'interval' time
    steps (and at the start of the time loop, once every input is checked:
    nothing is written for a run that is refused): t, id, position,
    velocity. Meant for a few
    particles (tutorials, debugging); each row costs a gather to the master.

Usage
    In constant/<cloud>Properties:
    \verbatim
    trajectories
    {
        interval        100;        // every 100 time steps (>= 1)
    }
    \endverbatim

SourceFiles
    trajectoriesFunctionObject.C

\*---------------------------------------------------------------------------*/

#ifndef trajectoriesFunctionObject_H
#define trajectoriesFunctionObject_H

#include "cloudFunctionObject.H"
#include "OFstream.H"

namespace Foam
{

class trajectoriesFunctionObject
:
    public cloudFunctionObject
{
    //- Steps between rows
    const label interval_;

    //- The file (master only), opened on first write
    autoPtr<OFstream> file_;

    //- Append the particles' state when the time index is due
    void write();

public:

    TypeName("trajectories");

    trajectoriesFunctionObject(const context& cloud, const dictionary& dict);

    virtual void atStart()
    {
        write();
    }

    virtual void postMove()
    {
        write();
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //
