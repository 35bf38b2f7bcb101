/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "particleInjection.H"
#include "particleProperties.H"
#include "volMesh.H"
#include "cellLocator.H"

void Foam::injectInitialParticles
(
    Cloud<emParticle>& cloud,
    const fvMesh& mesh,
    const dictionary& dict,
    const scalar betaDefault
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

    // The defaults without the list: a copy per particle of the whole
    // dictionary would make reading quadratic in the number of particles
    dictionary defaults(dict.name());
    for (const entry& e : dict)
    {
        if (e.keyword() != "particles")
        {
            defaults.add(e.clone(defaults).ptr());
        }
    }

    const List<dictionary> entries(dict.get<List<dictionary>>("particles"));

    // Each particle checked, its properties read and its cell found
    List<particleProperties> props(entries.size());
    List<vector> positions(entries.size());
    List<vector> velocities(entries.size());
    labelList cells(entries.size());
    const cellLocator locator(mesh);
    forAll(entries, i)
    {
        dictionary pdict(defaults);
        pdict.merge(entries[i]);
        pdict.name() = dict.name() + "/particles[" + Foam::name(i) + "]";
        checkKeys(pdict, particleKeys);

        props[i] = particleProperties(pdict, Rmax, betaDefault);
        positions[i] = pdict.get<vector>("position");
        velocities[i] = pdict.get<vector>("U");
        cells[i] = locator.find(positions[i]);
    }

    // Of the processors holding a position, the lowest adds it (one
    // reduction for all particles)
    labelList owner(entries.size(), Pstream::nProcs());
    forAll(cells, i)
    {
        if (cells[i] >= 0)
        {
            owner[i] = Pstream::myProcNo();
        }
    }
    if (Pstream::parRun())
    {
        Pstream::listCombineGather(owner, minEqOp<label>());
        Pstream::listCombineScatter(owner);
    }

    forAll(entries, i)
    {
        if (owner[i] == Pstream::nProcs())
        {
            FatalIOErrorInFunction(dict)
                << "Particle " << i << " of " << dict.name()
                << " has position " << positions[i]
                << ", which is outside the mesh" << exit(FatalIOError);
        }
        if (owner[i] == Pstream::myProcNo())
        {
            const particleProperties& p = props[i];
            cloud.addParticle
            (
                new emParticle
                (
                    mesh, positions[i], cells[i], velocities[i],
                    p.R, p.rho, p.Q, p.gamma, p.c, p.beta, i
                )
            );
        }
    }
}


// ************************************************************************* //
