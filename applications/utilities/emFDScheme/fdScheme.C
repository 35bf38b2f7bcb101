/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "fdScheme.H"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <ostream>
#include <sstream>

namespace emp
{
namespace fd
{

namespace
{

//- sum|a - b|/sum|a| over the entries idx; the guards of fdScheme.H
double relativeChange
(
    const VectorField& a,
    const VectorField& b,
    const std::vector<int>& idx
)
{
    double change = 0;
    double sizeA = 0;
    double sizeB = 0;
    for (const int n : idx)
    {
        change += (a[n] - b[n]).norm();
        sizeA += a[n].norm();
        sizeB += b[n].norm();
    }
    const double size = sizeA > 0 ? sizeA : sizeB;
    return size > 0 ? change/size : 0;
}


//- A step ends on endTime if it would stop within this fraction of dt
constexpr double endTimeSnap = 1e-9;

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

FDScheme::FDScheme(const FDSettings& s, const ParticleInit& particles)
:
    s_(s),
    grid_(s.boxLength, s.cells),
    fluid_(grid_, s.rhoFluid, s.mu, s.convection),
    particles_(s, grid_, particles.R),
    t_(0),
    dt_(s.dt),
    vf_(grid_.nNodes(), s.boundaryVelocity),
    f_(grid_.nNodes(), Eigen::Vector3d::Zero()),
    particleIndex_(particles.R.size())
{
    if (particles.r.size() != particles.R.size()
     || particles.v.size() != particles.R.size())
    {
        throw std::invalid_argument
        (
            "FDScheme: the initial particles need as many centres, radii "
            "and velocities"
        );
    }
    for (const int n : grid_.interior())
    {
        vf_[n] = s.fluidVelocity;
    }
    std::iota(particleIndex_.begin(), particleIndex_.end(), 0);

    p_.r = particles.r;
    p_.v = particles.v;
    particles_.wrap(p_);
    updateForces(dt_);
}


// * * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * //

void FDScheme::updateForces(const double dt)
{
    particles_.linearize(vf_, p_, dt, F1_);
    F_.resize(p_.v.size());
    for (std::size_t i = 0; i < F_.size(); ++i)
    {
        F_[i] = linearizedForce(F1_[i], p_.v[i]);
    }
    if (s_.flowSolved)
    {
        particles_.reverseDrag(F1_, p_.v, f_);
    }
}


double FDScheme::iterate(const double dt)
{
    // 1. The fluid, particle forces frozen at iterate K-1
    vfNext_ = vfPrev_;
    if (s_.flowSolved)
    {
        for (int sweep = 0; sweep < s_.fluidSweeps; ++sweep)
        {
            vfSweep_ = vfNext_;
            fluid_.sweep(R_, vfSweep_, fPrev_, s_.phi*dt, vfNext_);
        }
    }

    // 2. The particles, fluid frozen at iterate K
    particles_.linearize(vfNext_, pPrev_, dt, F1_);
    particles_.advance(p_, F_, F1_, dt, s_.phi, pNext_);
    if (s_.flowSolved)
    {
        particles_.reverseDrag(F1_, pNext_.v, fNext_);
    }

    // 3. The iteration error
    return
        s_.weightFluid*relativeChange(vfNext_, vfPrev_, grid_.interior())
      + s_.weightParticles*relativeChange(pNext_.v, pPrev_.v, particleIndex_);
}


StepVerdict FDScheme::attempt(const double dt, int& K, double& w)
{
    if (s_.flowSolved)
    {
        fluid_.remainder(vf_, f_, (1 - s_.phi)*dt, R_);
    }
    vfPrev_ = vf_;
    fPrev_ = f_;
    pPrev_ = p_;

    double w0 = 0;
    for (K = 1; ; ++K)
    {
        w = iterate(dt);
        if (K == 1)
        {
            w0 = w;
        }
        const StepVerdict v = stepVerdict(s_.control, w0, w, K, dt);
        if (v.decision != StepDecision::iterate)
        {
            return v;
        }
        vfPrev_.swap(vfNext_);
        fPrev_.swap(fNext_);
        std::swap(pPrev_, pNext_);
    }
}


void FDScheme::commit()
{
    vf_.swap(vfNext_);
    if (s_.flowSolved)
    {
        f_.swap(fNext_);
    }
    std::swap(p_, pNext_);
    for (std::size_t i = 0; i < F_.size(); ++i)
    {
        F_[i] = linearizedForce(F1_[i], p_.v[i]);
    }
    particles_.wrap(p_);
}


void FDScheme::fail
(
    const std::string& why,
    const StepVerdict& v,
    const int restarts
) const
{
    std::ostringstream msg;
    msg << "emFDScheme: step from t = " << t_ << " failed after "
        << restarts << " restarts: " << why << " (last verdict: Z_K = "
        << v.Z << " > 1 after K_d = " << s_.control.Kd
        << " iterates, tol = " << s_.control.tol << ", next dt = " << v.dt
        << ", dtMin = " << s_.control.dtMin << "). Raise tol or Kd, lower "
        << "dtMin, or check the physics for a diverging iteration";
    throw StepFailure(msg.str());
}


void FDScheme::writeRow(std::ostream& os, const StepReport& r) const
{
    double mean = 0;
    double lo = 0;
    double hi = 0;
    if (!p_.v.empty())
    {
        lo = HUGE_VAL;
        hi = -HUGE_VAL;
        for (const Eigen::Vector3d& v : p_.v)
        {
            mean += v[0];
            lo = std::min(lo, v[0]);
            hi = std::max(hi, v[0]);
        }
        mean /= p_.v.size();
    }
    double meanVf = 0;
    for (const int n : grid_.interior())
    {
        meanVf += vf_[n][0];
    }
    meanVf /= grid_.interior().size();

    const Eigen::Vector3d Pf = fluidMomentum();
    const Eigen::Vector3d Pp = particleMomentum();
    os  << t_ << ' ' << r.dt << ' ' << r.K << ' ' << r.w << ' '
        << r.restarts << ' ' << mean << ' ' << lo << ' ' << hi << ' '
        << meanVf << ' ' << p_.v.size() << ' '
        << Pf[0] << ' ' << Pf[1] << ' ' << Pf[2] << ' '
        << Pp[0] << ' ' << Pp[1] << ' ' << Pp[2] << '\n';
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void FDScheme::setFluidVelocity(const VectorField& v)
{
    if (v.size() != vf_.size())
    {
        std::ostringstream msg;
        msg << "FDScheme::setFluidVelocity: " << v.size() << " values for "
            << vf_.size() << " nodes";
        throw std::invalid_argument(msg.str());
    }
    for (const int n : grid_.interior())
    {
        vf_[n] = v[n];
    }
    updateForces(dt_);
}


bool FDScheme::finished() const
{
    return t_ >= s_.endTime;
}


StepReport FDScheme::step()
{
    for (int restarts = 0; ; ++restarts)
    {
        const double remaining = s_.endTime - t_;
        const bool last = dt_ >= remaining*(1 - endTimeSnap);
        const double dt = last ? remaining : dt_;

        int K = 0;
        double w = 0;
        const StepVerdict v = attempt(dt, K, w);

        if (v.decision == StepDecision::accept)
        {
            commit();
            t_ = last ? s_.endTime : t_ + dt;
            dt_ = v.dt;
            return StepReport{dt, K, w, v.Z, restarts};
        }
        if (v.decision == StepDecision::fail)
        {
            fail("the restart step would fall below dtMin", v, restarts);
        }
        if (restarts == maxRestarts)
        {
            fail("too many restarts", v, restarts);
        }
        dt_ = v.dt;
    }
}


void FDScheme::writeHeader(std::ostream& os)
{
    os  << "# t dt K wK restarts meanVp1 minVp1 maxVp1 meanVf1 nParticles"
        << " Pf1 Pf2 Pf3 Pp1 Pp2 Pp3\n";
}


RunSummary FDScheme::run(std::ostream& os)
{
    RunSummary summary{0, 0};
    const std::streamsize precision = os.precision(10);
    writeHeader(os);
    writeRow(os, StepReport{0, 0, 0, 0, 0});

    double nextWrite = s_.writeInterval;
    int restarts = 0;
    while (!finished())
    {
        StepReport r = step();
        ++summary.steps;
        summary.restarts += r.restarts;
        restarts += r.restarts;
        const bool write =
            s_.writeInterval == 0
         || t_ >= nextWrite*(1 - endTimeSnap)
         || finished();
        if (write)
        {
            r.restarts = restarts;
            writeRow(os, r);
            restarts = 0;
            while (s_.writeInterval > 0 && nextWrite <= t_*(1 + endTimeSnap))
            {
                nextWrite += s_.writeInterval;
            }
        }
    }
    os.flush();
    os.precision(precision);
    return summary;
}

} // End namespace fd
} // End namespace emp

// ************************************************************************* //
