/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    The cells "inside" a particle (doc/physics.md Sec. 4): those whose centres lie
    within its radius, found by a breadth-first walk over cell neighbours
    from the cell containing its centre; when no centre lies inside (a
    particle smaller than the grid), the containing cell alone. Used for the
    fluid velocity seen by drag, Eq. (6.5), and for spreading reverse drag,
    Eq. (6.6).

\*---------------------------------------------------------------------------*/

#ifndef particleCells_H
#define particleCells_H

#include "fvMesh.H"
#include "DynamicList.H"
#include "volFields.H"

namespace Foam
{

//- A particle much smaller than its cell (R < V^(1/3)/4) reaches no
//  neighbour's centre: each lies at least half a cell width beyond a face
//  of the cell (compared as 64 R^3 < V: no cube root per particle)
inline bool smallerThanCell(const scalar R, const scalar V)
{
    return 64*R*R*R < V;
}

//- Cells whose centres lie within R of x, walking from celli (which must
//  contain x); {celli} when there are none. Result in 'cells'.
void cellsInsideParticle
(
    const fvMesh& mesh,
    const point& x,
    const scalar R,
    const label celli,
    DynamicList<label>& cells
);

//- Volume-weighted mean of U over the cells inside the particle
vector meanOverParticle
(
    const volVectorField& U,
    const point& x,
    const scalar R,
    const label celli,
    DynamicList<label>& work
);

} // End namespace Foam

#endif

// ************************************************************************* //
