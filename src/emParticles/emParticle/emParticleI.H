/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

inline Foam::emParticle::trackingData::trackingData
(
    const Cloud<emParticle>& cloud,
    particlePatchInteraction& patches,
    const bool probe,
    const convexCells* fastCells
)
:
    particle::trackingData(cloud),
    patches(patches),
    probe(probe),
    patchHits(0),
    fastCells(fastCells),
    lazyMoves(0),
    cellTests(0)
{}


inline Foam::emParticle::emParticle
(
    const polyMesh& mesh,
    const vector& position,
    const label celli,
    const vector& U,
    const scalar R,
    const scalar rho,
    const scalar Q,
    const scalar gamma,
    const scalar c,
    const scalar beta,
    const label id
)
:
    particle(mesh, position, celli),
    U_(U),
    Ustep_(U),
    R_(R),
    rho_(rho),
    Q_(Q),
    gamma_(gamma),
    c_(c),
    beta_(beta),
    id_(id),
    r_(particle::position()),
    state_(trackState::inSync),
    clearance_{0, 0, 0}
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline const Foam::vector& Foam::emParticle::U() const
{
    return U_;
}


inline Foam::vector& Foam::emParticle::U()
{
    return U_;
}


inline const Foam::vector& Foam::emParticle::Ustep() const
{
    return Ustep_;
}


inline Foam::vector& Foam::emParticle::Ustep()
{
    return Ustep_;
}


inline Foam::scalar Foam::emParticle::R() const
{
    return R_;
}


inline Foam::scalar Foam::emParticle::rho() const
{
    return rho_;
}


inline Foam::scalar Foam::emParticle::Q() const
{
    return Q_;
}


inline Foam::scalar Foam::emParticle::gamma() const
{
    return gamma_;
}


inline Foam::scalar Foam::emParticle::c() const
{
    return c_;
}


inline Foam::scalar Foam::emParticle::beta() const
{
    return beta_;
}


inline Foam::label Foam::emParticle::id() const
{
    return id_;
}


inline Foam::scalar Foam::emParticle::volume() const
{
    return 4.0/3.0*constant::mathematical::pi*pow3(R_);
}


inline Foam::scalar Foam::emParticle::mass() const
{
    return rho_*volume();
}


inline Foam::vector Foam::emParticle::r() const
{
    return state_ == trackState::stale ? particle::position() : r_;
}


inline void Foam::emParticle::forgetClearance()
{
    clearance_[0] = clearance_[1] = clearance_[2] = 0;
}


inline bool Foam::emParticle::lagging() const
{
    return state_ == trackState::lagging;
}


inline bool Foam::emParticle::likelyTested(const scalar trackTime) const
{
    // No bounds known (all 0: the move is tested), or one bound
    // (clearance_[1] < 0: not a box cell) against the move of the step
    // before (Ustep is the last step's until the pass sets it)
    const scalar c = clearance_[0];
    return
        (c == 0 && clearance_[1] == 0)
     || (clearance_[1] < 0 && !(c*c > magSqr(Ustep_)*sqr(trackTime)));
}


// ************************************************************************* //
