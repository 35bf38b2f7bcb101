/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::pairLaw

Description
    One law of the force between two particles (doc/physics.md Sec. 5):
    the evaluator of one pair, apart from the neighbour search, the
    exchange between processors and the loop over pairs, which
    pairInteraction does once for every law (as HOOMD's EvaluatorPair*
    under PotentialPair, or OpenFOAM's PairModel under PairCollision).

    The laws of a cloud are evaluated in the order contact, friction, near
    field, dipole, each adding to the pair's emp::PairResult: a contact law sets
    the normal force magnitude fn that friction reads. Each law is the thin
    wrapper of a kernel (src/emParticles/kernels), which holds the formula.

    Runtime selectable by name: the contact laws by the 'model' key of the
    'contact' dictionary from a table of their own (contactLaw.H), the
    friction laws by the optional 'model' key of the 'friction'
    dictionary (stickSlip, the default, is the law registered as
    'friction'; tangentialSpring), the near field and the dipole law by
    their keywords.

    Adding a law: a kernel header with the formula, one file pair here
    deriving from pairLaw, and addToRunTimeSelectionTable in its .C;
    README.md "Adding a model" walks through springDashpot.

SourceFiles
    pairLaw.C

\*---------------------------------------------------------------------------*/

#ifndef pairLaw_H
#define pairLaw_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "pairForces.H"
#include "labelPair.H"
#include "boolList.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class pairLaw Declaration
\*---------------------------------------------------------------------------*/

class pairLaw
{
public:

    TypeName("pairLaw");

    declareRunTimeSelectionTable
    (
        autoPtr,
        pairLaw,
        dictionary,
        (
            const dictionary& dict
        ),
        (dict)
    );


    // Constructors

        pairLaw() = default;

        //- Select by name; 'what' names the family in the error message
        static autoPtr<pairLaw> New
        (
            const word& name,
            const dictionary& dict,
            const word& what
        );


    virtual ~pairLaw() = default;


    // Member Functions

        //- Add the force of this law on i of the pair to 'sum'
        virtual void add
        (
            const emp::PairInput& pair,
            emp::PairResult& sum
        ) const = 0;

        //- Distance between centres beyond which the law exerts no force,
        //  for particles of radius at most Rmax
        virtual scalar range(const scalar Rmax) const = 0;

        //- Does this law set the normal contact force fn?
        virtual bool contact() const
        {
            return false;
        }

        //- This law's factor of a particle's pair weight (the near-field
        //  strength s_i of Eq. (11.1)); 1 when the law has none
        virtual scalar weight
        (
            const scalar R,
            const scalar m,
            const scalar Q,
            const scalar c
        ) const
        {
            return 1;
        }

        //- Has this law a weight (weight() not always 1)?
        virtual bool weighted() const
        {
            return false;
        }

        //- Does this law read the particles' induced moments
        //  (emp::PairInput::mui, muj; the dipole law)?
        virtual bool usesMoments() const
        {
            return false;
        }

        //- The dictionary of the applied field that induces the moments
        //  (electricField or magneticField; laws that use moments)
        virtual word momentField() const
        {
            return word::null;
        }

        //- The moment induced in a particle of radius R and contrast beta
        //  (the particle's, particleProperties.H) by the applied field F
        //  at its centre (laws that use moments)
        virtual Eigen::Vector3d moment
        (
            const scalar R,
            const scalar beta,
            const Eigen::Vector3d& F
        ) const
        {
            return Eigen::Vector3d::Zero();
        }

        //- The particle sub-step h (laws that depend on it: friction)
        virtual void setSubStep(const scalar h)
        {}


        // Contact history (laws whose force depends on the contact's past:
        // tangentialSpring). A law keeps the history committed at the
        // step's start, the working history of the sub-steps accepted in
        // the current solve, and the trial history of the last evaluation

            //- Does this law keep a history across steps?
            virtual bool hasHistory() const
            {
                return false;
            }

            //- Before an evaluation: at the start state of a step (the
            //  force of the committed history itself) or at an iterate of
            //  a sub-step (the working history advanced by the sub-step)
            virtual void beginEvaluation(const bool atStepStart)
            {}

            //- A solve starts over from the step's start state: the
            //  working history becomes the committed one
            virtual void restoreStepStart()
            {}

            //- The sub-step is accepted: the trial history of the last
            //  evaluation becomes the working history
            virtual void acceptSubStep()
            {}

            //- The step is accepted: commit the working history
            virtual void endStep()
            {}

            //- Write the committed history as dictionary entries
            virtual void writeHistory(Ostream& os) const
            {}

            //- Read the committed history written by writeHistory()
            virtual void readHistory(const dictionary& dict)
            {}

            //- One line for the log about the history (nothing if none)
            virtual void describeHistory(Ostream& os) const
            {}

            // Moving contacts between processors (pairInteraction, when
            // particles changed processor): at a step's start, on the
            // committed history

            //- The particle ids of each committed contact, in the order
            //  writeContacts() counts them
            virtual List<labelPair> contactIds() const
            {
                return List<labelPair>();
            }

            //- Write the committed contacts 'which' (indices into
            //  contactIds()) for readContacts()
            virtual void writeContacts
            (
                Ostream& os,
                const labelUList& which
            ) const
            {}

            //- Add the contacts written by writeContacts(); a contact
            //  already held is kept
            virtual void readContacts(Istream& is)
            {}

            //- Keep only the committed contacts marked, and solve on from
            //  them (the working history becomes the committed one)
            virtual void keepContacts(const boolUList& keep)
            {}

        //- One line for the log
        virtual void describe(Ostream& os) const = 0;
};

} // End namespace Foam

#endif

// ************************************************************************* //
