/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "testCase.H"
#include "emParticleCloud.H"
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    Foam::fileName sourceCase()
    {
        const char* top = std::getenv("EMP_PROJECT_DIR");
        if (!top)
        {
            throw std::runtime_error
            (
                "EMP_PROJECT_DIR is not set: source etc/bashrc"
            );
        }
        return Foam::fileName(top)/"tests/emParticleFoam/case";
    }
}


Foam::fileName emptest::scratchRoot()
{
    static Foam::fileName root;
    if (root.empty())
    {
        char pattern[] = "/tmp/emParticleFoamTests.XXXXXX";
        const char* made = mkdtemp(pattern);
        if (!made)
        {
            throw std::runtime_error("cannot create a temporary folder");
        }
        root = made;
    }
    return root;
}


// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

void emptest::writeFoamFile
(
    const Foam::fileName& path,
    const std::string& className,
    const std::string& body
)
{
    std::ofstream os(path.c_str());
    os  << "FoamFile\n{\n    version 2.0;\n    format ascii;\n"
        << "    class " << className << ";\n    object " << path.name()
        << ";\n}\n" << body << "\n";
}


int emptest::runInCase(const Foam::fileName& dir, const std::string& command)
{
    const std::string cmd =
        "cd '" + dir + "' && " + command + " > log.test 2>&1";
    const int status = std::system(cmd.c_str());
    if (WIFEXITED(status) && WEXITSTATUS(status) == 124)
    {
        ADD_FAILURE()
            << "HANG: '" << command << "' in " << dir << " ran over its"
            << " time limit and was stopped (timeout's status 124)";
    }
    return status;
}


std::string emptest::mpirunCommand
(
    const int nProcs,
    const std::string& application,
    const int limit
)
{
    return
        "timeout -k 10 " + std::to_string(limit)
      + " mpirun --allow-run-as-root --oversubscribe -np "
      + std::to_string(nProcs) + " " + application + " -parallel";
}


int emptest::runParallel
(
    const Foam::fileName& dir,
    const int nProcs,
    const int limit
)
{
    return runInCase
    (
        dir,
        "decomposePar > log.decomposePar 2>&1 && "
      + mpirunCommand(nProcs, "emParticleFoam", limit)
    );
}


std::map<std::pair<long, int>, std::vector<double>> emptest::trajectories
(
    const Foam::fileName& dir,
    const double dt,
    const std::string& start
)
{
    std::map<std::pair<long, int>, std::vector<double>> rows;
    std::ifstream is(dir/"postProcessing/emCloud"/start/"trajectories.dat");
    std::string line;
    while (std::getline(is, line))
    {
        if (line.empty() || line[0] == '#')
        {
            continue;
        }
        std::istringstream ls(line);
        double t;
        int id;
        ls >> t >> id;
        std::vector<double> v(6);
        for (double& c : v)
        {
            ls >> c;
        }
        rows[{std::lround(t/dt), id}] = v;
    }
    return rows;
}


std::vector<std::vector<double>> emptest::timeSeries
(
    const Foam::fileName& dir,
    const std::string& start
)
{
    std::ifstream is(dir/"postProcessing/emParticleFoam"/start/"timeSeries.dat");
    std::vector<std::vector<double>> rows;
    std::string line;
    while (std::getline(is, line))
    {
        if (line.empty() || line[0] == '#')
        {
            continue;
        }
        std::istringstream ls(line);
        std::vector<double> row;
        double x;
        while (ls >> x)
        {
            row.push_back(x);
        }
        rows.push_back(row);
    }
    return rows;
}


std::string emptest::fileText(const Foam::fileName& path)
{
    std::ifstream is(path);
    std::stringstream ss;
    ss << is.rdbuf();
    return ss.str();
}


emptest::testCase::testCase
(
    const std::string& name,
    const std::map<std::string, std::pair<std::string, std::string>>& files
)
:
    dir_(scratchRoot()/name)
{
    if (Foam::isDir(dir_))
    {
        Foam::rmDir(dir_);
    }
    if (!Foam::cp(sourceCase(), dir_))
    {
        throw std::runtime_error("cannot copy the test case to " + dir_);
    }
    for (const auto& f : files)
    {
        writeFoamFile(dir_/f.first, f.second.first, f.second.second);
    }
    if (runInCase(dir_, "blockMesh") != 0)
    {
        throw std::runtime_error("blockMesh failed in " + dir_);
    }
}


