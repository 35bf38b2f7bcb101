/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "contactHistoryIO.H"
#include "IFstream.H"
#include "Time.H"
#include "cloud.H"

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
    const PtrList<pairLaw>& laws
)
:
    regIOobject(io(mesh, cloudName, IOobject::NO_READ, IOobject::AUTO_WRITE)),
    laws_(laws)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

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
    // All digits: a restart continues with exactly these doubles
    const unsigned precision = IOstream::defaultPrecision();
    IOstream::defaultPrecision(17);
    const bool ok = regIOobject::writeObject
    (
        IOstream::ASCII, ver, IOstream::UNCOMPRESSED, valid
    );
    IOstream::defaultPrecision(precision);
    return ok;
}


// ************************************************************************* //
