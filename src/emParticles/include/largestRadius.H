/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    The largest particle radius of a cloud over all processors (0 for an
    empty cloud): the reach of the wall searches (wallFaces.H).

\*---------------------------------------------------------------------------*/

#ifndef largestRadius_H
#define largestRadius_H

#include "scalar.H"
#include "PstreamReduceOps.H"

namespace Foam
{

template<class CloudType>
scalar largestRadius(const CloudType& particles)
{
    scalar Rmax = 0;
    for (const auto& p : particles)
    {
        Rmax = max(Rmax, p.R());
    }
    return returnReduce(Rmax, maxOp<scalar>());
}

} // End namespace Foam

#endif

// ************************************************************************* //