emptest::meshCase::meshCase(const Foam::fileName& dir)
:
    runTime(Foam::Time::controlDictName, dir.path(), Foam::fileName(dir.name())),
    mesh
    (
        Foam::IOobject
        (
            Foam::fvMesh::defaultRegion,
            runTime.timeName(),
            runTime,
            Foam::IOobject::MUST_READ
        )
    )
{}


emptest::foamCase::foamCase(const Foam::fileName& dir)
:
    meshCase(dir),
    fluid(mesh)
{}


std::string emptest::cloudError(foamCase& c)
{
    try
    {
        Foam::emParticleCloud cloud(c.fluid);
    }
    catch (const Foam::error& err)
    {
        return err.message();
    }
    return "";
}


std::pair<std::string, std::string> emptest::controlDictFile
(
    const std::string& endTime,
    const std::string& deltaT
)
{
    return
    {
        "dictionary",
        "application emParticleFoam; startFrom startTime; startTime 0;\n"
        "stopAt endTime; endTime " + endTime + "; deltaT " + deltaT + ";\n"
        "writeControl adjustableRunTime; writeInterval " + endTime + ";\n"
        "writeFormat ascii; writePrecision 17; timeFormat general;\n"
        "timePrecision 10; runTimeModifiable false;\n"
    };
}


std::pair<std::string, std::string> emptest::fvSolutionFile
(
    const std::string& staggered
)
{
    return
    {
        "dictionary",
        "solvers {\n"
        " p { solver PCG; preconditioner DIC; tolerance 1e-12; relTol 0; }\n"
        " pFinal { $p; }\n"
        "}\n"
        "PISO { momentumPredictor no; nCorrectors 2;"
        " nNonOrthogonalCorrectors 0; pRefCell 0; pRefValue 0; }\n"
      + staggered
    };
}


std::map<std::string, std::pair<std::string, std::string>>
emptest::stillFluidFiles(const std::string& nu)
{
    return
    {
        {"constant/transportProperties", {"dictionary",
            "nu " + nu + "; rho 1000; flow prescribed;\n"}},
        {"0/U", {"volVectorField",
            "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (0 0 0);\n"
            "boundaryField { left { type cyclic; } right { type cyclic; }"
            " walls { type slip; } }"}}
    };
}


std::map<std::string, std::pair<std::string, std::string>>
emptest::withStillFluid
(
    std::map<std::string, std::pair<std::string, std::string>> files
)
{
    const auto still = stillFluidFiles("1e-2");
    files.insert(still.begin(), still.end());
    return files;
}


const char* emptest::gradedShearedBlockMesh =
    "scale 1;\n"
    "vertices ((0 0 0) (2 0 0) (2.4 1 0) (0.3 1 0)"
    " (0 0 1) (2 0 1.2) (2.4 1 1) (0.3 1 1));\n"
    "blocks (hex (0 1 2 3 4 5 6 7) (12 7 5)"
    " edgeGrading (2 0.5 0.5 2  3 0.3 0.3 3  1 1 1 1));\n"
    "boundary (\n"
    " left { type patch; faces ((0 4 7 3)); }\n"
    " right { type patch; faces ((1 2 6 5)); }\n"
    " walls { type wall; faces ((0 1 5 4) (3 7 6 2) (0 3 2 1)"
    " (4 5 6 7)); }\n"
    ");\n";


std::map<std::string, std::pair<std::string, std::string>>
emptest::periodicBoxFiles()
{
    return
    {
        {"system/blockMeshDict", {"dictionary", periodicBlockMesh}},
        {"0/U", periodicField("volVectorField", "[0 1 -1 0 0 0 0]",
            "(0 0 0)")},
        {"0/p", periodicField("volScalarField", "[0 2 -2 0 0 0 0]", "0")}
    };
}


const char* emptest::periodicBlockMesh =
    "scale 1;\n"
    "vertices ((0 0 0) (2 0 0) (2 1 0) (0 1 0)"
    " (0 0 1) (2 0 1) (2 1 1) (0 1 1));\n"
    "blocks (hex (0 1 2 3 4 5 6 7) (10 5 5) simpleGrading (1 1 1));\n"
    "boundary (\n"
    " left { type cyclic; neighbourPatch right; faces ((0 4 7 3)); }\n"
    " right { type cyclic; neighbourPatch left; faces ((1 2 6 5)); }\n"
    " front { type cyclic; neighbourPatch back; faces ((0 1 5 4)); }\n"
    " back { type cyclic; neighbourPatch front; faces ((3 7 6 2)); }\n"
    " bottom { type cyclic; neighbourPatch top; faces ((0 3 2 1)); }\n"
    " top { type cyclic; neighbourPatch bottom; faces ((4 5 6 7)); }\n"
    ");\n";


