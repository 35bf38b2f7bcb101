/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::dipolePairLaw

Description
    The force between the dipoles the applied field induces in the
    particles (kernels/dipoleForce.H, doc/physics.md Sec. "Induced dipole
    interactions"): each particle of radius R carries the point moment

        electric: p = 4 pi eps0 epsF beta R^3 E(x)
        magnetic: m = 4 pi beta R^3 H(x) = 4 pi beta R^3 B(x)/(mu0 muF)

    from the applied field (electricField or magneticField of the cloud
    properties) at its centre x, evaluated at every iterate of the
    staggered iteration. The pair force is the exact point-dipole force
    with the shifted-force cut-off at rc = cutoff (R_i + R_j): the force
    and the energy go to zero continuously at rc, and the force is the
    gradient of the shifted energy (dipoleForce.H says what the shift does
    to the force inside rc). Head-to-tail pairs attract, side-by-side pairs
    repel: chains form along the field.

    Composes with the contact and friction laws (evaluated after them);
    the neighbour search and, in parallel, the halo take their range from
    the largest of the laws' ranges, here cutoff x the largest diameter.

    The contrast beta is the particle's own ('beta' of initialParticles,
    an injector or emPlaceParticles, written with each time as the
    lagrangian field beta: particleProperties.H); this law's 'beta' is the
    cloud-wide default, taken by every particle whose dictionary gives
    none (and by a cloud read from a time written without the field).
    The moment scales with beta R^3. The applied field may vary in space and
    time (uniform, linearGradient, dipole); a volField is refused (the
    moments are evaluated at the positions of other processors' particles
    too, where no cell is known).

Usage
    In pairInteractions of constant/<cloud>Properties:
    \verbatim
    dipole
    {
        field       magnetic;  // magnetic (magneticField, B [T]) |
                               // electric (electricField, E [V/m])
        fluidRelativePermeability 1;   // magnetic: mu_r of the fluid, > 0
     // fluidRelativePermittivity 2.5; // electric: eps_r of the fluid, > 0
        beta        0.5;       // default contrast (p - f)/(p + 2 f) of
                               // the particles, in (-1/2, 1)
        cutoff      4;         // rc/(R_i + R_j), in [1, 20]
    }
    \endverbatim

SourceFiles
    dipolePairLaw.C

\*---------------------------------------------------------------------------*/

#ifndef dipolePairLaw_H
#define dipolePairLaw_H

#include "pairLaw.H"
#include "dipoleForce.H"

namespace Foam
{

class dipolePairLaw
:
    public pairLaw
{
    //- electricField or magneticField
    const word field_;

    //- The fluid's coupling k (muF, or 1/(eps0 epsF))
    const scalar k_;

    //- The contrast of the particles that give none
    const scalar beta_;

    //- The cut-off in contact distances
    const scalar cutoff_;

    static word readField(const dictionary& dict);

    static scalar readCoupling(const dictionary& dict, const word& field);

public:

    TypeName("dipole");

    explicit dipolePairLaw(const dictionary& dict);

    virtual void add
    (
        const emp::PairInput& pair,
        emp::PairResult& sum
    ) const
    {
        sum.F += emp::dipoleForce
        (
            pair.n, pair.d, *pair.mui, *pair.muj,
            {k_, cutoff_*(pair.Ri + pair.Rj)}
        );
    }

    virtual scalar range(const scalar Rmax) const
    {
        return 2*cutoff_*Rmax;
    }

    virtual bool usesMoments() const
    {
        return true;
    }

    virtual word momentField() const
    {
        return field_;
    }

    virtual Eigen::Vector3d moment
    (
        const scalar R,
        const scalar beta,
        const Eigen::Vector3d& F
    ) const
    {
        return emp::inducedMoment(beta, R, F, k_);
    }

    //- The shifted energy of the pair (the potential of add())
    scalar energy
    (
        const emp::PairInput& pair
    ) const
    {
        return emp::dipoleEnergy
        (
            pair.n, pair.d, *pair.mui, *pair.muj,
            {k_, cutoff_*(pair.Ri + pair.Rj)}
        );
    }

    virtual void describe(Ostream& os) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
