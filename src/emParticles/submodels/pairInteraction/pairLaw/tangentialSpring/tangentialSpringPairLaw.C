/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "tangentialSpringPairLaw.H"
#include "checkedRead.H"
#include "eigenVector.H"
#include "labelPair.H"
#include "vectorList.H"
#include "boolList.H"
#include "addToRunTimeSelectionTable.H"
#include <iterator>
#include <vector>

namespace Foam
{
    defineTypeNameAndDebug(tangentialSpringPairLaw, 0);
    addToRunTimeSelectionTable(pairLaw, tangentialSpringPairLaw, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::tangentialSpringPairLaw::tangentialSpringPairLaw(const dictionary& dict)
:
    coeffs_
    {
        readPositive(dict, "kt"),
        readInRange(dict, "etat", 0, GREAT, 0),
        readInRange(dict, "muS", 0, 10),
        0
    },
    h_(0),
    atStepStart_(false)
{
    checkKeys(dict, {"model", "kt", "etat", "muS", "muD"});
    coeffs_.muD = readInRange(dict, "muD", 0, coeffs_.muS);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::tangentialSpringPairLaw::add
(
    const emp::PairInput& pair,
    emp::PairResult& sum
) const
{
    if (!(sum.fn > 0))
    {
        return;
    }

    // The history is oriented from the smaller id to the larger
    const bool forward = pair.idi < pair.idj;
    const key k(forward ? key(pair.idi, pair.idj) : key(pair.idj, pair.idi));
    const historyMap& from = atStepStart_ ? committed_ : working_;
    const historyMap::const_iterator it = from.find(k);

    emp::TangentialSpringResult r;
    if (it != from.end())
    {
        const emp::TangentialContact c =
            forward ? it->second : it->second.reversed();
        r = emp::tangentialSpringForce
        (
            c, pair.vij, pair.n, sum.fn, atStepStart_ ? 0 : h_, coeffs_
        );
    }
    else
    {
        // A contact that began within the sub-step (or that the step's
        // start state holds without a history: particles placed touching)
        const double age =
            atStepStart_
          ? 0
          : emp::contactAge(pair.Ri + pair.Rj - pair.d, pair.vij.dot(pair.n), h_);
        const emp::TangentialContact c
        {
            Eigen::Vector3d::Zero(),
            emp::tangentialVelocity(pair.vij, pair.n),
            false
        };
        r = emp::tangentialSpringForce
        (
            c, pair.vij, pair.n, sum.fn, age, coeffs_
        );
    }

    if (!atStepStart_)
    {
        trial_[k] = forward ? r.state : r.state.reversed();
    }
    sum.F += r.F;
}


void Foam::tangentialSpringPairLaw::beginEvaluation(const bool atStepStart)
{
    atStepStart_ = atStepStart;
    trial_.clear();
}


void Foam::tangentialSpringPairLaw::writeHistory(Ostream& os) const
{
    const label n = label(committed_.size());
    List<labelPair> ids(n);
    vectorList xi(n), vt(n);
    boolList sliding(n);
    label i = 0;
    for (const auto& c : committed_)
    {
        ids[i] = labelPair(label(c.first.first), label(c.first.second));
        xi[i] = toFoam(c.second.xi);
        vt[i] = toFoam(c.second.vt);
        sliding[i] = c.second.sliding;
        ++i;
    }
    os.writeEntry("ids", ids);
    os.writeEntry("xi", xi);
    os.writeEntry("vt", vt);
    os.writeEntry("sliding", sliding);
}


void Foam::tangentialSpringPairLaw::readHistory(const dictionary& dict)
{
    const List<labelPair> ids(dict.get<List<labelPair>>("ids"));
    const vectorList xi(dict.get<vectorList>("xi"));
    const vectorList vt(dict.get<vectorList>("vt"));
    const boolList sliding(dict.get<boolList>("sliding"));
    if (xi.size() != ids.size() || vt.size() != ids.size()
     || sliding.size() != ids.size())
    {
        FatalIOErrorInFunction(dict)
            << "The contact history " << dict.name() << " lists "
            << ids.size() << " ids but " << xi.size() << " xi, " << vt.size()
            << " vt and " << sliding.size() << " sliding" << exit(FatalIOError);
    }
    committed_.clear();
    forAll(ids, i)
    {
        if (!(ids[i].first() < ids[i].second()))
        {
            FatalIOErrorInFunction(dict)
                << "The contact history " << dict.name() << " has the pair "
                << ids[i] << ": the ids must be in increasing order"
                << exit(FatalIOError);
        }
        committed_[key(ids[i].first(), ids[i].second())] =
            {toEigen(xi[i]), toEigen(vt[i]), sliding[i]};
    }
    working_ = committed_;
}


void Foam::tangentialSpringPairLaw::describeHistory(Ostream& os) const
{
    os  << committed_.size() << " contacts in the tangential spring history";
}


Foam::List<Foam::labelPair> Foam::tangentialSpringPairLaw::contactIds() const
{
    List<labelPair> ids(committed_.size());
    label i = 0;
    for (const auto& c : committed_)
    {
        ids[i++] = labelPair(label(c.first.first), label(c.first.second));
    }
    return ids;
}


void Foam::tangentialSpringPairLaw::writeContacts
(
    Ostream& os,
    const labelUList& which
) const
{
    // The map's iterators in contactIds() order, then the chosen ones
    std::vector<historyMap::const_iterator> at;
    at.reserve(committed_.size());
    for (auto it = committed_.cbegin(); it != committed_.cend(); ++it)
    {
        at.push_back(it);
    }
    os  << which.size();
    for (const label k : which)
    {
        const auto& c = *at[k];
        os  << label(c.first.first) << label(c.first.second)
            << toFoam(c.second.xi) << toFoam(c.second.vt)
            << label(c.second.sliding);
    }
}


void Foam::tangentialSpringPairLaw::readContacts(Istream& is)
{
    label n;
    is  >> n;
    for (label k = 0; k < n; ++k)
    {
        label a, b, sliding;
        vector xi, vt;
        is  >> a >> b >> xi >> vt >> sliding;
        committed_.insert({key(a, b), {toEigen(xi), toEigen(vt), bool(sliding)}});
    }
}


void Foam::tangentialSpringPairLaw::keepContacts(const boolUList& keep)
{
    label k = 0;
    for (auto it = committed_.begin(); it != committed_.end(); ++k)
    {
        it = keep[k] ? std::next(it) : committed_.erase(it);
    }
    working_ = committed_;
    trial_.clear();
}


void Foam::tangentialSpringPairLaw::describe(Ostream& os) const
{
    os  << "friction tangential spring (Cundall-Strack), kt " << coeffs_.kt
        << " etat " << coeffs_.etat << " muS " << coeffs_.muS << " muD "
        << coeffs_.muD;
}


// ************************************************************************* //
