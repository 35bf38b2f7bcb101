/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    The emFDScheme program as a function: read and check the input file
    (fdSettings.H), place the particles, build the scheme, and only then
    open the output (standard output if its name is empty or "-") and run
    to endTime (fdScheme.H). Bad input therefore throws InputError before
    any output file exists.

    Log lines (to log): the grid and particle count, the parity ratio L of
    Eq. (3.4) and its bound (3.5) at v_p = v_f/2 (parityRatio.H; for the
    constant drag law and a nonzero initial fluid velocity), and a closing
    summary (steps, restarts, wall time).

\*---------------------------------------------------------------------------*/

#ifndef emp_fd_fdRun_H
#define emp_fd_fdRun_H

#include <iosfwd>
#include <string>

namespace emp
{
namespace fd
{

//- Run the case of inputFile writing its time series to outputFile;
//  throws InputError, StepFailure or std::runtime_error
void runCase
(
    const std::string& inputFile,
    const std::string& outputFile,
    std::ostream& log
);

} // End namespace fd
} // End namespace emp

#endif

// ************************************************************************* //
