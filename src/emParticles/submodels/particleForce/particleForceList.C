/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "particleForceList.H"

Foam::particleForceList::particleForceList
(
    const dictionary& dict,
    externalFieldTable& fields,
    const incompressibleFluid& fluid
)
:
    forces_(),
    order_(),
    nCoupled_(0),
    evaluated_()
{
    for (const entry& e : dict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << e.keyword() << "' in " << dict.name()
                << " is not a dictionary: write " << e.keyword() << " {}"
                << exit(FatalIOError);
        }
        forces_.append
        (
            particleForce::New(e.keyword(), fields, fluid, e.dict())
        );
    }
    evaluated_.setSize(forces_.size(), true);
    for (const bool coupled : {true, false})
    {
        forAll(forces_, i)
        {
            if (forces_[i].coupled() == coupled)
            {
                order_.append(i);
                nCoupled_ += coupled;
            }
        }
    }
}


const Foam::particleForce* Foam::particleForceList::find
(
    const word& name
) const
{
    for (const particleForce& f : forces_)
    {
        if (f.type() == name)
        {
            return &f;
        }
    }
    return nullptr;
}


bool Foam::particleForceList::velocityIndependentLinearization() const
{
    for (const particleForce& f : forces_)
    {
        if (!f.velocityIndependentLinearization())
        {
            return false;
        }
    }
    return true;
}


void Foam::particleForceList::setTime(const scalar t)
{
    for (particleForce& f : forces_)
    {
        f.setTime(t);
    }
}


void Foam::particleForceList::linearize
(
    const particleForceInput& in,
    emp::LinearizedForce& F,
    emp::LinearizedForce* Fcoupled
) const
{
    F = emp::noForce();
    forAll(order_, k)
    {
        if (k == nCoupled_ && Fcoupled)
        {
            *Fcoupled = F;
        }
        if (evaluated_[order_[k]])
        {
            forces_[order_[k]].add(in, F);
        }
    }
    if (nCoupled_ == order_.size() && Fcoupled)
    {
        *Fcoupled = F;
    }
}


void Foam::particleForceList::linearizeEach
(
    const particleForceInput& in,
    std::vector<emp::LinearizedForce>& F
) const
{
    F.resize(forces_.size());
    forAll(forces_, k)
    {
        F[k] = emp::noForce();
        forces_[k].add(in, F[k]);
    }
}


Foam::wordList Foam::particleForceList::names() const
{
    wordList names(forces_.size());
    forAll(forces_, k)
    {
        names[k] = forces_[k].type();
    }
    return names;
}


void Foam::particleForceList::describe(Ostream& os) const
{
    for (const particleForce& f : forces_)
    {
        os  << "    force: ";
        f.describe(os);
        os  << (f.coupled() ? " (reacts on the fluid)" : "") << nl;
    }
}


Foam::wordList Foam::particleForceList::inactive() const
{
    wordList names;
    for
    (
        const word& name
      : particleForce::dictionaryConstructorTablePtr_->sortedToc()
    )
    {
        if (!find(name))
        {
            names.append(name);
        }
    }
    return names;
}


bool Foam::particleForceList::setStrengths
(
    const scalar maxQ,
    const scalar maxGamma
)
{
    const scalar Q = returnReduce(maxQ, maxOp<scalar>());
    const scalar gamma = returnReduce(maxGamma, maxOp<scalar>());
    bool changed = false;
    forAll(forces_, k)
    {
        const bool evaluated = !forces_[k].vanishes(Q, gamma);
        changed = changed || evaluated != evaluated_[k];
        evaluated_[k] = evaluated;
    }
    return changed;
}


Foam::wordList Foam::particleForceList::zeroStrength() const
{
    wordList names;
    forAll(forces_, k)
    {
        if (!evaluated_[k])
        {
            names.append(forces_[k].type());
        }
    }
    return names;
}


// ************************************************************************* //
