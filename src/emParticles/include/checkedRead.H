/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Reading physical quantities from a dictionary with a stated valid range.
    A missing key fails through dictionary::get (naming file and key); a value
    out of range fails here, naming the file, the key, the value and the range.
    checkKeys refuses an entry a dictionary does not read (a misspelt key
    would otherwise fall back to its default unnoticed): every dictionary of
    the project is checked by the class that reads it.

\*---------------------------------------------------------------------------*/

#ifndef checkedRead_H
#define checkedRead_H

#include "dictionary.H"
#include "scalar.H"
#include "FlatOutput.H"
#include "Enum.H"
#include "ITstream.H"
#include <cmath>

namespace Foam
{

//- Stop on an entry of dict whose keyword is not one of valid, naming the
//  file and dictionary (dict.name(), e.g. .../constant/emCloudProperties.
//  integration), the entry and the valid keys. A top-level variable used
//  for $-expansion is removed after use with OpenFOAM's '#remove'.
inline void checkKeys(const dictionary& dict, const wordList& valid)
{
    for (const entry& e : dict)
    {
        if (!valid.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << "Unknown entry '" << e.keyword() << "' in " << dict.name()
                << ", valid entries are " << flatOutput(valid)
                << exit(FatalIOError);
        }
    }
}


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


//- Require value to be a whole number in [lower, upper] (a count, an
//  interval of steps, a seed): 2.5 stops instead of being truncated to 2
inline label checkWholeInRange
(
    const dictionary& dict,
    const word& key,
    const scalar value,
    const label lower,
    const label upper
)
{
    if (!(value >= lower && value <= upper && value == std::floor(value)))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in " << dict.name()
            << " is " << value << ", valid values are the whole numbers in ["
            << lower << ", " << upper << "]" << exit(FatalIOError);
    }
    return label(value);
}


//- Read the whole number 'key' and require lower <= value <= upper
inline label readWholeInRange
(
    const dictionary& dict,
    const word& key,
    const label lower,
    const label upper
)
{
    return checkWholeInRange(dict, key, dict.get<scalar>(key), lower, upper);
}


//- As readWholeInRange, with a default for an absent key
inline label readWholeInRange
(
    const dictionary& dict,
    const word& key,
    const label lower,
    const label upper,
    const label deflt
)
{
    return checkWholeInRange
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


//- Read the name 'key' of one of the choices of names, deflt if absent;
//  a name that is not one of them stops, naming the file, the key, the
//  name given and the valid names
template<class EnumType>
inline EnumType readChoice
(
    const dictionary& dict,
    const word& key,
    const Enum<EnumType>& names,
    const EnumType deflt
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt;
    }
    const word name(dict.get<word>(key));
    if (!names.found(name))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in " << dict.name() << " is '" << name
            << "', valid names are " << flatOutput(names.names())
            << exit(FatalIOError);
    }
    return names.get(name);
}


//- Read the yes/no 'key' (yes, no, on, off, true, false), deflt when
//  absent; any other value stops, naming the file, the key and the values
inline bool readYesNo(const dictionary& dict, const word& key, const bool deflt)
{
    const entry* e = dict.findEntry(key, keyType::LITERAL);
    if (!e)
    {
        return deflt;
    }
    const wordList yes({"yes", "on", "true"}), no({"no", "off", "false"});
    const ITstream& is = e->stream();
    if (is.size() == 1 && is[0].isWord())
    {
        if (yes.found(is[0].wordToken()))
        {
            return true;
        }
        if (no.found(is[0].wordToken()))
        {
            return false;
        }
    }
    FatalIOErrorInFunction(dict)
        << "Entry '" << key << "' in " << dict.name() << " is '"
        << is.toString() << "', valid values are yes or no"
        << " (on/off, true/false)" << exit(FatalIOError);
    return deflt;
}

} // End namespace Foam

#endif

// ************************************************************************* //
