/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Do two particles share an id, over all processors? Each id goes to
    processor (|id| mod P), which sorts what it receives, so that a repeat
    lies next to itself: O(N/P) per processor, no list of all ids
    anywhere. Collective. Used by the initial cloud's check and by the
    pair laws whose contact history is keyed by id.

Usage
    \verbatim
    label id;
    if (sharedId(ownIds, id)) { ... id is the smallest shared one ... }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef sharedId_H
#define sharedId_H

#include "DynamicList.H"
#include "PstreamBuffers.H"
#include "UIPstream.H"
#include "UOPstream.H"
#include "ops.H"
#include <algorithm>
#include <cstdlib>
#include <vector>

namespace Foam
{

//- Is an id of ownIds (this processor's particles') shared with another
//  particle anywhere? If so, the smallest such id into 'id'
template<class IdList>
bool sharedId(const IdList& ownIds, label& id)
{
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();
    List<DynamicList<label>> to(nProcs);
    for (const auto own : ownIds)
    {
        to[label(std::abs(long(own)) % nProcs)].append(label(own));
    }
    std::vector<label> ids(to[me].begin(), to[me].end());
    if (Pstream::parRun())
    {
        PstreamBuffers bufs(Pstream::commsTypes::nonBlocking);
        forAll(to, q)
        {
            if (q != me && to[q].size())
            {
                UOPstream os(q, bufs);
                os << to[q];
            }
        }
        labelList bytes;
        bufs.finishedSends(bytes);
        forAll(bytes, q)
        {
            if (q != me && bytes[q])
            {
                UIPstream is(q, bufs);
                const labelList theirs(is);
                ids.insert(ids.end(), theirs.begin(), theirs.end());
            }
        }
    }
    std::sort(ids.begin(), ids.end());
    const auto twice = std::adjacent_find(ids.begin(), ids.end());
    const bool found = returnReduce(twice != ids.end(), orOp<bool>());
    id = twice != ids.end() ? *twice : labelMax;
    reduce(id, minOp<label>());
    return found;
}

} // End namespace Foam

#endif

// ************************************************************************* //
