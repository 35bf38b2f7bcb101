/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::tangentialSpringPairLaw

Description
    Tangential spring friction with a contact history (Cundall-Strack), the
    DEM form beside the paper's stick/slip law of Eqs. (5.5)-(5.8)
    (frictionPairLaw.H): the tangential displacement xi of a contact is
    accumulated over the contact's life, the force k_t xi + eta_t v_t is
    capped at mu_s fn while the contact sticks and slides at mu_d fn
    (kernels/tangentialSpring.H, doc/physics.md Sec. 5). Unlike K_f v_t dt
    of Eq. (5.6) the force does not scale with the sub-step, so the energy
    friction dissipates converges as the sub-step shrinks.

    Selected by 'model tangentialSpring' in the friction dictionary; it
    acts only while the contact law's normal force fn is positive.

    History: per contact, keyed by the ordered pair of particle ids (the
    smaller first, xi oriented from it to the other), created when the
    contact begins, dropped when it ends. During a sub-step every
    evaluation advances the working history by the sub-step (trial); an
    accepted sub-step keeps the trial of its last evaluation, an accepted
    step commits, and a solve that starts over (a fluid iterate, a restart
    with a smaller dt) starts from the committed history. In parallel a
    processor evaluates the pairs of its own particles (pairInteraction.H,
    pairHalo.H) and holds the contacts of its own particles: a contact
    across a processor boundary is held on both sides. When particles
    change processor the pair interaction moves the contacts to their
    particles' new processors (contactIds, writeContacts, readContacts,
    keepContacts). It is written with each write time to
    <time>/uniform/lagrangian/<cloud>/contactHistory (17 digits; in
    parallel each processor's own) and read back on a restart.

Usage
    In pairInteractions of constant/<cloud>Properties:
    \verbatim
    friction
    {
        model     tangentialSpring;
        kt        1e3;      // tangential stiffness k_t [N/m], > 0
        etat      0;        // tangential dashpot eta_t [kg/s], >= 0
                            // (optional, default 0)
        muS       0.3;      // static coefficient, [0, 10]
        muD       0.2;      // dynamic coefficient, [0, muS]
    }
    \endverbatim

SourceFiles
    tangentialSpringPairLaw.C

\*---------------------------------------------------------------------------*/

#ifndef tangentialSpringPairLaw_H
#define tangentialSpringPairLaw_H

#include "pairLaw.H"
#include "tangentialSpring.H"
#include <map>
#include <utility>

namespace Foam
{

class tangentialSpringPairLaw
:
    public pairLaw
{
public:

    //- Contact key: the two particle ids, smaller first
    typedef std::pair<long, long> key;
    typedef std::map<key, emp::TangentialContact> historyMap;


private:

    emp::TangentialSpringCoeffs coeffs_;

    //- Sub-step of the evaluations
    scalar h_;

    //- Evaluating at a step's start state (the committed history)?
    bool atStepStart_;

    //- Committed at the step's start, of the accepted sub-steps, of the
    //  last evaluation (add() is const: it records its trial here)
    historyMap committed_, working_;
    mutable historyMap trial_;


public:

    TypeName("tangentialSpring");

    explicit tangentialSpringPairLaw(const dictionary& dict);

    virtual void add
    (
        const emp::PairInput& pair,
        emp::PairResult& sum
    ) const;

    //- Acts only in contact
    virtual scalar range(const scalar Rmax) const
    {
        return 0;
    }

    virtual void setSubStep(const scalar h)
    {
        h_ = h;
    }

    virtual bool hasHistory() const
    {
        return true;
    }

    virtual void beginEvaluation(const bool atStepStart);

    virtual void restoreStepStart()
    {
        working_ = committed_;
    }

    virtual void acceptSubStep()
    {
        working_.swap(trial_);
        trial_.clear();
    }

    virtual void endStep()
    {
        committed_ = working_;
    }

    virtual void writeHistory(Ostream& os) const;

    virtual void readHistory(const dictionary& dict);

    virtual void describeHistory(Ostream& os) const;

    virtual List<labelPair> contactIds() const;

    virtual void writeContacts(Ostream& os, const labelUList& which) const;

    virtual void readContacts(Istream& is);

    virtual void keepContacts(const boolUList& keep);

    //- The committed history (for tests)
    const historyMap& history() const
    {
        return committed_;
    }

    virtual void describe(Ostream& os) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
