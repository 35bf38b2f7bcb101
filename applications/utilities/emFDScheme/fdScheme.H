/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    The paper's own scheme, standalone (no OpenFOAM), to cross-check
    emParticleFoam: the finite-difference fluid of fdFluid.H two-way coupled
    to the particles of fdParticles.H by the staggered iteration with
    adaptive time steps of Sec. 4.1 and 7.3 (doc/numerics.md Sec. 4, 5).

    A step from t to t + dt iterates K = 1, 2, ..., iterate 0 being the
    state at t:
      1. fluid: fluidSweeps sweeps of Eq. (7.11) from iterate K-1, with
         the reverse drag of particle iterate K-1 frozen;
      2. particles: linearized at iterate K-1 with the fluid of iterate K
         frozen, advanced by the phi-scheme (particleUpdate.H), and their
         reverse drag recomputed at the new velocities;
      3. w_K = w_f sum|v_f^K - v_f^(K-1)|/sum|v_f^K|
             + w_p sum|v_p^K - v_p^(K-1)|/sum|v_p^K|
         over the interior nodes and the particles;
      4. emp::stepVerdict (stepControl.H, Eq. 7.14) decides: accept
         (t += dt, next dt = min(Lambda dt, dtMax)), iterate, restart from
         t with Lambda dt, or fail below dtMin.

    Guards beyond the paper's text: a sum in a denominator of w that is
    zero is replaced by the previous iterate's (both zero: that term is
    0, nothing moves); a step is clipped to land on endTime; a step that
    restarts more than maxRestarts times, or whose restart would go below
    dtMin, stops the run with StepFailure (a clear message, never a NaN).

    Exchange of momentum: within iterate K the fluid feels the drag of
    particle iterate K-1 and the particles that of iterate K, so the fluid
    gains exactly what the particles lose through drag once the iteration
    has converged; at acceptance the two differ by phi dt |F_drag^K -
    F_drag^(K-1)|, controlled by tol.

    Output of run(): one header line, then one row per written step:
        t dt K wK restarts meanVp1 minVp1 maxVp1 meanVf1 nParticles
        Pf1 Pf2 Pf3 Pp1 Pp2 Pp3
    K and wK of the accepted iterate, restarts since the previous row,
    Vp1 the particles' x1 velocities, meanVf1 the mean x1 velocity of the
    interior nodes, Pf the fluid momentum rho_f h1 h2 h3 sum v over the
    interior nodes, Pp the particle momentum sum m v. The first row is
    the initial state (dt = K = wK = 0).

Usage
    \verbatim
    const emp::fd::FDSettings s = emp::fd::readSettings("rve.input");
    emp::fd::FDScheme scheme(s, emp::fd::randomParticles(s));
    scheme.run(std::cout);
    \endverbatim

Reference
    T. I. Zohdi, Embedded electromagnetically sensitive particle motion in
    functionalized fluids, Comp. Part. Mech. 1 (2014) 27-45.

\*---------------------------------------------------------------------------*/

#ifndef emp_fd_fdScheme_H
#define emp_fd_fdScheme_H

#include "fdFluid.H"
#include "fdParticles.H"
#include "fdSettings.H"

#include "stepControl.H"

#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace emp
{
namespace fd
{

//- The staggered iteration gave up (dt floor, too many restarts)
class StepFailure
:
    public std::runtime_error
{
public:

    explicit StepFailure(const std::string& msg)
    :
        std::runtime_error(msg)
    {}
};


//- What an accepted step did
struct StepReport
{
    //- Its size
    double dt;

    //- Iterates until accepted, and w_K, Z_K of the accepted one
    int K;
    double w;
    double Z;

    //- Restarts before it was accepted
    int restarts;
};


//- What a run did
struct RunSummary
{
    //- Accepted steps
    int steps;

    //- Restarts in all
    int restarts;
};


/*---------------------------------------------------------------------------*\
                          Class FDScheme Declaration
\*---------------------------------------------------------------------------*/

class FDScheme
{
    FDSettings s_;
    NodeGrid grid_;
    FDFluid fluid_;
    FDParticles particles_;

    //- Time and the size of the next step
    double t_;
    double dt_;


    // The accepted state at t

        //- Fluid velocity at every node
        VectorField vf_;

        //- Reverse drag per volume at every node
        VectorField f_;

        ParticleStates p_;

        //- Total force on each particle
        VectorField F_;


    // Scratch of a step

        VectorField R_;
        VectorField vfPrev_;
        VectorField vfNext_;
        VectorField vfSweep_;
        VectorField fPrev_;
        VectorField fNext_;
        ParticleStates pPrev_;
        ParticleStates pNext_;
        std::vector<LinearizedForce> F1_;
        std::vector<int> particleIndex_;


    // Private member functions

        //- Iterate K: the fluid, then the particles; returns w_K
        double iterate(const double dt);

        //- Iterate a step of size dt until a verdict other than iterate;
        //  K, w: of the last iterate
        StepVerdict attempt(const double dt, int& K, double& w);

        //- Make the last iterate the state at t + dt
        void commit();

        //- Old-time forces of the current state
        void updateForces(const double dt);

        //- Throw StepFailure with the state of the failed step
        [[noreturn]] void fail
        (
            const std::string& why,
            const StepVerdict& v,
            const int restarts
        ) const;

        //- One row of the output
        void writeRow(std::ostream& os, const StepReport& r) const;


public:

    //- Restarts of one step before it fails
    static const int maxRestarts = 100;


    // Constructors

        //- Settings and initial particles (their number may differ from
        //  nParticles, which sizes randomParticles() only)
        FDScheme(const FDSettings& s, const ParticleInit& particles);

        FDScheme(const FDScheme&) = delete;
        FDScheme& operator=(const FDScheme&) = delete;


    // Member functions

        //- One accepted step of size min(dt(), endTime - time()), with
        //  its restarts; throws StepFailure
        StepReport step();

        //- Set the fluid velocity of the interior nodes from v (one entry
        //  per node; the boundary nodes keep boundaryVelocity) and the
        //  old-time forces that depend on it
        void setFluidVelocity(const VectorField& v);

        //- Whether time() has reached endTime
        bool finished() const;

        //- Step to endTime writing the time series (see Description)
        RunSummary run(std::ostream& os);

        //- The header line of the output
        static void writeHeader(std::ostream& os);


    // Access

        const FDSettings& settings() const
        {
            return s_;
        }

        const NodeGrid& grid() const
        {
            return grid_;
        }

        double time() const
        {
            return t_;
        }

        //- Size of the next step
        double dt() const
        {
            return dt_;
        }

        const VectorField& fluidVelocity() const
        {
            return vf_;
        }

        //- Reverse drag per volume at every node at time()
        const VectorField& bodyForce() const
        {
            return f_;
        }

        const ParticleStates& particles() const
        {
            return p_;
        }

        const FDParticles& particleProperties() const
        {
            return particles_;
        }

        Eigen::Vector3d fluidMomentum() const
        {
            return fluid_.momentum(vf_);
        }

        Eigen::Vector3d particleMomentum() const
        {
            return particles_.momentum(p_.v);
        }
};

} // End namespace fd
} // End namespace emp

#endif

// ************************************************************************* //
