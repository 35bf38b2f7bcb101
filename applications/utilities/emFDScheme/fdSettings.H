/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    The settings of the standalone finite-difference scheme (fdScheme.H)
    and the keys of its input file (inputFile.H: `key value...` lines).
    SI units. "required" keys have no default; a missing or bad one stops
    the program before it writes anything, with a message naming the file,
    the key and the valid range. A key the settings do not read (unknown,
    or e.g. Kp without a contact model) is an error too.

    Grid and fluid (doc/physics.md Sec. 6; paper Sec. 7)
        boxLength        L1 L2 L3  required, each > 0: the box [0, L]
        cells            n1 n2 n3  required, integers in [2, 4096]:
                                   (n1+1)(n2+1)(n3+1) nodes
        rhoFluid         required, (0, inf): fluid density rho_f
        mu               required, (0, inf): dynamic viscosity
        fluidVelocity    3 numbers, required: initial velocity of the
                         interior nodes
        boundaryVelocity 3 numbers, required: the fixed (Dirichlet)
                         velocity of every boundary node
        flow             solved | prescribed, default solved. prescribed:
                         the fluid keeps its initial field and feels no
                         reverse drag (a prescribed-flow run)
        convection       on | off, default on: the term (grad v) v
        fluidSweeps      integer in [1, 1000], default 1: fixed-point
                         sweeps of Eq. (7.11) per staggered iterate

    Particles (doc/physics.md Sec. 1, 3-5)
        nParticles       integer in [0, 10000000], required: randomly
                         placed, non-overlapping (randomPacking.H), in a
                         box periodic in all directions
        radius           required if nParticles > 0, (0, inf); the
                         smallest box length must be at least
                         2 (2 radius + minGap) and, with contact,
                         3 (2 radius + neighbourSkin)
        rhoParticle      required if nParticles > 0, (0, inf)
        particleVelocity 3 numbers, required if nParticles > 0: initial
        charge | chargeDensity | specificCharge
                         exactly one, required if nParticles > 0, any real:
                         Q [C], q [C/m^3] with Q = q V, q [C/kg] with Q = q m
        gamma            any real, default 0: magnetization constant of
                         Eq. (3.15) (acts only with gradB)
        dragLaw          constant | Chow | Stokes, required if
                         nParticles > 0 (dragLaw.H)
        Cd               [0, inf), required with dragLaw constant
        contactModel     none | overlap | Hertz, default none
        Kp, pp           (0, inf) each, required with overlap (Eq. 5.2)
        Estar            (0, inf), required with Hertz (Eq. 10.7)
        friction         on | off, default off; on needs a contact model
        Kf, muS, muD     [0, inf) each, required with friction on
                         (Eqs. 5.5-5.8)
        seed             integer in [0, 2147483647], default 1: of the
                         random placement
        minGap           [0, inf), default 0: least initial surface gap
        neighbourSkin    [0, inf), default radius/2: Verlet skin of the
                         neighbour lists (neighbourSearch.H)
        neighbourRefresh integer in [0, 1000000000], default 0: also
                         rebuild the lists every that many evaluations

    External fields, static (externalFields.H), read if nParticles > 0
        case             integer in [1, 6]: E and B of the paper's Sec. 8,
                         E = (0 0 1) but E = 0 in case 1, B = (0 0 Bz),
                         Bz = 0 0 1 10 100 1000; then E and B must not be
                         given
        E, B             3 numbers each, required without case
        gradB            9 numbers dB_i/dx_j, row by row, default zero:
                         B(x) = B + gradB (x - box centre)

    Time stepping and the staggered iteration (doc/numerics.md Sec. 4, 5,
    stepControl.H)
        endTime          required, (0, inf)
        dt               required, (0, inf): the first step
        dtMax            required, [dt, inf): dt_lim
        dtMin            (0, dt), default 1e-12: a restart below it stops
                         the run with an error
        phi              [0, 1], default 0.5: the phi-scheme parameter of
                         Eqs. (5.11)-(5.12) and (7.3)-(7.4)
        tol              (0, inf), default 1e-3: TOL
        Kd               integer in [1, 1000], default 10: K_d
        p                (0, inf), default 2: exponent of Eq. (7.14)
        growthMax        [1, inf), default 2: largest Lambda
        shrinkMin        (0, 1], default 0.2: smallest Lambda
        weightFluid      [0, inf), default 0.5: w_f
        weightParticles  [0, inf), default 0.5: w_p; w_f + w_p > 0
        writeInterval    [0, inf), default 0: time between output rows
                         (0: every step; the last step is always written)

\*---------------------------------------------------------------------------*/

#ifndef emp_fd_fdSettings_H
#define emp_fd_fdSettings_H

#include "inputFile.H"

#include "dragLaw.H"
#include "pairForces.H"
#include "stepControl.H"

#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <string>

namespace emp
{
namespace fd
{

//- How the particle charge is given, doc/physics.md Sec. 1
enum class ChargeKind
{
    charge,
    chargeDensity,
    specificCharge
};


struct FDSettings
{
    // Grid and fluid

        Eigen::Vector3d boxLength;
        std::array<int, 3> cells;
        double rhoFluid;
        double mu;
        Eigen::Vector3d fluidVelocity;
        Eigen::Vector3d boundaryVelocity;
        bool flowSolved;
        bool convection;
        int fluidSweeps;


    // Particles

        int nParticles;
        double radius;
        double rhoParticle;
        Eigen::Vector3d particleVelocity;
        ChargeKind chargeKind;
        double chargeValue;
        double gamma;
        DragLawType dragLawType;
        double Cd;
        PairForceCoeffs pair;
        std::uint64_t seed;
        double minGap;
        double neighbourSkin;
        int neighbourRefresh;


    // External fields

        //- The paper's Sec. 8 case, 0 if E and B were given
        int rveCase;
        Eigen::Vector3d E;
        Eigen::Vector3d B;
        Eigen::Matrix3d gradB;


    // Time stepping

        double endTime;
        double dt;
        double phi;
        StepControlCoeffs control;
        double weightFluid;
        double weightParticles;
        double writeInterval;


    // Member functions

        //- The drag law
        DragLaw dragLaw() const;

        //- Charge of a particle of radius R
        double particleCharge(const double R) const;

        //- Mass of a particle of radius R
        double particleMass(const double R) const;
};


//- The settings of an input file; throws InputError (see Description)
FDSettings readSettings(const InputFile& input);

//- The settings of the named input file
FDSettings readSettings(const std::string& fileName);

//- E and B of case 1..6 of the paper's Sec. 8
void rveCaseFields(const int rveCase, Eigen::Vector3d& E, Eigen::Vector3d& B);

} // End namespace fd
} // End namespace emp

#endif

// ************************************************************************* //
