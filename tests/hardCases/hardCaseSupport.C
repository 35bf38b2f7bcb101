/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    The hard cases run the real solver on the test case of
    tests/emParticleFoam: its fixture (testCase) and GoogleTest main are
    compiled into this binary too, rather than copied.

\*---------------------------------------------------------------------------*/

#include "../emParticleFoam/testCase.C"
#include "../emParticleFoam/testMain.C"

// ************************************************************************* //
