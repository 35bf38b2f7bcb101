/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "initialOverlaps.H"
#include "pairHalo.H"
#include "volMesh.H"
#include "eigenVector.H"
#include "neighbourSearch.H"
#include "checkedRead.H"
#include <sstream>

Foam::initialOverlapsMode Foam::readInitialOverlapsMode
(
    const dictionary& properties
)
{
    static const Enum<initialOverlapsMode> names
    ({
        { initialOverlapsMode::error, "error" },
        { initialOverlapsMode::allow, "allow" },
    });
    return readChoice
    (
        properties, "initialOverlaps", names, initialOverlapsMode::error
    );
}


void Foam::checkInitialOverlaps
(
    const Cloud<emParticle>& cloud,
    const fvMesh& mesh,
    const Vector<bool>& periodic,
    const fileName& source,
    const initialOverlapsMode mode
)
{
    // This processor's particles first, then (in parallel) the halo: the
    // others' particles within 2 Rmax of its own (pairHalo.H). Memory and
    // work O(N/P + halo) per processor; no processor gathers the cloud
    std::vector<Eigen::Vector3d> x;
    std::vector<scalar> R;
    std::vector<label> id;
    x.reserve(cloud.size());
    R.reserve(cloud.size());
    id.reserve(cloud.size());
    scalar Rmax = 0;
    for (const emParticle& p : cloud)
    {
        x.push_back(toEigen(p.r()));
        R.push_back(p.R());
        id.push_back(p.id());
        Rmax = max(Rmax, p.R());
    }
    reduce(Rmax, maxOp<scalar>());
    const label nOwn = label(x.size());
    const scalar range = max(2*Rmax, SMALL);

    // Periodic images only when the mesh fills its bounding box
    const boundBox& bb = mesh.bounds();
    const bool boxMesh =
        mag(gSum(mesh.V()) - bb.volume()) <= 1e-9*bb.volume();
    const emp::Box box
    (
        toEigen(bb.min()),
        toEigen(bb.max()),
        {
            boxMesh && periodic.x(),
            boxMesh && periodic.y(),
            boxMesh && periodic.z()
        }
    );
    if (Pstream::parRun())
    {
        pairHalo halo(box, range, mesh);
        halo.build(x, nOwn);
        std::vector<double> received;
        halo.send
        (
            5,
            [&](const label i, double* p)
            {
                p[0] = double(id[i]);
                p[1] = R[i];
                for (int c = 0; c < 3; ++c)
                {
                    p[2 + c] = x[i][c];
                }
            },
            received
        );
        for (std::size_t k = 0; k < received.size(); k += 5)
        {
            id.push_back(label(received[k]));
            R.push_back(received[k + 1]);
            x.emplace_back(received[k + 2], received[k + 3], received[k + 4]);
        }
    }

    // A pair of an own and a halo particle is found on both processors:
    // counted on the one whose particle has the smaller id
    label nOverlaps = 0;
    scalar deepest = 0;
    OStringStream pairs;
    auto visit = [&](const int i, const int j, const Eigen::Vector3d& rij)
    {
        const bool ownI = i < nOwn;
        const bool ownJ = j < nOwn;
        if
        (
            (!ownI && !ownJ)
         || (!ownJ && id[j] < id[i])
         || (!ownI && id[i] < id[j])
        )
        {
            return;
        }
        const scalar d = rij.norm();
        if (d < R[i] + R[j])
        {
            deepest = max(deepest, (R[i] + R[j] - d)/(R[i] + R[j]));
        }
        if (d < R[i] + R[j] && nOverlaps++ < 10)
        {
            pairs<< "    particles " << id[i] << " and " << id[j]
                << ": distance " << d << " < R_i + R_j = " << R[i] + R[j]
                << nl;
        }
    };
    bool searched = false;
    if (x.size() > 1000)
    {
        try
        {
            std::vector<char> own(x.size(), 0);
            std::fill(own.begin(), own.begin() + nOwn, 1);
            emp::NeighbourSearch search(box, range, 0);
            search.build(x, own);
            search.forEachPair(x, visit);
            searched = true;
        }
        catch (const std::invalid_argument&)
        {
            // A periodic box shorter than 3 ranges: the direct sum below
        }
    }
    if (!searched)
    {
        emp::forEachPairDirect(box, range, x, visit);
    }

    // The count over all processors, and the first processors' pairs (up
    // to ten in all) in the message every processor stops with
    const label total = returnReduce(nOverlaps, sumOp<label>());
    if (total)
    {
        List<string> parts(Pstream::nProcs());
        parts[Pstream::myProcNo()] = nOverlaps ? pairs.str() : string();
        Pstream::gatherList(parts);
        Pstream::scatterList(parts);
        string listed;
        label nListed = 0;
        for (const string& part : parts)
        {
            std::istringstream is(part);
            std::string line;
            while (nListed < 10 && std::getline(is, line))
            {
                listed += line + '\n';
                ++nListed;
            }
        }
        if (mode == initialOverlapsMode::allow)
        {
            Info<< "Warning: " << total << " overlapping pairs of initial"
                << " particles in " << source << ", the deepest by "
                << returnReduce(deepest, maxOp<scalar>()) << " of R_i + R_j;"
                << " started from them (initialOverlaps allow): the contact"
                << " law pushes them apart" << nl << listed.c_str() << endl;
            return;
        }
        FatalErrorInFunction
            << total << " overlapping pairs of initial particles in "
            << source << nl << listed.c_str()
            << "(a packing with small overlaps can start from them with"
            << " 'initialOverlaps allow;' in the cloud properties)"
            << exit(FatalError);
    }
}


// ************************************************************************* //
