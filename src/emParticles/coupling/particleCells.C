/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "particleCells.H"

void Foam::cellsInsideParticle
(
    const fvMesh& mesh,
    const point& x,
    const scalar R,
    const label celli,
    DynamicList<label>& cells
)
{
    const vectorField& C = mesh.C();
    const labelListList& cellCells = mesh.cellCells();
    const scalar R2 = sqr(R);

    cells.clear();

    if (smallerThanCell(R, mesh.V()[celli]))
    {
        cells.append(celli);
        return;
    }

    // Walk outwards while the cells reached have centres inside; the walk
    // starts from the containing cell even when its own centre is outside
    if (magSqr(C[celli] - x) <= R2)
    {
        cells.append(celli);
    }
    DynamicList<label> front(1, celli);
    labelHashSet visited(front);
    while (front.size())
    {
        DynamicList<label> next;
        for (const label c : front)
        {
            for (const label n : cellCells[c])
            {
                if (visited.insert(n) && magSqr(C[n] - x) <= R2)
                {
                    cells.append(n);
                    next.append(n);
                }
            }
        }
        front.transfer(next);
    }

    if (cells.empty())
    {
        cells.append(celli);
    }
}


Foam::vector Foam::meanOverParticle
(
    const volVectorField& U,
    const point& x,
    const scalar R,
    const label celli,
    DynamicList<label>& work
)
{
    const fvMesh& mesh = U.mesh();
    cellsInsideParticle(mesh, x, R, celli, work);
    if (work.size() == 1)
    {
        return U[work[0]];
    }
    vector sum(Zero);
    scalar V = 0;
    for (const label c : work)
    {
        sum += mesh.V()[c]*U[c];
        V += mesh.V()[c];
    }
    return sum/V;
}


// ************************************************************************* //
