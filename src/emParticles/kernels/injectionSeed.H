/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    The seed of the random stream of one injected particle, a function of
    (seed, injector, step, particle index, attempt) only: no state carried
    from draw to draw, so that a run on any number of processors, and a run
    restarted at any time, draws the same numbers as the serial,
    continuous one.

    Each key is mixed in by SplitMix64's finaliser (Steele, Lea, Flood,
    Fast splittable pseudorandom number generators, OOPSLA 2014; the
    64-bit mixer of Stafford's variant 13), a bijection of 64-bit words
    whose output bits each depend on every input bit. The injector enters
    as the FNV-1a hash of its name (the order of the injectors in the
    dictionary does not matter).

    The seed returned has 31 bits: a non-negative label for OpenFOAM's
    Random (a 48-bit linear congruential generator seeded with 32 bits).

\*---------------------------------------------------------------------------*/

#ifndef emp_injectionSeed_H
#define emp_injectionSeed_H

#include <cstdint>
#include <string>

namespace emp
{

//- SplitMix64's finaliser: a bijection of 64-bit words
inline std::uint64_t mix64(std::uint64_t z)
{
    z = (z ^ (z >> 30))*0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27))*0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}


//- FNV-1a hash of a name (64 bits)
inline std::uint64_t nameHash(const std::string& name)
{
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (const unsigned char c : name)
    {
        h = (h ^ c)*0x100000001b3ULL;
    }
    return h;
}


//- The 31-bit seed of the draw of one particle: each key mixed in turn
inline std::uint32_t injectionSeed
(
    const std::uint64_t seed,
    const std::uint64_t injector,
    const std::uint64_t step,
    const std::uint64_t index,
    const std::uint64_t attempt
)
{
    const std::uint64_t golden = 0x9e3779b97f4a7c15ULL;
    std::uint64_t h = mix64(seed + golden);
    for (const std::uint64_t key : {injector, step, index, attempt})
    {
        h = mix64(h ^ (key + golden));
    }
    return static_cast<std::uint32_t>(h >> 33);
}

} // End namespace emp

#endif

// ************************************************************************* //
