/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::contactLaw, Foam::contactPairLaw

Description
    The normal contact laws: the pair laws selected by the 'model' key of
    the 'contact' dictionary, in a selection table of their own (so the
    error for an unknown model lists the contact laws only).

    What every contact law shares is in contactPairLaw<Law>: it sets the
    pair's normal force magnitude fn (repulsive positive, read by friction)
    from the law's normalForce(), adds -fn n to the force on i, and acts
    only within R_i + R_j. A contact law derives from contactPairLaw<itself>
    (one virtual call per pair), provides

        double normalForce(const emp::PairInput& pair) const;

    and its form at a wall (the wall a partner of infinite mass and radius
    at rest, kernels/wallContact.H; wallInteraction.H)

        scalar wallNormalForce
        (
            const emp::WallSite& s, scalar R, scalar m,
            const Eigen::Vector3d& v
        ) const;

    and registers with addToRunTimeSelectionTable(contactLaw, Law,
    dictionary).

SourceFiles
    contactLaw.C

\*---------------------------------------------------------------------------*/

#ifndef contactLaw_H
#define contactLaw_H

#include "pairLaw.H"
#include "wallContact.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class contactLaw Declaration
\*---------------------------------------------------------------------------*/

class contactLaw
:
    public pairLaw
{
public:

    TypeName("contactLaw");

    declareRunTimeSelectionTable
    (
        autoPtr,
        contactLaw,
        dictionary,
        (
            const dictionary& dict
        ),
        (dict)
    );

    //- Select by the dictionary's 'model'
    static autoPtr<contactLaw> New(const dictionary& dict);

    virtual scalar range(const scalar Rmax) const
    {
        return 2*Rmax;
    }

    virtual bool contact() const
    {
        return true;
    }

    //- Magnitude of the normal force (repulsive positive) of a particle of
    //  radius R, mass m and velocity v at the wall site s
    virtual scalar wallNormalForce
    (
        const emp::WallSite& s,
        const scalar R,
        const scalar m,
        const Eigen::Vector3d& v
    ) const = 0;
};


/*---------------------------------------------------------------------------*\
                       Class contactPairLaw Declaration
\*---------------------------------------------------------------------------*/

template<class Law>
class contactPairLaw
:
    public contactLaw
{
public:

    virtual void add
    (
        const emp::PairInput& pair,
        emp::PairResult& sum
    ) const
    {
        sum.fn = static_cast<const Law&>(*this).normalForce(pair);
        sum.F += -sum.fn*pair.n;
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //
