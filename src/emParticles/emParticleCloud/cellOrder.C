/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "cellOrder.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::label Foam::cellOrderDescents(const Cloud<emParticle>& cloud)
{
    label descents = 0;
    label previous = -1;
    for (const emParticle& p : cloud)
    {
        if (p.cell() < previous)
        {
            ++descents;
        }
        previous = p.cell();
    }
    return descents;
}


void Foam::sortByCell(Cloud<emParticle>& cloud)
{
    const label nCells = cloud.pMesh().nCells();
    const label n = cloud.size();
    if (n < 2)
    {
        return;
    }

    // Counting sort: first index of each cell's particles in the new order
    labelList start(nCells + 1, Zero);
    for (const emParticle& p : cloud)
    {
        ++start[p.cell() + 1];
    }
    for (label c = 0; c < nCells; ++c)
    {
        start[c + 1] += start[c];
    }
    List<emParticle*> sorted(n, nullptr);
    for (emParticle& p : cloud)
    {
        sorted[start[p.cell()]++] = &p;
    }

    // The copies first, in the new order, so that they are allocated side
    // by side; then the originals are freed
    List<emParticle*> copies(n);
    forAll(sorted, i)
    {
        copies[i] = new emParticle(*sorted[i]);
    }
    cloud.clear();
    for (emParticle* p : copies)
    {
        cloud.addParticle(p);
    }
}


bool Foam::keepInCellOrder(Cloud<emParticle>& cloud)
{
    return keepInCellOrder(cloud, cellOrderDescents(cloud));
}


bool Foam::keepInCellOrder(Cloud<emParticle>& cloud, const label descents)
{
    if (4*descents <= cloud.size())
    {
        return false;
    }
    sortByCell(cloud);
    return true;
}


// ************************************************************************* //
