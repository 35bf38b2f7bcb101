/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "initialOverlaps.H"
#include "gatherAll.H"
#include "volMesh.H"
#include "eigenVector.H"
#include "neighbourSearch.H"

void Foam::checkInitialOverlaps
(
    const Cloud<emParticle>& cloud,
    const fvMesh& mesh,
    const Vector<bool>& periodic,
    const fileName& source
)
{
    List<vector> centres(cloud.size());
    scalarList radii(cloud.size());
    labelList ids(cloud.size());
    label n = 0;
    for (const emParticle& p : cloud)
    {
        centres[n] = p.r();
        radii[n] = p.R();
        ids[n] = p.id();
        ++n;
    }
    const List<vector> x(masterGather(centres));
    const scalarList R(masterGather(radii));
    const labelList id(masterGather(ids));

    // Periodic images only when the mesh fills its bounding box
    const boundBox& bb = mesh.bounds();
    const bool boxMesh =
        mag(gSum(mesh.V()) - bb.volume()) <= 1e-9*bb.volume();
    if (!Pstream::master())
    {
        return;
    }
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
    std::vector<Eigen::Vector3d> xe(x.size());
    scalar Rmax = 0;
    forAll(x, i)
    {
        xe[i] = toEigen(x[i]);
        Rmax = max(Rmax, R[i]);
    }

    label nOverlaps = 0;
    OStringStream pairs;
    auto visit = [&](const int i, const int j, const Eigen::Vector3d& rij)
    {
        const scalar d = rij.norm();
        if (d < R[i] + R[j] && nOverlaps++ < 10)
        {
            pairs<< "    particles " << id[i] << " and " << id[j]
                << ": distance " << d << " < R_i + R_j = " << R[i] + R[j]
                << nl;
        }
    };
    const scalar range = max(2*Rmax, SMALL);
    bool searched = false;
    if (x.size() > 1000)
    {
        try
        {
            emp::NeighbourSearch search(box, range, 0);
            search.build(xe);
            search.forEachPair(xe, visit);
            searched = true;
        }
        catch (const std::invalid_argument&)
        {
            // A periodic box shorter than 3 ranges: the direct sum below
        }
    }
    if (!searched)
    {
        emp::forEachPairDirect(box, range, xe, visit);
    }

    if (nOverlaps)
    {
        FatalErrorInFunction
            << nOverlaps << " overlapping pairs of initial particles in "
            << source << nl << pairs.str() << exit(FatalError);
    }
}


// ************************************************************************* //
