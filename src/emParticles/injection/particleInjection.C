/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "particleInjection.H"
#include "particleProperties.H"
#include "volMesh.H"

void Foam::injectInitialParticles
(
    Cloud<emParticle>& cloud,
    const fvMesh& mesh,
    const dictionary& dict
)
{
    // Every key of a particle may be a default for all particles
    wordList particleKeys(particleProperties::keys());
    particleKeys.append(word("position"));
    particleKeys.append(word("U"));
    wordList keys(particleKeys);
    keys.append("particles");
    checkKeys(dict, keys);

    // A particle must fit in the mesh's bounding box
    const scalar Rmax = 0.5*cmptMin(mesh.bounds().span());

    const List<dictionary> entries(dict.get<List<dictionary>>("particles"));

    // The defaults, without the list: copied once, not once per particle
    // (a copy of the whole list per particle made injection O(N^2))
    dictionary defaults(dict);
    defaults.remove("particles");

    forAll(entries, i)
    {
        dictionary pdict(defaults);
        pdict.merge(entries[i]);
        pdict.name() = dict.name() + "/particles[" + Foam::name(i) + "]";
        checkKeys(pdict, particleKeys);

        const particleProperties props(pdict, Rmax);
        const vector position = pdict.get<vector>("position");
        const label celli = mesh.findCell(position);

        if (returnReduce(celli, maxOp<label>()) < 0)
        {
            FatalIOErrorInFunction(pdict)
                << "Particle " << i << " of " << dict.name()
                << " has position " << position
                << ", which is outside the mesh" << exit(FatalIOError);
        }

        // Of the processors holding the position, the lowest adds it
        const label owner =
            returnReduce
            (
                celli >= 0 ? Pstream::myProcNo() : Pstream::nProcs(),
                minOp<label>()
            );

        if (owner == Pstream::myProcNo())
        {
            cloud.addParticle
            (
                new emParticle
                (
                    mesh, position, celli, pdict.get<vector>("U"),
                    props.R, props.rho, props.Q, props.gamma, props.c, i
                )
            );
        }
    }
}


// ************************************************************************* //
