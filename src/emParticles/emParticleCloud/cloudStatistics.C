/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "cloudStatistics.H"

Foam::cloudStatistics Foam::particleStatistics(const Cloud<emParticle>& cloud)
{
    cloudStatistics s
    {
        0, Zero, Zero, vector::uniform(GREAT), vector::uniform(-GREAT), Zero
    };
    for (const emParticle& p : cloud)
    {
        ++s.n;
        s.meanU += p.U();
        s.meanUstep += p.Ustep();
        s.minU = min(s.minU, p.U());
        s.maxU = max(s.maxU, p.U());
        s.momentum += p.mass()*p.U();
    }
    reduce(s.n, sumOp<label>());
    reduce(s.meanU, sumOp<vector>());
    reduce(s.meanUstep, sumOp<vector>());
    reduce(s.minU, minOp<vector>());
    reduce(s.maxU, maxOp<vector>());
    reduce(s.momentum, sumOp<vector>());
    if (s.n)
    {
        s.meanU /= s.n;
        s.meanUstep /= s.n;
    }
    else
    {
        s.minU = s.maxU = Zero;
    }
    return s;
}


// ************************************************************************* //
