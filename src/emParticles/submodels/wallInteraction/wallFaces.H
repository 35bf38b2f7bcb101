/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::wallFaces

Description
    The faces of some wall patches that particles of radius up to R_max may
    touch, found without a particle's cell: every processor's faces of the
    patches, gathered once at construction, of which each processor keeps
    those whose bounding box lies within the reach R_max (1 + 0.2) of its
    own mesh's bounding box (walls are surfaces: few faces), listed in a
    bin grid over that box (kernels/wallContact.H). Each face keeps its
    outward unit normal, the patch it belongs to (its index in the list
    given) and where it lives (processor and face of the patch there).
    Used by wallInteraction (contact walls) and by particlePatchInteraction
    (stick at the surface).

SourceFiles
    wallFaces.C

\*---------------------------------------------------------------------------*/

#ifndef wallFaces_H
#define wallFaces_H

#include "fvMesh.H"
#include "wallContact.H"
#include <memory>
#include <vector>

namespace Foam
{

class wallFaces
{
    // Private Data

        std::vector<std::vector<Eigen::Vector3d>> faces_;
        std::vector<Eigen::Vector3d> normal_;
        std::vector<int> patch_;

        //- The processor that holds each face, and its index in the patch
        std::vector<int> proc_;
        std::vector<int> patchFace_;

        std::unique_ptr<emp::WallFaceBins> bins_;


public:

    //- The faces of the given patches within reach of this processor
    wallFaces(const fvMesh& mesh, const labelList& patches, const scalar Rmax);


    // Member Functions

        //- Each face near x with its point nearest to x
        std::vector<emp::WallCandidate> near(const Eigen::Vector3d& x) const;

        //- The contacts of a sphere at x of radius R (wallContact.H)
        std::vector<emp::WallSite> sites
        (
            const Eigen::Vector3d& x,
            const scalar R
        ) const
        {
            return emp::wallSites(x, R, near(x));
        }

        //- Does x lie on or behind the wall, seen from the nearest of the
        //  faces 'near' (the nearest point's faces: inside when x sees
        //  one of them from its inner side)?
        bool behind
        (
            const Eigen::Vector3d& x,
            const std::vector<emp::WallCandidate>& near
        ) const;

        //- Face f's patch (its index in the list given)
        int patch(const int f) const
        {
            return patch_[f];
        }

        //- Face f's processor, and its index in the patch there
        int proc(const int f) const
        {
            return proc_[f];
        }

        int patchFace(const int f) const
        {
            return patchFace_[f];
        }

        label size() const
        {
            return label(faces_.size());
        }

        scalar reach() const
        {
            return bins_->reach();
        }
};

} // End namespace Foam

#endif

// ************************************************************************* //
