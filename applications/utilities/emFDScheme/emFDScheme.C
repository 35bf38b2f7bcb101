/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Application
    emFDScheme

Description
    The paper's own finite-difference scheme for particles in a fluid,
    standalone (no OpenFOAM), to cross-check emParticleFoam: see
    fdScheme.H for the method and the output, fdSettings.H for every key
    of the input file.

Usage
    emFDScheme <inputFile> [outputFile]

    The time series goes to outputFile (standard output if absent or
    "-"), the log to standard error. Exit status 0 on success, 1 on any
    error (bad input, failed step), with the message on standard error.

\*---------------------------------------------------------------------------*/

#include "fdRun.H"

#include <exception>
#include <iostream>
#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char* argv[])
{
    const std::string usage =
        "Usage: emFDScheme <inputFile> [outputFile]\n"
        "  keys of the input file: see fdSettings.H\n";
    const std::string first = argc > 1 ? argv[1] : "";
    if (first == "-help" || first == "--help" || first == "-h")
    {
        std::cout << usage;
        return 0;
    }
    if (argc < 2 || argc > 3)
    {
        std::cerr << usage;
        return 1;
    }

    try
    {
        emp::fd::runCase(argv[1], argc == 3 ? argv[2] : "", std::cerr);
    }
    catch (const std::exception& e)
    {
        std::cerr << "emFDScheme: error: " << e.what() << std::endl;
        return 1;
    }
    return 0;
}


// ************************************************************************* //
