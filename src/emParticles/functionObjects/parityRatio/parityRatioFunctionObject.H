/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::parityRatioFunctionObject

Description
    The parity ratio L of electromagnetic to drag forces, Eq. (3.4), and
    its bound, Eq. (3.5) (kernels/parityRatio.H, doc/physics.md Sec. 2),
    printed as the cloud is constructed: the range over the particles, at the
    particle velocity v_p = v_f/2 with v_f the mean fluid velocity over the
    particle and the drag law of the cloud's drag force. L > 1: the
    electromagnetic forces dominate drag. Undefined without a drag force
    and for particles in fluid at rest. Always on; emParityRatio prints it
    for any case without running it.

SourceFiles
    parityRatioFunctionObject.C

\*---------------------------------------------------------------------------*/

#ifndef parityRatioFunctionObject_H
#define parityRatioFunctionObject_H

#include "cloudFunctionObject.H"

namespace Foam
{

class parityRatioFunctionObject
:
    public cloudFunctionObject
{
public:

    TypeName("parityRatio");

    parityRatioFunctionObject(const context& cloud, const dictionary& dict);

    //- Print the report
    virtual void report();
};

} // End namespace Foam

#endif

// ************************************************************************* //
