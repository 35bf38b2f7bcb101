/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::fluidVelocityAtParticle

Description
    The fluid velocity u that drag sees at a particle's iterate (Eq. 6.5,
    doc/numerics.md Sec. 8), at the fraction theta of the step, linear in
    time between the fluid at t (U^n) and the fluid iterate at t + dt:

        u = (1 - theta) I(U^n)(x) + theta I(U)(x),

    I the chosen interpolation (meshFieldInterpolation.H) at the iterate's
    position x in the cell that holds it (the iterate is tracked there,
    phiSchemeMotion.H), for a particle whose diameter is below the width
    of the cell it starts the step in, (2R)^3 < V_c: such a particle holds
    no cell centre but its own cell's, so the mean of Eq. (6.5) would be
    that cell's value. A larger particle sees, as before, the volume mean
    over the cells inside it at the step's start (particleCells.H), linear
    in time.

    interpolation cell keeps, for every particle, the value (or mean) of
    the cell the particle starts the step in: first order in the
    particle's displacement and discontinuous from step to step, but no
    iterate needs tracking for it. The default, cellPoint, is continuous
    along the path across faces and exact for a linear flow on hexes
    (OpenFOAM's lagrangian tutorials use it); linear is the cell's linear
    reconstruction with the Gauss gradient of U.

Usage
    In constant/<cloud>Properties (optional):
    \verbatim
    fluidVelocity
    {
        interpolation   cellPoint;      // cellPoint (default) | linear | cell
    }
    \endverbatim

SourceFiles
    fluidVelocityAtParticle.C

\*---------------------------------------------------------------------------*/

#ifndef fluidVelocityAtParticle_H
#define fluidVelocityAtParticle_H

#include "meshFieldInterpolation.H"
#include "emParticle.H"

namespace Foam
{

class fluidVelocityAtParticle
{
    const fvMesh& mesh_;

    //- The interpolation of U at t and of the fluid iterate at t + dt
    meshFieldInterpolation old_, new_;


public:

    //- Construct reading the optional fluidVelocity of the cloud
    //  properties
    fluidVelocityAtParticle
    (
        const fvMesh& mesh,
        const dictionary& cloudProperties
    );


    // Member Functions

        //- Does the velocity depend on the iterate's position?
        bool interpolated() const
        {
            return new_.type() != meshFieldInterpolation::scheme::cell;
        }

        //- Is particle p, in its start cell of volume V, small enough to
        //  see the interpolated velocity?
        bool pointwise(const emParticle& p, const scalar V) const
        {
            return interpolated() && 8*pow3(p.R()) < V;
        }

        //- The fluid at t (once per step) and its iterate at t + dt
        //  (once per fluid iterate)
        void setOld(const volVectorField& U0);
        void setNew(const volVectorField& U);

        //- u at the iterate x in celli ('at': the particle tracked there)
        vector value
        (
            const scalar theta,
            const vector& x,
            const label celli,
            const particle* at
        ) const
        {
            // The tet located once for both fields; at theta = 0 (the
            // step's start) the fluid iterate may not be set yet
            const meshFieldInterpolation::tetWeights tw =
                new_.type() == meshFieldInterpolation::scheme::cellPoint
              ? meshFieldInterpolation::locate(mesh_, x, celli, at)
              : meshFieldInterpolation::tetWeights();
            return
                theta == 0
              ? old_.value(x, celli, tw)
              : (1 - theta)*old_.value(x, celli, tw)
              + theta*new_.value(x, celli, tw);
        }

        //- One line for the log
        void describe(Ostream& os) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
