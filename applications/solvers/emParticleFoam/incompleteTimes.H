/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    A resubmitted job resumes by itself: with 'startFrom latestTime' the
    latest time of the case (of every processor* folder of a decomposed
    case) that a run did not finish writing is moved aside before the run
    reads anything, and the run resumes from the last complete time. A time
    is complete when it holds uniform/emParticleFoam, which the solver
    writes last, after the fields, the cloud, its marker and the contact
    history (coupledSolver.H); the earliest time of the case (the initial
    conditions) is never moved. Moved aside means renamed to
    <time>.incomplete (.incomplete1, ... if taken), never deleted; OpenFOAM
    does not list it as a time. The log warns naming every folder moved.

Usage
    In system/controlDict:
    \verbatim
    moveIncompleteTime  yes;    // yes (default) | no: stop on an
                                // incomplete latest time instead, naming it
    \endverbatim

SourceFiles
    incompleteTimes.C

\*---------------------------------------------------------------------------*/

#ifndef incompleteTimes_H
#define incompleteTimes_H

#include "argList.H"

namespace Foam
{

//- Before the time is created: move aside the incomplete latest times of
//  the case (collective in parallel: every processor its own folder)
void moveIncompleteTimes(const argList& args);

} // End namespace Foam

#endif

// ************************************************************************* //
