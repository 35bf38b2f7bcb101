/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::depositionFunctionObject

Description
    Where the particles went, over time. Three files in
    postProcessing/<cloudName>/<startTime>/ (master only):

      - deposition.csv, a row at the start of the time loop and every
        'interval' steps:
            t, introduced, inFlight, deposited, escaped, lost,
            deposited_<patch> for each stick patch,
            region_<name> for each named region,
            escaped_<patch> for each escape patch
        with lost = introduced - inFlight - deposited - escaped, zero
        when every particle is accounted for (the balance). The counts
        come from the per-face fields depositedNumber and escapedNumber
        (particlePatchInteraction.H), which are written with each time
        and read back, so a restarted run continues the continuous run's
        counts, and a parallel run's equal the serial run's;
      - landings.csv (with 'landings yes', the default), one row per
        particle deposited on a stick patch, step by step, in the order of
        id within a step (the same in a serial and a parallel run):
            id, t, x, y, z, Ux, Uy, Uz, patch
        at the time within the step its centre reached the face (at the
        step's end for 'at surface');
      - escapes.csv (with landings.csv), one row per particle that left
        through an escape patch, as landings.csv: id, t, x, y, z, Ux,
        Uy, Uz, patch at the time its centre crossed the patch's face.

    'introduced' is the cloud's count of particles introduced so far, the
    initial ones and those the injectors fed (particleInjectorList.H),
    kept apart from the counts it is balanced against.

    A region is a part of a stick patch: the faces of a faceZone on it,
    or those whose centres lie in an axis-aligned box. A region's count is
    the deposits on its faces. A region that is no stick patch's, names
    an unknown patch or zone, or holds no face (over all processors)
    stops the run before anything is written, naming the file and key.

Usage
    In constant/<cloud>Properties:
    \verbatim
    deposition
    {
        interval    1;          // steps between rows of deposition.csv,
                                // >= 1 (default 1)
        landings    yes;        // landings.csv and escapes.csv
                                // (default yes)
        regions                 // optional
        {
            damaged { patch wall; faceZone damagedFaces; }
            spot    { patch wall; box (0 0 0) (0.1 0.1 0.1); }
        }
    }
    \endverbatim

SourceFiles
    depositionFunctionObject.C

\*---------------------------------------------------------------------------*/

#ifndef depositionFunctionObject_H
#define depositionFunctionObject_H

#include "cloudFunctionObject.H"
#include "OFstream.H"
#include "particlePatchInteraction.H"

namespace Foam
{

class depositionFunctionObject
:
    public cloudFunctionObject
{
    //- A named part of a stick patch
    struct region
    {
        word name;
        label patch;

        //- Its faces within the patch, on this processor
        labelList faces;
    };

    //- Steps between rows
    const label interval_;

    //- Write landings.csv and escapes.csv?
    const bool writeLandings_;

    //- The stick and the escape patches
    labelList stickPatches_;
    labelList escapePatches_;

    List<region> regions_;

    //- The files (master only), opened at the start
    autoPtr<OFstream> counts_;
    autoPtr<OFstream> landings_;
    autoPtr<OFstream> escapes_;


    // Private Member Functions

        //- Read and check one region
        region readRegion(const word& name, const dictionary& dict) const;

        //- The particles introduced up to now: initial and injected
        //  (particleInjectorList.H, written with every time)
        label introduced() const
        {
            return cloud_.injectors.nIntroduced();
        }

        //- Sum over this processor's faces of a field's patch values
        //  (all faces, or the given ones), summed over processors
        label patchSum
        (
            const volScalarField& perFace,
            const label patchi,
            const labelList* faces = nullptr
        ) const;

        //- Open the files and write their headers (master only)
        void openFiles();

        //- Write the row of the counts
        void writeCounts();

        //- Write records (landings or escapes) of this processor to os
        //  (master only), gathered and in the order of id
        void writeRecords
        (
            const DynamicList<particlePatchInteraction::landing>& mine,
            autoPtr<OFstream>& os
        ) const;


public:

    TypeName("deposition");

    depositionFunctionObject(const context& cloud, const dictionary& dict);

    virtual void report();

    virtual void atStart();

    virtual void postMove();
};

} // End namespace Foam

#endif

// ************************************************************************* //
