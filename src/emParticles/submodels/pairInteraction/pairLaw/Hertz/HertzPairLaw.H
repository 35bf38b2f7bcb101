/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::HertzPairLaw

Description
    Hertz's normal contact of elastic spheres, the paper's Eq. (10.7):
    4/3 sqrt(R*) E* delta^(3/2), delta = R_i + R_j - d, 1/R* = 1/R_i + 1/R_j
    (kernels/contactForce.H, doc/physics.md Sec. 5).

Usage
    In pairInteractions of constant/<cloud>Properties:
    \verbatim
    contact { model Hertz; Estar 1e7; }         // E* [Pa] > 0
    \endverbatim

SourceFiles
    HertzPairLaw.C

\*---------------------------------------------------------------------------*/

#ifndef HertzPairLaw_H
#define HertzPairLaw_H

#include "contactLaw.H"

namespace Foam
{

class HertzPairLaw
:
    public contactPairLaw<HertzPairLaw>
{
    const emp::HertzContactCoeffs coeffs_;

public:

    TypeName("Hertz");

    explicit HertzPairLaw(const dictionary& dict);

    //- The magnitude of the normal contact force
    double normalForce(const emp::PairInput& pair) const
    {
        return emp::hertzContactForce(pair.d, pair.Ri, pair.Rj, coeffs_);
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
        return emp::hertzWallForce(s, R, coeffs_);
    }

    virtual void describe(Ostream& os) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