std::pair<std::string, std::string> emptest::periodicField
(
    const std::string& cls,
    const std::string& dims,
    const std::string& value
)
{
    return
    {
        cls,
        "dimensions " + dims + ";\ninternalField uniform " + value + ";\n"
        "boundaryField { \".*\" { type cyclic; } }"
    };
}


void emptest::writeLinearField
(
    const Foam::fileName& dir,
    const Foam::word& name,
    const Foam::word& instance,
    const Foam::dimensionSet& dims,
    const Foam::vector& F0,
    const Foam::vector& x0,
    const Foam::tensor& G
)
{
    const foamCase c(dir);
    auto f = [&](const Foam::vector& x) { return F0 + (G & (x - x0)); };
    Foam::wordList types(c.mesh.boundary().size(), "fixedValue");
    forAll(c.mesh.boundary(), patchi)
    {
        if (c.mesh.boundary()[patchi].coupled())
        {
            types[patchi] = c.mesh.boundary()[patchi].type();
        }
    }
    Foam::volVectorField F
    (
        Foam::IOobject
        (
            name, instance, c.mesh, Foam::IOobject::NO_READ,
            Foam::IOobject::NO_WRITE, false
        ),
        c.mesh,
        Foam::dimensionedVector(dims, Foam::Zero),
        types
    );
    forAll(F, celli)
    {
        F[celli] = f(c.mesh.C()[celli]);
    }
    forAll(F.boundaryField(), patchi)
    {
        if (!c.mesh.boundary()[patchi].coupled())
        {
            F.boundaryFieldRef()[patchi] ==
                Foam::vectorField(c.mesh.boundary()[patchi].Cf().size());
            Foam::fvPatchVectorField& pf = F.boundaryFieldRef()[patchi];
            forAll(pf, facei)
            {
                pf[facei] = f(c.mesh.boundary()[patchi].Cf()[facei]);
            }
        }
    }
    F.correctBoundaryConditions();
    if (!F.write())
    {
        throw std::runtime_error("cannot write " + F.objectPath());
    }
}


std::string emptest::cloudProperties
(
    const std::string& motion,
    const std::string& particles,
    const std::string& walls,
    const std::string& defaults
)
{
    return
        "motion " + motion + ";\n"
        "initialParticles\n{\n    " + defaults + "\n"
        "    particles\n    (\n" + particles + "\n    );\n}\n"
        "patchInteraction\n{\n    " + walls + "\n}\n";
}


std::string emptest::dipoleChainCloud(const int interval)
{
    return
        cloudProperties
        (
            "dynamic",
            "{ position (0.97 0.5 0.5); U (0 0 0); }\n"
            "{ position (1.03 0.5 0.52); U (0 0 0); beta 0.3; }\n"
            "{ position (0.03 0.3 0.5); U (0 0 0); beta 0.9; }\n"
            "{ position (1.97 0.31 0.49); U (0 0 0); }\n"
            "{ position (0.92 0.7 0.4); U (0.02 0 0); }\n"
            "{ position (1.06 0.73 0.45); U (0 0 0); }\n"
            "{ position (0.5 0.5 0.5); U (0 0 0); }\n"
            "{ position (1.5 0.5 0.5); U (0 0.01 0); }",
            "walls { type rebound; e 1; }",
            "radius 0.02; density 1000; charge 0; gamma 0; species 1;"
        )
      + "integration { phi 0.5; tolerance 1e-14; maxIterations 100;"
        " subSteps 10; }\n"
        "forces {}\n"
        "magneticField { type uniform; value constant (0.01 0 0); }\n"
        "trajectories { interval " + std::to_string(interval) + "; }\n"
        "pairInteractions {\n"
        " contact { model springDashpot; kn 100; e 0.5; }\n"
        " dipole { field magnetic; fluidRelativePermeability 1; beta 0.6;"
        " cutoff 4; }\n"
        "}\n";
}


std::pair<long, long> emptest::heldStartForces(const std::string& log)
{
    const std::string key = "F(t) of ";
    const std::size_t at = log.rfind(key);
    if (at == std::string::npos)
    {
        return {-1, -1};
    }
    std::istringstream is(log.substr(at + key.size()));
    long held = -1, total = -1;
    std::string of;
    is >> held >> of >> total;
    return {held, total};
}


// ************************************************************************* //
