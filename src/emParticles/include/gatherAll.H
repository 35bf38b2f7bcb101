/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    The one helper for collecting per-particle lists across processors:
    every processor's list concatenated in processor order, on every
    processor (allGather) or on the master only (masterGather). In a serial
    run both return the list itself. Used by the pair halo (domain boxes),
    the parallel re-insertion and the trajectories.

Usage
    \verbatim
    label offset;       // where this processor's entries start
    const List<vector> x(allGather(myPositions, offset));
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef gatherAll_H
#define gatherAll_H

#include "List.H"
#include "Pstream.H"

namespace Foam
{

namespace detail
{

template<class T>
List<T> concatenate(const List<List<T>>& parts, label& offset)
{
    label n = 0;
    offset = 0;
    forAll(parts, proci)
    {
        if (proci == Pstream::myProcNo())
        {
            offset = n;
        }
        n += parts[proci].size();
    }
    List<T> all(n);
    label k = 0;
    for (const List<T>& part : parts)
    {
        for (const T& item : part)
        {
            all[k++] = item;
        }
    }
    return all;
}

} // End namespace detail


//- Every processor's 'mine' in processor order, on every processor;
//  'offset' is where this processor's entries start
template<class T>
List<T> allGather(const UList<T>& mine, label& offset)
{
    if (!Pstream::parRun())
    {
        offset = 0;
        return List<T>(mine);
    }
    List<List<T>> parts(Pstream::nProcs());
    parts[Pstream::myProcNo()] = mine;
    Pstream::gatherList(parts);
    Pstream::scatterList(parts);
    return detail::concatenate(parts, offset);
}


//- Every processor's 'mine' in processor order, on the master; an empty
//  list elsewhere
template<class T>
List<T> masterGather(const UList<T>& mine)
{
    if (!Pstream::parRun())
    {
        return List<T>(mine);
    }
    List<List<T>> parts(Pstream::nProcs());
    parts[Pstream::myProcNo()] = mine;
    Pstream::gatherList(parts);
    label offset;
    return Pstream::master() ? detail::concatenate(parts, offset) : List<T>();
}

} // End namespace Foam

#endif

// ************************************************************************* //
