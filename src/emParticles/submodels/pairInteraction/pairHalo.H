/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Class
    Foam::pairHalo

Description
    The halo of the pair interactions in a parallel run (doc/numerics.md
    Sec. 7): which of this processor's particles the other processors need
    for the pairs of their own particles, and the exchange of those
    particles' data. Each processor then evaluates the pairs of its own
    particles only; a pair across a processor boundary is evaluated on both
    sides, each side keeping the force on its own particle.

    Membership (build, collective). With cut = range + skin, each
    processor names its anchors, the points it needs every particle within
    cut of (its own particles; pairUniverse.H adds the ones it may own
    before the next build), and:
      1. every processor's bounding box of its anchors is gathered
         (7 numbers per processor); in a periodic direction the box is
         the anchors' short interval around the period
         (emp::pointsInterval), not their least and greatest coordinate:
         a processor whose anchors lie on both sides of a periodic face
         (or whose anchors include one that crossed it since the last
         build) would otherwise span the whole period, and every
         particle of its neighbours would become a candidate;
      2. processors p and q whose boxes come closer than cut (periodic
         images included) are candidates of each other; p sends q the bins
         of a global bin grid (bins over the search box, at least cut wide,
         wrapped in the periodic directions) that hold p's anchors within
         cut of q's box;
      3. p sends its particle i to q when i lies within cut of q's box and
         one of the 27 bins around i's bin is among the bins q sent.
    Both tests are necessary for i to be within cut of an anchor of q, so
    no pair closer than cut is missed; the second keeps a processor whose
    box is large (a non-convex scotch domain) from receiving every
    particle in its box. A particle crossing a periodic face needs nothing
    extra: it is sent with its own position and the pair loop takes the
    minimum image (emp::Box::separation).

    Exchange: send() streams a fixed number of doubles per particle along
    the lists of the last build; the halo is ordered by the processor it
    came from, each in that processor's order, and keeps this order until
    the next build. Memory and messages are O(N/P + halo) per processor,
    apart from the box gather (O(P)) and the message sizes of
    PstreamBuffers (an all-to-all of P numbers per exchange).

    Serial runs need no halo: pairInteraction does not construct one.

SourceFiles
    pairHalo.C

\*---------------------------------------------------------------------------*/

#ifndef pairHalo_H
#define pairHalo_H

#include "neighbourSearch.H"
#include "labelList.H"
#include "boundBox.H"
#include "polyMesh.H"
#include "scalarList.H"
#include "PstreamBuffers.H"
#include "UIPstream.H"
#include "UOPstream.H"
#include <array>
#include <vector>

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class pairHalo Declaration
\*---------------------------------------------------------------------------*/

class pairHalo
{
public:

    //- Sizes of the last build, reduced over the processors
    struct sizes
    {
        //- Largest number of particles one processor sent
        label maxSent;

        //- Particles sent by all processors together
        label totalSent;

        //- Largest number of processors one processor sent to
        label maxNeighbours;
    };


private:

    // Private Data

        //- The search box (periodic directions, bin wrap)
        const emp::Box box_;

        //- Interaction range + skin
        const double cut_;

        //- Bins of the global grid per direction (each at least cut wide)
        std::array<long, 3> nBins_;

        //- Per processor: this processor's particles sent there
        List<labelList> send_;

        //- Processor each halo particle came from, in halo order
        labelList haloProc_;

        //- Every processor's box of its mesh cells (lower, upper; 6 per
        //  processor)
        scalarList domains_;

        //- The cover grid's bins per direction: at least cut and the mean
        //  cell size wide
        std::array<long, 3> nCover_;

        //- Per processor whose cells' box comes within cut of this one's:
        //  the sorted bins of the cover grid that its cells overlap, of
        //  those within cut of this processor's box (empty for the others)
        List<std::vector<long>> cover_;

        label nBuilds_;

        sizes sizes_;

        //- The intervals of this processor's anchors at the last build
        //  (emp::pointsIntervals on bins cut wide; none without anchors)
        std::array<emp::PointsInterval, 3> anchorIntervals_;


    // Private Member Functions

        //- Bin coordinates of position x on a grid of n bins (wrapped in
        //  periodic directions, clamped to the grid in the others)
        std::array<long, 3> binOf
        (
            const Eigen::Vector3d& x,
            const std::array<long, 3>& n
        ) const;

