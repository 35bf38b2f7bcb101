/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Reading physical quantities from a dictionary with a stated valid range.
    A missing key fails through dictionary::get (naming file and key); a value
    out of range fails here, naming the file, the key, the value and the range.

\*---------------------------------------------------------------------------*/

#ifndef checkedRead_H
#define checkedRead_H

#include "dictionary.H"
#include "scalar.H"

namespace Foam
{

//- Require lower <= value <= upper for the value of 'key'
inline scalar checkInRange
(
    const dictionary& dict,
    const word& key,
    const scalar value,
    const scalar lower,
    const scalar upper
)
{
    if (!(value >= lower && value <= upper))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in " << dict.name()
            << " is " << value << ", valid range is ["
            << lower << ", " << upper << "]" << exit(FatalIOError);
    }
    return value;
}


//- Read scalar 'key' and require lower <= value <= upper
inline scalar readInRange
(
    const dictionary& dict,
    const word& key,
    const scalar lower,
    const scalar upper
)
{
    return checkInRange(dict, key, dict.get<scalar>(key), lower, upper);
}


//- As readInRange, with a default for an absent key
inline scalar readInRange
(
    const dictionary& dict,
    const word& key,
    const scalar lower,
    const scalar upper,
    const scalar deflt
)
{
    return checkInRange
    (
        dict, key, dict.getOrDefault<scalar>(key, deflt), lower, upper
    );
}


//- Read scalar 'key' and require value > 0
inline scalar readPositive(const dictionary& dict, const word& key)
{
    const scalar value = dict.get<scalar>(key);
    if (!(value > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in " << dict.name()
            << " is " << value << ", it must be > 0" << exit(FatalIOError);
    }
    return value;
}

} // End namespace Foam

#endif

// ************************************************************************* //
