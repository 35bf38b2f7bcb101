/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    GoogleTest main for the tests that use OpenFOAM: fatal errors throw
    (so a test can expect them) instead of ending the process. The
    scratch cases are removed after a passing run.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"

int main(int argc, char** argv)
{
    testing::InitGoogleTest(&argc, argv);
    Foam::FatalError.throwExceptions();
    Foam::FatalIOError.throwExceptions();
    const int status = RUN_ALL_TESTS();

    // Keep the cases of a failed run for inspection
    if (status == 0)
    {
        Foam::rmDir(emptest::scratchRoot());
    }
    else
    {
        std::cerr << "Test cases kept in " << emptest::scratchRoot() << '\n';
    }
    return status;
}

// ************************************************************************* //
