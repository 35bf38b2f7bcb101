/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::overlapPairLaw

Description
    The paper's normal contact law, Eqs. (5.2)-(5.4): a repulsion
    K_p |delta|^p_p A_ij with the normalized overlap delta of Eq. (5.3) and
    the area A_ij of the circle where the two surfaces cross, Eqs.
    (10.1)-(10.6) (kernels/contactForce.H, doc/physics.md Sec. 5).

Usage
    In pairInteractions of constant/<cloud>Properties:
    \verbatim
    contact { model overlap; Kp 0.01; pp 2; }   // Kp [N/m^2] > 0, pp > 0
    \endverbatim

SourceFiles
    overlapPairLaw.C

\*---------------------------------------------------------------------------*/

#ifndef overlapPairLaw_H
#define overlapPairLaw_H

#include "contactLaw.H"

namespace Foam
{

class overlapPairLaw
:
    public contactPairLaw<overlapPairLaw>
{
    const emp::OverlapContactCoeffs coeffs_;

public:

    TypeName("overlap");

    explicit overlapPairLaw(const dictionary& dict);

    //- The magnitude of the normal contact force
    double normalForce(const emp::PairInput& pair) const
    {
        return emp::overlapContactForce(pair.d, pair.Ri, pair.Rj, coeffs_);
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
        return emp::overlapWallForce(s, R, coeffs_);
    }

    virtual void describe(Ostream& os) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
