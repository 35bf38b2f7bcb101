/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "pairHalo.H"
#include "gatherAll.H"
#include "PstreamBuffers.H"
#include "UIPstream.H"
#include "UOPstream.H"
#include <algorithm>
#include <cmath>
#include "eigenVector.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

std::array<long, 3> Foam::pairHalo::binOf
(
    const Eigen::Vector3d& x,
    const std::array<long, 3>& nBins
) const
{
    const Eigen::Vector3d t = box_.local(x);
    std::array<long, 3> c;
    for (int dir = 0; dir < 3; ++dir)
    {
        const double s =
            box_.periodic(dir) ? t[dir] - std::floor(t[dir]) : t[dir];
        const double n = double(nBins[dir]);
        c[dir] = long(std::min(std::max(s*n, 0.0), n - 1));
    }
    return c;
}


bool Foam::pairHalo::touches
(
    const std::array<long, 3>& c,
    const std::vector<long>& sortedBins,
    const std::array<long, 3>& nBins
) const
{
    long k[3][3];
    int nk[3];
    for (int dir = 0; dir < 3; ++dir)
    {
        const long n = nBins[dir];
        nk[dir] = 0;
        for (long offset = -1; offset <= 1; ++offset)
        {
            const long b = c[dir] + offset;
            if (b >= 0 && b < n)
            {
                k[dir][nk[dir]++] = b;
            }
            else if (box_.periodic(dir))
            {
                k[dir][nk[dir]++] = (b + n) % n;
            }
        }
    }
    for (int z = 0; z < nk[2]; ++z)
    {
        for (int y = 0; y < nk[1]; ++y)
        {
            for (int x = 0; x < nk[0]; ++x)
            {
                const long b = binIndex({k[0][x], k[1][y], k[2][z]}, nBins);
                if
                (
                    std::binary_search(sortedBins.begin(), sortedBins.end(), b)
                )
                {
                    return true;
                }
            }
        }
    }
    return false;
}


double Foam::pairHalo::gap
(
    const int dir,
    const double y,
    const double lo,
    const double hi
) const
{
    if (!box_.periodic(dir))
    {
        return std::max(std::max(lo - y, y - hi), 0.0);
    }
    // The image of y in [lo, lo + L), and the one below it
    const double L = box_.length()[dir];
    const double u = (y - lo) - L*std::floor((y - lo)/L);
    return std::max(std::min(u - (hi - lo), L - u), 0.0);
}


bool Foam::pairHalo::boxesWithinCut
(
    const double* a,
    const double* b
) const
{
    // The Minkowski gap: a's lower corner against b grown by a's width
    double d2 = 0;
    for (int dir = 0; dir < 3; ++dir)
    {
        const double wa = a[3 + dir] - a[dir];
        const double g = gap(dir, a[dir], b[dir] - wa, b[3 + dir]);
        d2 += g*g;
    }
    return d2 < cut_*cut_;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::pairHalo::pairHalo
(
    const emp::Box& box,
    const double cut,
    const polyMesh& mesh
)
:
    box_(box),
    cut_(cut),
    nBins_{{1, 1, 1}},
    send_(Pstream::nProcs()),
    haloProc_(),
    domains_(),
    nCover_{{1, 1, 1}},
    cover_(Pstream::nProcs()),
    nBuilds_(0),
    sizes_{0, 0, 0},
    anchorIntervals_()
{
    const boundBox domain(mesh.points(), false);
    scalarList mine(6);
    for (direction dir = 0; dir < 3; ++dir)
    {
        mine[dir] = domain.min()[dir];
        mine[3 + dir] = domain.max()[dir];
    }
    label offset;
    domains_ = allGather(mine, offset);
    for (int dir = 0; dir < 3; ++dir)
    {
        // At least cut wide; at most 2^20 per direction (wider bins only
        // make the test coarser)
        const double fit = std::floor(box.length()[dir]/cut);
        nBins_[dir] = long(std::min(std::max(fit, 1.0), 1048576.0));
    }

    // The cover grid: bins at least cut wide (a particle moving less than
    // cut reaches a cell in one of the 27 bins around its own) and at
    // least the mean cell wide (the bins a processor's cells overlap are
    // then at most about as many as its cells)
    const label nCells = returnReduce(mesh.nCells(), sumOp<label>());
    const Eigen::Vector3d& L = box.length();
    const double meanCell =
        std::cbrt(L[0]*L[1]*L[2]/double(max(nCells, label(1))));
    const double width = std::max(cut, meanCell);
    for (int dir = 0; dir < 3; ++dir)
    {
        const double fit = std::floor(L[dir]/width);
        nCover_[dir] = long(std::min(std::max(fit, 1.0), 1048576.0));
    }
    shareCover(coverBins(mesh));
}


std::vector<long> Foam::pairHalo::coverBins(const polyMesh& mesh) const
{
    const pointField& points = mesh.points();
    const faceList& faces = mesh.faces();
    std::vector<long> bins;
    bins.reserve(std::size_t(mesh.nCells()));
    for (const cell& c : mesh.cells())
    {
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL);
        Eigen::Vector3d hi = -lo;
        for (const label facei : c)
        {
            for (const label pointi : faces[facei])
            {
                const Eigen::Vector3d y = toEigen(points[pointi]);
                lo = lo.cwiseMin(y);
                hi = hi.cwiseMax(y);
            }
        }
        // Bins [first, last] per direction, the box shrunk by 1e-9 of a
        // bin (a cell whose face lies on a bin's edge does not overlap
        // the bin beyond it; the 27 around a bin have a bin of slack)
        const Eigen::Vector3d tlo = box_.local(lo);
        const Eigen::Vector3d thi = box_.local(hi);
        long first[3], last[3];
        for (int dir = 0; dir < 3; ++dir)
        {
            const double n = double(nCover_[dir]);
            const double a = tlo[dir]*n + 1e-9;
            const double b = thi[dir]*n - 1e-9;
            first[dir] = long(std::min(std::max(std::floor(a), 0.0), n - 1));
            last[dir] = long
            (
                std::min(std::max(std::floor(std::max(a, b)), 0.0), n - 1)
            );
        }
        for (long z = first[2]; z <= last[2]; ++z)
        {
            for (long y = first[1]; y <= last[1]; ++y)
            {
                for (long x = first[0]; x <= last[0]; ++x)
                {
                    bins.push_back(binIndex({x, y, z}, nCover_));
                }
            }
        }
    }
    std::sort(bins.begin(), bins.end());
    bins.erase(std::unique(bins.begin(), bins.end()), bins.end());
    return bins;
}


