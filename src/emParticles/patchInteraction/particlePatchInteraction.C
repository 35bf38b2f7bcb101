/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "particlePatchInteraction.H"
#include "emParticle.H"
#include "checkedRead.H"
#include "coupledPolyPatch.H"
#include "symmetryPlanePolyPatch.H"
#include "symmetryPolyPatch.H"
#include "wedgePolyPatch.H"
#include "emptyPolyPatch.H"
#include "calculatedFvPatchFields.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::particlePatchInteraction::interactionType>
Foam::particlePatchInteraction::interactionTypeNames
({
    { interactionType::rebound, "rebound" },
    { interactionType::escape, "escape" },
    { interactionType::stick, "stick" },
});


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

bool Foam::particlePatchInteraction::handledByOpenFOAM(const polyPatch& pp)
{
    return
        isA<coupledPolyPatch>(pp)
     || isA<symmetryPlanePolyPatch>(pp)
     || isA<symmetryPolyPatch>(pp)
     || isA<wedgePolyPatch>(pp)
     || isA<emptyPolyPatch>(pp);
}


void Foam::particlePatchInteraction::readPatch
(
    const label patchi,
    const dictionary& dict
)
{
    type_[patchi] = interactionTypeNames.get("type", dict);
    if (type_[patchi] == interactionType::rebound)
    {
        e_[patchi] = readInRange(dict, "e", 0, 1);
    }
}


Foam::volScalarField Foam::particlePatchInteraction::depositField
(
    const word& name,
    const dimensionSet& dims
)
{
    return volScalarField
    (
        IOobject
        (
            name,
            mesh_.time().timeName(),
            mesh_,
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        ),
        mesh_,
        dimensionedScalar(dims, Zero),
        calculatedFvPatchScalarField::typeName
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particlePatchInteraction::particlePatchInteraction
(
    const fvMesh& mesh,
    const dictionary& dict
)
:
    mesh_(mesh),
    type_(mesh.boundaryMesh().size(), interactionType::none),
    e_(mesh.boundaryMesh().size(), Zero),
    depositedNumber_(depositField("depositedNumber", dimless)),
    depositedMass_(depositField("depositedMass", dimMass)),
    nEscaped_(0)
{
    wordList missing;
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (handledByOpenFOAM(pp))
        {
            continue;
        }
        const dictionary* pdict = dict.findDict(pp.name());
        if (pdict)
        {
            readPatch(pp.index(), *pdict);
        }
        else
        {
            missing.append(pp.name());
        }
    }

    if (missing.size())
    {
        FatalIOErrorInFunction(dict)
            << "No particle interaction given in " << dict.name()
            << " for patches " << missing << nl
            << "    add an entry per patch (name or regular expression): "
            << "{ type <" << interactionTypeNames.sortedToc() << ">; }"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::particlePatchInteraction::correct(emParticle& p, bool& keepParticle)
{
    const label patchi = p.patch();
    switch (type_[patchi])
    {
        case interactionType::none:
        {
            return false;
        }
        case interactionType::rebound:
        {
            // normal() points out of the domain at the face being hit
            const vector n = p.normal();
            const scalar e = e_[patchi];
            for (vector* Up : {&p.U(), &p.U0()})
            {
                const scalar Un = (*Up & n);
                if (Un > 0)
                {
                    *Up -= (1 + e)*Un*n;
                }
            }
            return true;
        }
        case interactionType::escape:
        {
            ++nEscaped_;
            keepParticle = false;
            return true;
        }
        case interactionType::stick:
        {
            const label facei =
                p.face() - mesh_.boundaryMesh()[patchi].start();
            depositedNumber_.boundaryFieldRef()[patchi][facei] += 1;
            depositedMass_.boundaryFieldRef()[patchi][facei] += p.mass();
            keepParticle = false;
            return true;
        }
    }
    return false;
}


Foam::scalar Foam::particlePatchInteraction::nDeposited() const
{
    scalar n = 0;
    forAll(depositedNumber_.boundaryField(), patchi)
    {
        n += sum(depositedNumber_.boundaryField()[patchi]);
    }
    return returnReduce(n, sumOp<scalar>());
}


// ************************************************************************* //
