/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    x^p for the exponents of the pair laws: the near field's beta1, beta2
    (Eq. 11.1; the paper's 2 and 4) and the overlap law's pp (Eq. 5.3; 2).
    A whole p with |p| <= 8 is taken by repeated multiplication (and one
    division for p < 0), within a few ulp of std::pow and without its
    exp and log, which were a fifth of a pair-dominated step (perf, the
    scale benchmark's pairs scene at 1e5); any other p by std::pow.

\*---------------------------------------------------------------------------*/

#ifndef emp_powerOf_H
#define emp_powerOf_H

#include <cmath>

namespace emp
{

inline double powerOf(const double x, const double p)
{
    // (p in range first: an int of a larger p is undefined)
    const int k = p >= -8 && p <= 8 ? int(p) : 0;
    if (k == p)
    {
        const int n = k < 0 ? -k : k;
        double r = 1;
        for (int i = 0; i < n; ++i)
        {
            r *= x;
        }
        return k < 0 ? 1/r : r;
    }
    return std::pow(x, p);
}

} // End namespace emp

#endif

// ************************************************************************* //
