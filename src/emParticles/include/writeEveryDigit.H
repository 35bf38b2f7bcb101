/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Writes an object in ASCII with every digit of its doubles, whatever the
    case's writePrecision: the state a restart continues from (the step
    control's next dt, the injectors' carried fractions, the contact
    history) must read back as the very doubles the continuous run holds.

Usage
    \verbatim
    IOdictionary state(io);
    state.add("nextDeltaT", dt);
    writeEveryDigit(state);
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef writeEveryDigit_H
#define writeEveryDigit_H

#include "regIOobject.H"

#include <limits>

namespace Foam
{

//- regIOobject's own write of obj (ASCII, uncompressed) at no fewer than
//  max_digits10 significant digits; the stream precision is restored after
inline bool writeEveryDigit
(
    const regIOobject& obj,
    const IOstream::versionNumber ver = IOstream::currentVersion,
    const bool valid = true
)
{
    const unsigned precision = IOstream::defaultPrecision();
    IOstream::defaultPrecision
    (
        max(precision, unsigned(std::numeric_limits<scalar>::max_digits10))
    );
    const bool ok = obj.regIOobject::writeObject
    (
        IOstream::ASCII, ver, IOstream::UNCOMPRESSED, valid
    );
    IOstream::defaultPrecision(precision);
    return ok;
}

} // End namespace Foam

#endif
