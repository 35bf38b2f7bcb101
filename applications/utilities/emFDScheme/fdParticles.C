/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "fdParticles.H"

#include "lorentzForce.H"
#include "magnetizationForce.H"
#include "randomPacking.H"

#include <algorithm>
#include <cmath>

namespace emp
{
namespace fd
{

namespace
{

//- The box of the particles: the grid's, periodic in every direction
Box particleBox(const FDSettings& s)
{
    return Box(Eigen::Vector3d::Zero(), s.boxLength, {{true, true, true}});
}

} // End anonymous namespace


ParticleInit randomParticles(const FDSettings& s)
{
    ParticleInit p;
    if (s.nParticles == 0)
    {
        return p;
    }
    PackingControls controls(s.seed);
    controls.minGap = s.minGap;
    const Packing packing = randomPacking
    (
        particleBox(s),
        s.nParticles,
        RadiusDistribution::constant(s.radius),
        controls
    );
    p.r = packing.x;
    p.R = packing.R;
    p.v.assign(p.r.size(), s.particleVelocity);
    return p;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

FDParticles::FDParticles
(
    const FDSettings& s,
    const NodeGrid& grid,
    const std::vector<double>& R
)
:
    grid_(grid),
    box_(particleBox(s)),
    R_(R),
    rhoF_(s.rhoFluid),
    mu_(s.mu),
    dragLaw_(s.dragLaw()),
    E_(s.E),
    B_(s.B, 0.5*s.boxLength, s.gradB),
    gamma_(s.gamma),
    pair_(s.pair),
    nodes_(R.size()),
    Fpair_(R.size(), Eigen::Vector3d::Zero())
{
    for (const double r : R_)
    {
        m_.push_back(s.particleMass(r));
        Q_.push_back(s.particleCharge(r));
    }
    if (!R_.empty())
    {
        const double Rmax = *std::max_element(R_.begin(), R_.end());
        const double range = interactionRange(Rmax, pair_);
        if (range > 0)
        {
            search_.reset
            (
                new NeighbourSearch
                (
                    box_, range, s.neighbourSkin, s.neighbourRefresh
                )
            );
        }
    }
}


// * * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * //

Eigen::Vector3d FDParticles::wrapped(const Eigen::Vector3d& x) const
{
    const Eigen::Vector3d& L = box_.length();
    Eigen::Vector3d y(x);
    for (int dir = 0; dir < 3; ++dir)
    {
        y[dir] -= L[dir]*std::floor(x[dir]/L[dir]);
    }
    return y;
}


void FDParticles::pairForces(const ParticleStates& s, const double dt)
{
    std::fill(Fpair_.begin(), Fpair_.end(), Eigen::Vector3d::Zero());
    if (!search_)
    {
        return;
    }
    PairForceCoeffs coeffs(pair_);
    coeffs.friction.dt = dt;

    search_->update(s.r);
    search_->accumulatePairForces
    (
        s.r,
        [&](const int i, const int j, const Eigen::Vector3d& rij)
        {
            return pairForce(rij, s.v[j] - s.v[i], R_[i], R_[j], 1, coeffs);
        },
        Fpair_
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void FDParticles::linearize
(
    const VectorField& vf,
    const ParticleStates& s,
    const double dt,
    std::vector<LinearizedForce>& F1
)
{
    pairForces(s, dt);
    F1.resize(R_.size());
    for (int i = 0; i < size(); ++i)
    {
        const Eigen::Vector3d x = wrapped(s.r[i]);
        grid_.particleNodes(x, R_[i], nodes_[i]);

        Eigen::Vector3d u(Eigen::Vector3d::Zero());
        for (const int n : nodes_[i])
        {
            u += vf[n];
        }
        u /= double(nodes_[i].size());

        const Eigen::Vector3d B = B_.value(x);
        const double slip = (u - s.v[i]).norm();

        F1[i].Q = Q_[i];
        F1[i].B = B;
        F1[i].beta = dragCoefficientBeta(dragLaw_, R_[i], rhoF_, mu_, slip);
        F1[i].u = u;
        F1[i].Fexplicit =
            lorentzForce(Q_[i], E_.value(x), Eigen::Vector3d::Zero(), B)
          + magnetizationForce(gamma_, B_.gradMagSqr(x))
          + Fpair_[i];
    }
}


void FDParticles::advance
(
    const ParticleStates& old,
    const VectorField& F0,
    const std::vector<LinearizedForce>& F1,
    const double dt,
    const double phi,
    ParticleStates& next
) const
{
    next.r.resize(R_.size());
    next.v.resize(R_.size());
    for (int i = 0; i < size(); ++i)
    {
        const ParticleState s0{old.r[i], old.v[i]};
        const ParticleState s1 =
            particleUpdate(s0, F0[i], F1[i], m_[i], dt, phi);
        next.r[i] = s1.r;
        next.v[i] = s1.v;
    }
}


void FDParticles::reverseDrag
(
    const std::vector<LinearizedForce>& F1,
    const VectorField& v,
    VectorField& f
) const
{
    f.assign(grid_.nNodes(), Eigen::Vector3d::Zero());
    for (int i = 0; i < size(); ++i)
    {
        const Eigen::Vector3d F = dragForce(F1[i].beta, F1[i].u, v[i]);
        const double volume = nodes_[i].size()*grid_.nodeVolume();
        for (const int n : nodes_[i])
        {
            f[n] -= F/volume;                                       // (6.6)
        }
    }
}


void FDParticles::wrap(ParticleStates& s) const
{
    for (Eigen::Vector3d& r : s.r)
    {
        r = wrapped(r);
    }
}


Eigen::Vector3d FDParticles::momentum(const VectorField& v) const
{
    Eigen::Vector3d P(Eigen::Vector3d::Zero());
    for (int i = 0; i < size(); ++i)
    {
        P += m_[i]*v[i];
    }
    return P;
}

} // End namespace fd
} // End namespace emp

// ************************************************************************* //