        static long binIndex
        (
            const std::array<long, 3>& c,
            const std::array<long, 3>& n
        )
        {
            return c[0] + n[0]*(c[1] + n[1]*c[2]);
        }

        //- Does one of the 27 bins around c on a grid of n bins appear in
        //  the sorted list?
        bool touches
        (
            const std::array<long, 3>& c,
            const std::vector<long>& sortedBins,
            const std::array<long, 3>& n
        ) const;

        //- The bins of the cover grid that this processor's cells overlap
        //  (each cell's box, shrunk by 1e-9 of a bin), sorted
        std::vector<long> coverBins(const polyMesh& mesh) const;

        //- Share the cover bins with the processors whose cells' boxes
        //  come within cut of this one's; collective
        void shareCover(const std::vector<long>& mine);

        //- Stop unless n values of nComp each per halo particle came
        void checkReceived(const label n, const label nComp) const;

        //- Tell each processor how many particles come from here (the
        //  halo's order: by sending processor); collective
        void orderHalo();

        //- Distance along direction dir from coordinate y to the interval
        //  [lo, hi] (over the periodic images of y when periodic)
        double gap(const int dir, const double y, const double lo,
            const double hi) const;

        //- Do boxes a and b (each lower x y z, upper x y z) come closer
        //  than cut (periodic images included)?
        bool boxesWithinCut(const double* a, const double* b) const;


public:

    //- Construct for the search box, the cut (range + skin) and this
    //  processor's mesh; collective
    pairHalo
    (
        const emp::Box& box,
        const double cut,
        const polyMesh& mesh
    );


    // Member Functions

        //- Decide which of this processor's particles (the first nOwn
        //  anchors) go to which processor: those within cut of another's
        //  anchors (its own particles, then any that may become its own);
        //  collective
        void build
        (
            const std::vector<Eigen::Vector3d>& anchors,
            const label nOwn
        );

        //- Send lists of the particles (positions x) that may move into
        //  another processor's cells before a particle moves d (d < cut):
        //  closer than d to its cells' box (periodic images included) and
        //  with one of the 27 cover bins around theirs overlapped by one
        //  of its cells; a halo for send(), not a build; collective
        void findMigrants(const std::vector<Eigen::Vector3d>& x, double d);

        //- This processor's particles (indices into x) the last build
        //  sends to processor q
        const labelList& sendList(const label q) const
        {
            return send_[q];
        }

        //- Send nComp doubles per particle along the lists of the last
        //  build, pack(i, p) writing particle i's to p[0, nComp); the
        //  halo's into 'halo' in halo order; collective
        template<class Pack>
        void send
        (
            const label nComp,
            const Pack& pack,
            std::vector<double>& halo
        ) const;

        //- Number of halo particles (received at the last build)
        label size() const
        {
            return haloProc_.size();
        }

        //- Number of builds so far
        label nBuilds() const
        {
            return nBuilds_;
        }

        //- Sizes of the last build
        const sizes& lastSizes() const
        {
            return sizes_;
        }

        //- The intervals of this processor's anchors at the last build,
        //  on bins cut wide (the neighbour search's window is built from
        //  them: emp::windowAround); not set when it had none
        const std::array<emp::PointsInterval, 3>& anchorIntervals() const
        {
            return anchorIntervals_;
        }
};

} // End namespace Foam


// * * * * * * * * * * * * * * * Member Templates  * * * * * * * * * * * * * //

template<class Pack>
void Foam::pairHalo::send
(
    const label nComp,
    const Pack& pack,
    std::vector<double>& halo
) const
{
    const label me = Pstream::myProcNo();
    PstreamBuffers bufs(Pstream::commsTypes::nonBlocking);
    forAll(send_, q)
    {
        const labelList& list = send_[q];
        if (list.empty())
        {
            continue;
        }
        scalarList values(list.size()*nComp);
        forAll(list, k)
        {
            pack(list[k], values.begin() + k*nComp);
        }
        UOPstream os(q, bufs);
        os << values;
    }
    labelList bytes;
    bufs.finishedSends(bytes);

    halo.clear();
    forAll(bytes, q)
    {
        if (q != me && bytes[q])
        {
            UIPstream is(q, bufs);
            const scalarList values(is);
            halo.insert(halo.end(), values.begin(), values.end());
        }
    }
    checkReceived(label(halo.size()), nComp);
}

#endif

// ************************************************************************* //
