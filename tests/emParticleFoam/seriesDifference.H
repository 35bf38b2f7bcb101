/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    The largest difference of two time series (timeSeries.dat rows), each
    column relative to its largest magnitude in the first.

\*---------------------------------------------------------------------------*/

#ifndef seriesDifference_H
#define seriesDifference_H

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace emptest
{

//- max over rows r and columns c (but 'skip') of |a[r][c] - b[r][c]| /
//  max_r |a[r][c]|; 1 if the series differ in shape or are empty
inline double seriesDifference
(
    const std::vector<std::vector<double>>& a,
    const std::vector<std::vector<double>>& b,
    const std::vector<std::size_t>& skip = {}
)
{
    if (a.empty() || a.size() != b.size())
    {
        return 1;
    }
    std::vector<double> scale(a[0].size(), 1e-300);
    for (const auto& row : a)
    {
        for (std::size_t c = 0; c < row.size() && c < scale.size(); ++c)
        {
            scale[c] = std::max(scale[c], std::abs(row[c]));
        }
    }
    double worst = 0;
    for (std::size_t r = 0; r < a.size(); ++r)
    {
        if (a[r].size() != scale.size() || b[r].size() != scale.size())
        {
            return 1;
        }
        for (std::size_t c = 0; c < scale.size(); ++c)
        {
            if (std::find(skip.begin(), skip.end(), c) == skip.end())
            {
                worst =
                    std::max(worst, std::abs(a[r][c] - b[r][c])/scale[c]);
            }
        }
    }
    return worst;
}

} // End namespace emptest

#endif

// ************************************************************************* //
