/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Test fixture: a fresh copy of tests/emParticleFoam/case (a 2 x 1 x 1 box,
    10 x 5 x 5 cells, cyclic in x1, walls elsewhere) in a temporary folder,
    meshed by blockMesh, with files replaced as a test asks; and the
    Time + fvMesh of it.

\*---------------------------------------------------------------------------*/

#ifndef testCase_H
#define testCase_H

#include "fvCFD.H"
#include "incompressibleFluid.H"
#include <string>
#include <map>
#include <ostream>
#include <vector>

namespace Foam
{
    //- Let GoogleTest print OpenFOAM vectors in failure messages
    inline std::ostream& operator<<(std::ostream& os, const vector& v)
    {
        return os << '(' << v.x() << ' ' << v.y() << ' ' << v.z() << ')';
    }
}

namespace emptest
{

//- The temporary folder holding this run's cases
Foam::fileName scratchRoot();

//- Write an OpenFOAM dictionary file with a standard header
void writeFoamFile
(
    const Foam::fileName& path,
    const std::string& className,
    const std::string& body
);

//- Run a shell command in the case folder; returns its exit status. A
//  command stopped by its time limit (exit status 124, see mpirunCommand)
//  is reported as a hang: a test failure naming the command and the case
int runInCase(const Foam::fileName& dir, const std::string& command);

//- The seconds an mpirun of the tests may take before it counts as a hang
constexpr int mpirunLimit = 240;

//- 'application -parallel' on nProcs ranks under mpirun, stopped after
//  'limit' seconds (then killed 10 s later) with exit status 124
std::string mpirunCommand
(
    const int nProcs,
    const std::string& application,
    const int limit = mpirunLimit
);

//- decomposePar, then the solver on nProcs ranks; returns the exit status
int runParallel
(
    const Foam::fileName& dir,
    const int nProcs,
    const int limit = mpirunLimit
);

//- The rows of the solver's postProcessing/emParticleFoam/<start>/
//  timeSeries.dat, of the run that started at 'start'
std::vector<std::vector<double>> timeSeries
(
    const Foam::fileName& dir,
    const std::string& start = "0"
);

//- The rows t id x y z Ux Uy Uz of the cloud's trajectories function
//  object (postProcessing/emCloud/0/trajectories.dat) as (x y z Ux Uy Uz),
//  keyed by (step, id), the step being t/dt rounded; start: the time the
//  run started from (postProcessing/emCloud/<start>/)
std::map<std::pair<long, int>, std::vector<double>> trajectories
(
    const Foam::fileName& dir,
    const double dt,
    const std::string& start = "0"
);

//- The whole text of a file (empty if it cannot be read)
std::string fileText(const Foam::fileName& path);

//- The start forces held over a run (phiSchemeMotion.H), from the last
//  cloud line of a log: (held, evaluated) of "F(t) of N of M
//  particle-steps held from the step before"; (-1, -1) if there is none
std::pair<long, long> heldStartForces(const std::string& log);

class testCase
{
    Foam::fileName dir_;

public:

    //- Copy the case to a new folder, write the given files
    //  (path relative to the case -> {class, body}), run blockMesh
    testCase
    (
        const std::string& name,
        const std::map<std::string, std::pair<std::string, std::string>>&
            files
    );

    const Foam::fileName& dir() const
    {
        return dir_;
    }
};


//- Time, mesh and fluid of a case, as the solver creates them
//- The time and the mesh of a case (no fluid: any patches)
struct meshCase
{
    Foam::Time runTime;
    Foam::fvMesh mesh;

    explicit meshCase(const Foam::fileName& dir);
};


struct foamCase
:
    meshCase
{
    Foam::incompressibleFluid fluid;

    explicit foamCase(const Foam::fileName& dir);
};


//- The message that building the case's cloud stops with (a FatalError or
//  FatalIOError, thrown as the tests' main asks), "" if it is built
std::string cloudError(foamCase& c);


//- Write the field F0 + G (x - x0) at the cell and face centres of the
//  case's mesh as <instance>/<name> (not registered: it may be the
//  fluid's U), fixed values on its non-coupled patches
void writeLinearField
(
    const Foam::fileName& dir,
    const Foam::word& name,
    const Foam::word& instance,
    const Foam::dimensionSet& dims,
    const Foam::vector& F0,
    const Foam::vector& x0,
    const Foam::tensor& G
);


//- A controlDict {class, body} for emParticleFoam from 0 to endTime at
//  deltaT, one write at the end (adjustableRunTime), ascii, 17 digits
std::pair<std::string, std::string> controlDictFile
(
    const std::string& endTime,
    const std::string& deltaT
);

//- An fvSolution {class, body}: PCG for p to 1e-12, PISO without the
//  momentum predictor, plus the given text (e.g. a staggered dictionary)
std::pair<std::string, std::string> fvSolutionFile
(
    const std::string& staggered
);

//- A prescribed fluid at rest of viscosity nu (constant/transportProperties,
//  rho 1000) and its 0/U (the box's cyclic x pair, slip walls), by path
std::map<std::string, std::pair<std::string, std::string>> stillFluidFiles
(
    const std::string& nu
);

//- 'files' and, where it gives none, stillFluidFiles("1e-2"): the case
//  files of a test whose particles feel no fluid
std::map<std::string, std::pair<std::string, std::string>> withStillFluid
(
    std::map<std::string, std::pair<std::string, std::string>> files
);

//- A blockMeshDict body: the test case's box with cyclic pairs on all
//  three axes (left/right, front/back, bottom/top)
extern const char* periodicBlockMesh;

//- The files of the fully periodic box: its blockMeshDict, 0/U and 0/p
std::map<std::string, std::pair<std::string, std::string>>
periodicBoxFiles();

//- A blockMeshDict body: a graded, sheared block (hexahedra with
//  non-parallel faces, cells of different sizes), 12 x 7 x 5 cells over
//  x in [0, 2.4], y and z in [0, 1] (z to 1.2 at x = 2), plain patches
//  left and right, walls around
extern const char* gradedShearedBlockMesh;

//- A field file {class, body} for the fully periodic box: uniform value,
//  every patch cyclic
std::pair<std::string, std::string> periodicField
(
    const std::string& cls,
    const std::string& dims,
    const std::string& value
);

//- The emCloudProperties body for the given motion, particles and walls
std::string cloudProperties
(
    const std::string& motion,
    const std::string& particles,
    const std::string& walls = "walls { type rebound; e 1; }",
    const std::string& defaults =
        "radius 1e-3; density 5000; charge 0; gamma 0; species 1;"
);

//- The emCloudProperties body of the dipole tests from disk (parallel,
//  restart): eight induced dipoles (B along x1) in pairs across the
//  processor boundary x1 = 1 of a 2-way split and across the cyclic pair,
//  spring-dashpot contact, no drag, trajectories every 'interval' steps.
//  Particles 1 and 2 have their own contrast (beta 0.3 and 0.9, each in
//  a pair across a boundary), the others the law's 0.6
std::string dipoleChainCloud(const int interval);

} // End namespace emptest

#endif

// ************************************************************************* //
