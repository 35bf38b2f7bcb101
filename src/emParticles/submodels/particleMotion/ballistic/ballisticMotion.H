/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::ballisticMotion

Description
    Ballistic motion: every particle keeps its velocity (no forces); only
    patch interactions change it.

Usage
    \verbatim
    motion          ballistic;
    \endverbatim

SourceFiles
    ballisticMotion.C

\*---------------------------------------------------------------------------*/

#ifndef ballisticMotion_H
#define ballisticMotion_H

#include "particleMotion.H"

namespace Foam
{

class ballisticMotion
:
    public particleMotion
{
public:

    TypeName("ballistic");

    ballisticMotion(const dictionary& cloudProperties, const context& cloud);

    virtual void setTrackingVelocity(const label i, emParticle& p) const;

    virtual void describe(Ostream& os) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
