/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::particleProperties

Description
    The physical properties of one particle read from a dictionary, checked.

    The charge is given in exactly one of three ways
    (doc/physics.md Sec. 1):
      - charge          Q [C] per particle
      - chargeDensity   q [C/m^3], Q = q V        (the paper's Sec. 3)
      - specificCharge  q [C/kg], Q = q m         (the paper's Sec. 8)

Usage
    \verbatim
    radius          1e-3;   // R [m], > 0, at most Rmax (the reader's bound:
                            // the particle fits in the mesh's bounding box)
    density         5000;   // rho_p [kg/m^3], > 0
    chargeDensity   1;      // or charge, or specificCharge
    gamma           0;      // magnetization constant of Eq. (3.15)
    species         1;      // near-field sign c of Eq. (11.1): 1 or -1
    beta            0.5;    // optional, in (-1/2, 1): the contrast of the
                            // induced dipole of the dipole pair law
                            // (dipolePairLaw.H); default the law's 'beta'
                            // (cloudContrast), 0 without that law
    \endverbatim

    The contrast beta = (p - f)/(p + 2 f) of the particle's permeability
    (or permittivity) p to the fluid's f, of the field the dipole law
    names; it scales the particle's induced moment, 4 pi beta R^3 F/k
    (kernels/dipoleForce.H).

\*---------------------------------------------------------------------------*/

#ifndef particleProperties_H
#define particleProperties_H

#include "checkedRead.H"
#include "mathematicalConstants.H"
#include "scalarList.H"

namespace Foam
{

struct particleProperties
{
    scalar R;
    scalar rho;
    scalar Q;
    scalar gamma;
    scalar c;
    scalar beta;

    particleProperties() = default;

    particleProperties
    (
        const scalar R,
        const scalar rho,
        const scalar Q,
        const scalar gamma,
        const scalar c,
        const scalar beta
    )
    :
        R(R),
        rho(rho),
        Q(Q),
        gamma(gamma),
        c(c),
        beta(beta)
    {}

    //- The keys read from a dictionary
    static wordList keys()
    {
        return
        {
            "radius", "density", "charge", "chargeDensity",
            "specificCharge", "gamma", "species", "beta"
        };
    }

    //- Read from dict, the radius in (0, Rmax]; beta when dict gives
    //  none: betaDefault (the cloud's, cloudContrast)
    particleProperties
    (
        const dictionary& dict,
        const scalar Rmax,
        const scalar betaDefault
    )
    :
        R(readRadius(dict, Rmax)),
        rho(readPositive(dict, "density")),
        Q(readCharge(dict, 4.0/3.0*constant::mathematical::pi*pow3(R), rho)),
        gamma(dict.get<scalar>("gamma")),
        c(dict.get<scalar>("species")),
        beta(dict.found("beta") ? readContrast(dict, "beta") : betaDefault)
    {
        if (c != 1 && c != -1)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'species' in " << dict.name() << " is " << c
                << ", valid values are 1 and -1" << exit(FatalIOError);
        }
    }

    //- R in (0, Rmax], checked before the volume R^3 is formed (a huge R
    //  would overflow)
    static scalar readRadius(const dictionary& dict, const scalar Rmax)
    {
        const scalar R = readPositive(dict, "radius");
        if (!(R <= Rmax))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'radius' in " << dict.name() << " is " << R
                << ", valid range is (0, " << Rmax << "]: a particle must"
                << " fit in the mesh's bounding box (its diameter at most"
                << " the box's smallest side)" << exit(FatalIOError);
        }
        return R;
    }

    //- Is beta a contrast (p - f)/(p + 2 f) of positive material
    //  constants p, f: -1/2 (p = 0) < beta < 1 (p infinite)?
    static bool isContrast(const scalar beta)
    {
        return beta > -0.5 && beta < 1;
    }

    //- The contrast dict gives under key, in (-1/2, 1)
    static scalar readContrast(const dictionary& dict, const word& key)
    {
        const scalar beta = dict.get<scalar>(key);
        if (!isContrast(beta))
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << key << "' in " << dict.name() << " is "
                << beta << ", valid range is (-0.5, 1): the contrast"
                << " (p - f)/(p + 2 f) of positive material constants"
                << exit(FatalIOError);
        }
        return beta;
    }

    //- The cloud-wide contrast: 'beta' of the dipole pair law in the
    //  cloud properties (pairInteractions/dipole), 0 without that law
    static scalar cloudContrast(const dictionary& cloudProperties)
    {
        const dictionary* pairs =
            cloudProperties.findDict("pairInteractions");
        const dictionary* dipole = pairs ? pairs->findDict("dipole") : nullptr;
        return dipole ? readContrast(*dipole, "beta") : 0;
    }

    //- Q from exactly one of charge, chargeDensity, specificCharge
    static scalar readCharge
    (
        const dictionary& dict,
        const scalar V,
        const scalar rho
    )
    {
        const wordList keys({"charge", "chargeDensity", "specificCharge"});
        const scalarList factor({1, V, rho*V});

        label found = -1;
        forAll(keys, k)
        {
            if (dict.found(keys[k]))
            {
                if (found >= 0)
                {
                    FatalIOErrorInFunction(dict)
                        << "Both '" << keys[found] << "' and '" << keys[k]
                        << "' given in " << dict.name()
                        << ": give exactly one of " << keys
                        << exit(FatalIOError);
                }
                found = k;
            }
        }
        if (found < 0)
        {
            FatalIOErrorInFunction(dict)
                << "No charge given in " << dict.name()
                << ": give exactly one of " << keys << exit(FatalIOError);
        }
        return factor[found]*dict.get<scalar>(keys[found]);
    }
};

inline Ostream& operator<<(Ostream& os, const particleProperties& p)
{
    return os << p.R << token::SPACE << p.rho << token::SPACE << p.Q
        << token::SPACE << p.gamma << token::SPACE << p.c
        << token::SPACE << p.beta;
}


inline Istream& operator>>(Istream& is, particleProperties& p)
{
    return is >> p.R >> p.rho >> p.Q >> p.gamma >> p.c >> p.beta;
}

} // End namespace Foam

#endif

// ************************************************************************* //
