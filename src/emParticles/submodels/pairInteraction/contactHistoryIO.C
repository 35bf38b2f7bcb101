/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "contactHistoryIO.H"
#include "IFstream.H"
#include "Time.H"
#include "cloud.H"
#include "writeEveryDigit.H"

namespace Foam
{
    defineTypeNameAndDebug(contactHistoryIO, 0);
}


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

Foam::IOobject Foam::contactHistoryIO::io
(
    const fvMesh& mesh,
    const word& cloudName,
    const IOobject::readOption r,
    const IOobject::writeOption w
)
{
    return IOobject
    (
        "contactHistory",
        mesh.time().timeName(),
        "uniform"/cloud::prefix/cloudName,
        mesh,
        r,
        w,
        w == IOobject::AUTO_WRITE
    );
}


bool Foam::contactHistoryIO::read
(
    const fvMesh& mesh,
    const word& cloudName,
    PtrList<pairLaw>& laws
)
{
    IOobject header(io(mesh, cloudName, IOobject::MUST_READ, IOobject::NO_WRITE));
    if (!header.typeHeaderOk<contactHistoryIO>(true))
    {
        return false;
    }
    IFstream is(header.objectPath());
    const dictionary dict(is);
    for (pairLaw& law : laws)
    {
        if (law.hasHistory())
        {
            law.readHistory(dict.subDict(law.type()));
        }
    }
    return true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::contactHistoryIO::contactHistoryIO
(
    const fvMesh& mesh,
    const word& cloudName,
    PtrList<pairLaw>& laws
)
:
    regIOobject(io(mesh, cloudName, IOobject::NO_READ, IOobject::AUTO_WRITE)),
    laws_(laws)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::List<Foam::boolList> Foam::contactHistoryIO::gatherContacts() const
{
    List<boolList> own(laws_.size());
    forAll(laws_, l)
    {
        pairLaw& law = laws_[l];
        if (!law.hasHistory())
        {
            continue;
        }
        const List<labelPair> before(law.contactIds());
        const labelList all(identity(before.size()));
        PstreamBuffers bufs(Pstream::commsTypes::nonBlocking);
        for (label q = 0; q < Pstream::nProcs(); ++q)
        {
            if (q != Pstream::myProcNo())
            {
                UOPstream os(q, bufs);
                law.writeContacts(os, all);
            }
        }
        bufs.finishedSends();
        for (label q = 0; q < Pstream::nProcs(); ++q)
        {
            if (q != Pstream::myProcNo())
            {
                UIPstream is(q, bufs);
                law.readContacts(is);
            }
        }

        // The contacts in contactIds() order (that of the map, by ids):
        // this processor's are those it had
        const List<labelPair> after(law.contactIds());
        own[l].setSize(after.size(), false);
        label k = 0;
        forAll(after, c)
        {
            if (k < before.size() && after[c] == before[k])
            {
                own[l][c] = true;
                ++k;
            }
        }
    }
    return own;
}


bool Foam::contactHistoryIO::writeData(Ostream& os) const
{
    for (const pairLaw& law : laws_)
    {
        if (law.hasHistory())
        {
            os.beginBlock(law.type());
            law.writeHistory(os);
            os.endBlock();
        }
    }
    return os.good();
}


bool Foam::contactHistoryIO::writeObject
(
    IOstream::streamFormat,
    IOstream::versionNumber ver,
    IOstream::compressionType,
    const bool valid
) const
{
    // Every processor writes the whole cloud's contacts (collective: all
    // processors write at every write time)
    const List<boolList> own
    (
        Pstream::parRun() ? gatherContacts() : List<boolList>()
    );

    // All digits: a restart continues with exactly these doubles
    const bool ok = writeEveryDigit(*this, ver, valid);

    forAll(own, l)
    {
        if (laws_[l].hasHistory())
        {
            laws_[l].keepContacts(own[l]);
        }
    }
    return ok;
}


// ************************************************************************* //
