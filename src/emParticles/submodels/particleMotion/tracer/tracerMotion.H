/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::tracerMotion

Description
    Tracer motion: every particle moves with the fluid velocity of the cell
    it is in at the step's start (no forces, no inertia).

Usage
    \verbatim
    motion          tracer;
    \endverbatim

SourceFiles
    tracerMotion.C

\*---------------------------------------------------------------------------*/

#ifndef tracerMotion_H
#define tracerMotion_H

#include "particleMotion.H"

namespace Foam
{

class tracerMotion
:
    public particleMotion
{
public:

    TypeName("tracer");

    tracerMotion(const dictionary& cloudProperties, const context& cloud);

    virtual void setTrackingVelocity(const label i, emParticle& p) const;

    virtual void describe(Ostream& os) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
