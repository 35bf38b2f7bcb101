/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::nearFieldPairLaw

Description
    The near-field force of Eq. (11.1): w_ij (a1 d^-beta1 - a2 d^-beta2)
    along n_ij within the cut-off, w_ij = s_i s_j the product of the
    particles' strengths s = b c in the chosen basis (mass, area, volume or
    charge) and species sign c (kernels/nearFieldForce.H, doc/physics.md
    Sec. 5).

Usage
    In pairInteractions of constant/<cloud>Properties:
    \verbatim
    nearField
    {
        basis   mass;       // mass | area | volume | charge
        a1 1e-3; beta1 2;   // attraction, a1 >= 0, 0 <= beta1 <= 100
        a2 1e-9; beta2 4;   // repulsion,  a2 >= 0, 0 <= beta2 <= 100
        cutoff  5e-3;       // [m] > 0
    }
    \endverbatim

SourceFiles
    nearFieldPairLaw.C

\*---------------------------------------------------------------------------*/

#ifndef nearFieldPairLaw_H
#define nearFieldPairLaw_H

#include "pairLaw.H"

namespace Foam
{

class nearFieldPairLaw
:
    public pairLaw
{
    const emp::NearFieldBasis basis_;

    const emp::NearFieldCoeffs coeffs_;

    static emp::NearFieldBasis readBasis(const dictionary& dict);

public:

    TypeName("nearField");

    explicit nearFieldPairLaw(const dictionary& dict);

    virtual void add
    (
        const emp::PairInput& pair,
        emp::PairResult& sum
    ) const
    {
        sum.F += emp::nearFieldForce(pair.n, pair.d, pair.wij, coeffs_);
    }

    virtual scalar range(const scalar Rmax) const
    {
        return coeffs_.cutoff;
    }

    virtual scalar weight
    (
        const scalar R,
        const scalar m,
        const scalar Q,
        const scalar c
    ) const
    {
        return emp::nearFieldStrength(basis_, R, m, Q, c);
    }

    virtual bool weighted() const
    {
        return true;
    }

    virtual void describe(Ostream& os) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
