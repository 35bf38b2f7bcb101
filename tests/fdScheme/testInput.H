/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md)
-------------------------------------------------------------------------------
Description
    Input files for the tests of the standalone finite-difference scheme,
    built key by key: set() adds or replaces a key, erase() removes one,
    text() gives the file, settings() reads it as emFDScheme would.

\*---------------------------------------------------------------------------*/

#ifndef emp_fd_testInput_H
#define emp_fd_testInput_H

#include "fdSettings.H"
#include "inputFile.H"

#include <map>
#include <string>

namespace emp
{
namespace fd
{
namespace test
{

class TestInput
{
    std::map<std::string, std::string> keys_;

public:

    //- A 1 x 1 x 1 box of resting fluid, no particles
    TestInput()
    {
        set("boxLength", "1 1 1");
        set("cells", "8 8 8");
        set("rhoFluid", "1");
        set("mu", "0.01");
        set("fluidVelocity", "0 0 0");
        set("boundaryVelocity", "0 0 0");
        set("nParticles", "0");
        set("endTime", "1");
        set("dt", "1e-3");
        set("dtMax", "1e-2");
    }

    TestInput& set(const std::string& key, const std::string& value)
    {
        keys_[key] = value;
        return *this;
    }

    TestInput& erase(const std::string& key)
    {
        keys_.erase(key);
        return *this;
    }

    //- Particle keys: one kind of uncharged, unforced sphere
    TestInput& withParticles(const std::string& n)
    {
        set("nParticles", n);
        set("radius", "0.1");
        set("rhoParticle", "100");
        set("particleVelocity", "0 0 0");
        set("charge", "0");
        set("dragLaw", "Stokes");
        set("E", "0 0 0");
        set("B", "0 0 0");
        return *this;
    }

    std::string text() const
    {
        std::string t;
        for (const auto& k : keys_)
        {
            t += k.first + " " + k.second + "\n";
        }
        return t;
    }

    FDSettings settings() const
    {
        return readSettings(InputFile(text(), "test.input"));
    }
};

} // End namespace test
} // End namespace fd
} // End namespace emp

#endif

// ************************************************************************* //
