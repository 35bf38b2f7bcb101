/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "fdRun.H"
#include "fdScheme.H"

#include "parityRatio.H"

#include <chrono>
#include <fstream>
#include <iostream>
#include <stdexcept>

namespace emp
{
namespace fd
{

namespace
{

//- The parity ratio line of the log, if it is defined
void logParityRatio(const FDSettings& s, std::ostream& log)
{
    const Eigen::Vector3d& vf = s.fluidVelocity;
    if
    (
        s.nParticles == 0 || s.dragLawType != DragLawType::constant
     || !(s.Cd > 0) || !(vf.norm() > 0)
    )
    {
        return;
    }
    const double R = s.radius;
    const double q = s.particleCharge(R)/(4.0/3.0*M_PI*R*R*R);
    log << "emFDScheme: parity ratio at v_p = v_f/2: L = "
        << parityRatioAtHalfFluidVelocity(q, R, s.E, s.B, vf, s.Cd, s.rhoFluid)
        << " (Eq. 3.4), bound "
        << parityRatioBoundAtHalfFluidVelocity
           (
               q, R, s.E, s.B, vf, s.Cd, s.rhoFluid
           )
        << " (Eq. 3.5)\n";
}

} // End anonymous namespace


void runCase
(
    const std::string& inputFile,
    const std::string& outputFile,
    std::ostream& log
)
{
    const FDSettings s = readSettings(inputFile);
    const ParticleInit particles = randomParticles(s);
    FDScheme scheme(s, particles);

    log << "emFDScheme: " << inputFile << ": " << s.cells[0] << " x "
        << s.cells[1] << " x " << s.cells[2] << " cells, "
        << particles.R.size() << " particles";
    if (s.rveCase > 0)
    {
        log << ", case " << s.rveCase;
    }
    log << "\n";
    logParityRatio(s, log);

    std::ofstream file;
    const bool toStdout = outputFile.empty() || outputFile == "-";
    if (!toStdout)
    {
        file.open(outputFile);
        if (!file)
        {
            throw std::runtime_error
            (
                "emFDScheme: cannot write output file '" + outputFile + "'"
            );
        }
    }

    const auto start = std::chrono::steady_clock::now();
    const RunSummary summary = scheme.run(toStdout ? std::cout : file);
    const std::chrono::duration<double> wall =
        std::chrono::steady_clock::now() - start;

    log << "emFDScheme: t = " << scheme.time() << " in " << summary.steps
        << " steps, " << summary.restarts << " restarts, "
        << wall.count() << " s\n";
}

} // End namespace fd
} // End namespace emp

// ************************************************************************* //
