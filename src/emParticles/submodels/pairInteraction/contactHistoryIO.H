/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::contactHistoryIO

Description
    The file of the pair laws' contact history (tangentialSpringPairLaw.H),
    <time>/uniform/lagrangian/<cloud>/contactHistory: registered with the
    mesh and written with every write time as OpenFOAM writes the fields,
    in ASCII with 17 significant digits whatever the case's write format
    and precision, so that a restart reads back the doubles exactly. Each
    law with a history writes a dictionary named after the law.

    In parallel every processor writes the contacts of all processors (its
    own and those the others send at the write), so that the file is the
    whole cloud's as the cloud's marker counts it: reconstructPar copies
    processor 0's uniform folder to the case, and decomposePar copies the
    case's to every processor. Each processor then keeps only the contacts
    of its own particles, as before the write, and so does a restart at
    its first step (pairInteraction's moveContacts).

SourceFiles
    contactHistoryIO.C

\*---------------------------------------------------------------------------*/

#ifndef contactHistoryIO_H
#define contactHistoryIO_H

#include "regIOobject.H"
#include "pairLaw.H"
#include "PtrList.H"
#include "fvMesh.H"

namespace Foam
{

class contactHistoryIO
:
    public regIOobject
{
    //- The laws (not const: the write gathers every processor's contacts
    //  into them, then keeps their own again)
    PtrList<pairLaw>& laws_;

    //- Add to each law's history the contacts of every other processor;
    //  returns, per law, which of the contacts were this processor's
    List<boolList> gatherContacts() const;

public:

    TypeName("contactHistory");

    //- The file of the cloud's contact history at the mesh's current time
    static IOobject io
    (
        const fvMesh& mesh,
        const word& cloudName,
        const IOobject::readOption r,
        const IOobject::writeOption w
    );

    //- Register with the mesh, written with every write time
    contactHistoryIO
    (
        const fvMesh& mesh,
        const word& cloudName,
        PtrList<pairLaw>& laws
    );

    //- Read the laws' history from the current time if the file is there;
    //  false if it is not
    static bool read
    (
        const fvMesh& mesh,
        const word& cloudName,
        PtrList<pairLaw>& laws
    );

    virtual bool writeData(Ostream& os) const;

    virtual bool writeObject
    (
        IOstream::streamFormat fmt,
        IOstream::versionNumber ver,
        IOstream::compressionType cmp,
        const bool valid
    ) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
