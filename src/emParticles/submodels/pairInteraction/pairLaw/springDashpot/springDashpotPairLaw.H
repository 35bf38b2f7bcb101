/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::springDashpotPairLaw

Description
    Linear spring-dashpot normal contact (Cundall and Strack 1979), the
    DEM community's default, beyond the paper: f_n = k_n delta + eta_n
    ddelta/dt with the overlap delta = R_i + R_j - d and the damping eta_n
    chosen so that a head-on collision has the restitution coefficient e
    (kernels/springDashpotContact.H, doc/physics.md Sec. 5). The contact
    lasts t_c = sqrt((pi^2 + ln(e)^2) m_eff/k_n); the particle sub-step
    should be a small fraction of it.

Usage
    In pairInteractions of constant/<cloud>Properties:
    \verbatim
    contact { model springDashpot; kn 1e4; e 0.9; }  // kn [N/m] > 0, 0 < e <= 1
    \endverbatim

SourceFiles
    springDashpotPairLaw.C

\*---------------------------------------------------------------------------*/

#ifndef springDashpotPairLaw_H
#define springDashpotPairLaw_H

#include "contactLaw.H"
#include "springDashpotContact.H"

namespace Foam
{

class springDashpotPairLaw
:
    public contactPairLaw<springDashpotPairLaw>
{
    const emp::SpringDashpotCoeffs coeffs_;

public:

    TypeName("springDashpot");

    explicit springDashpotPairLaw(const dictionary& dict);

    //- The magnitude of the normal contact force
    double normalForce(const emp::PairInput& pair) const
    {
        return emp::springDashpotNormalForce
        (
            pair.rij, pair.vij, pair.d, pair.n,
            pair.Ri, pair.Rj, pair.mi, pair.mj, coeffs_
        );
    }

    //- Its form at a wall (kernels/wallContact.H)
    virtual scalar wallNormalForce
    (
        const emp::WallSite& s,
        const scalar R,
        const scalar m,
        const Eigen::Vector3d& v
    ) const
    {
        return emp::springDashpotWallForce(s, v, m, coeffs_);
    }

    virtual void describe(Ostream& os) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