void Foam::pairHalo::shareCover(const std::vector<long>& mine)
{
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();

    PstreamBuffers bufs(Pstream::commsTypes::nonBlocking);
    for (label q = 0; q < nProcs; ++q)
    {
        // The same test on both sides: the lower-numbered box against the
        // other
        const label a = min(q, me), b = max(q, me);
        if (q == me || !boxesWithinCut(&domains_[6*a], &domains_[6*b]))
        {
            continue;
        }
        // Of this processor's bins, those within cut of q's box
        DynamicList<scalar> values(label(mine.size()));
        for (const long bin : mine)
        {
            const long c[3] =
            {
                bin % nCover_[0],
                (bin/nCover_[0]) % nCover_[1],
                bin/(nCover_[0]*nCover_[1])
            };
            double bb[6];
            for (int dir = 0; dir < 3; ++dir)
            {
                const double w = box_.length()[dir]/double(nCover_[dir]);
                bb[dir] = box_.lower()[dir] + c[dir]*w;
                bb[3 + dir] = bb[dir] + w;
            }
            if (boxesWithinCut(bb, &domains_[6*q]))
            {
                values.append(double(bin));
            }
        }
        UOPstream os(q, bufs);
        os << values;
    }
    labelList bytes;
    bufs.finishedSends(bytes);
    for (label q = 0; q < nProcs; ++q)
    {
        cover_[q].clear();
        if (q != me && bytes[q])
        {
            UIPstream is(q, bufs);
            const scalarList values(is);
            cover_[q].assign(values.begin(), values.end());
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::pairHalo::build
(
    const std::vector<Eigen::Vector3d>& anchors,
    const label nOwn
)
{
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();
    const label n = nOwn;
    const std::vector<Eigen::Vector3d>& x = anchors;
    const label nAnchors = label(anchors.size());

    // 1. Every processor's box of its anchors: (any, lower, upper). In a
    // periodic direction the anchors' short interval around the period
    // (emp::pointsInterval): a plain bounding box of a group that
    // straddles the periodic face, or of a layer on both of its sides,
    // spans the whole period, and every particle of a neighbour would be
    // a candidate at every build
    scalarList mine(7, 0.0);
    if (nAnchors)
    {
        mine[0] = 1;
        anchorIntervals_ = emp::pointsIntervals(box_, anchors, cut_);
        for (int dir = 0; dir < 3; ++dir)
        {
            mine[1 + dir] = anchorIntervals_[dir].lower;
            mine[4 + dir] = anchorIntervals_[dir].upper;
        }
    }
    label offset;
    const scalarList boxes(allGather(mine, offset));

    const double cut2 = cut_*cut_;
    auto nearBox = [&](const Eigen::Vector3d& y, const label q)
    {
        double d2 = 0;
        for (int dir = 0; dir < 3; ++dir)
        {
            const double g =
                gap(dir, y[dir], boxes[7*q + 1 + dir], boxes[7*q + 4 + dir]);
            d2 += g*g;
        }
        return d2 < cut2;
    };

    // 2. Candidates: boxes closer than cut (the Minkowski gap); to each,
    // the bins of this processor's anchors within cut of its box
    List<std::vector<label>> near(nProcs);
    PstreamBuffers binBufs(Pstream::commsTypes::nonBlocking);
    for (label q = 0; q < nProcs; ++q)
    {
        if (q == me || !nAnchors || boxes[7*q] == 0)
        {
            continue;
        }
        // The same test on both processors: a the lower-numbered
        const label a = min(q, me), b = max(q, me);
        if (!boxesWithinCut(&boxes[7*a + 1], &boxes[7*b + 1]))
        {
            continue;
        }
        for (label i = 0; i < n; ++i)
        {
            if (nearBox(x[i], q))
            {
                near[q].push_back(i);
            }
        }
        std::vector<long> bins;
        for (const Eigen::Vector3d& a : anchors)
        {
            if (nearBox(a, q))
            {
                bins.push_back(binIndex(binOf(a, nBins_), nBins_));
            }
        }
        std::sort(bins.begin(), bins.end());
        bins.erase(std::unique(bins.begin(), bins.end()), bins.end());
        // Bin indices beyond label: send them as doubles (exact to 2^53)
        scalarList binValues(bins.size());
        forAll(binValues, k)
        {
            binValues[k] = double(bins[k]);
        }
        UOPstream os(q, binBufs);
        os << binValues;
    }
    labelList binBytes;
    binBufs.finishedSends(binBytes);

    // 3. Send a candidate particle where a bin around it holds anchors of
    // the receiver within cut of this processor's box
    for (label q = 0; q < nProcs; ++q)
    {
        send_[q].clear();
        if (q == me || !binBytes[q])
        {
            continue;
        }
        UIPstream is(q, binBufs);
        const scalarList binValues(is);
        std::vector<long> theirs(binValues.size());
        forAll(binValues, k)
        {
            theirs[k] = long(binValues[k]);
        }
        DynamicList<label> list;
        for (const label i : near[q])
        {
            if (touches(binOf(x[i], nBins_), theirs, nBins_))
            {
                list.append(i);
            }
        }
        send_[q].transfer(list);
    }

    orderHalo();
    label nSent = 0, nNeighbours = 0;
    forAll(send_, q)
    {
        if (send_[q].size())
        {
            nSent += send_[q].size();
            ++nNeighbours;
        }
    }
    sizes_.maxSent = returnReduce(nSent, maxOp<label>());
    sizes_.totalSent = returnReduce(nSent, sumOp<label>());
    sizes_.maxNeighbours = returnReduce(nNeighbours, maxOp<label>());
    ++nBuilds_;
}


void Foam::pairHalo::orderHalo()
{
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();
    PstreamBuffers countBufs(Pstream::commsTypes::nonBlocking);
    forAll(send_, q)
    {
        if (send_[q].size())
        {
            UOPstream os(q, countBufs);
            os << send_[q].size();
        }
    }
    labelList countBytes;
    countBufs.finishedSends(countBytes);
    DynamicList<label> haloProc;
    for (label q = 0; q < nProcs; ++q)
    {
        if (q != me && countBytes[q])
        {
            UIPstream is(q, countBufs);
            label count;
            is >> count;
            for (label k = 0; k < count; ++k)
            {
                haloProc.append(q);
            }
        }
    }
    haloProc_.transfer(haloProc);
}


void Foam::pairHalo::findMigrants
(
    const std::vector<Eigen::Vector3d>& x,
    const double d
)
{
    const label me = Pstream::myProcNo();
    if (!(d < cut_))
    {
        FatalErrorInFunction
            << "A migrant distance " << d << " of at least the cut " << cut_
            << " (the cover bins are only cut wide)" << abort(FatalError);
    }
    forAll(send_, q)
    {
        DynamicList<label> list;
        for (label i = 0; q != me && i < label(x.size()); ++i)
        {
            double d2 = 0;
            for (int dir = 0; dir < 3; ++dir)
            {
                const double g = gap
                (
                    dir, x[i][dir], domains_[6*q + dir], domains_[6*q + 3 + dir]
                );
                d2 += g*g;
            }
            if (d2 < d*d && touches(binOf(x[i], nCover_), cover_[q], nCover_))
            {
                list.append(i);
            }
        }
        send_[q].transfer(list);
    }
    orderHalo();
}


void Foam::pairHalo::checkReceived(const label n, const label nComp) const
{
    if (n != haloProc_.size()*nComp)
    {
        FatalErrorInFunction
            << "Received " << n << " values for " << haloProc_.size()
            << " halo particles of " << nComp << " each" << exit(FatalError);
    }
}


// ************************************************************************* //
