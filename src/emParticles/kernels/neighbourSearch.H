/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    O(N) neighbour search for particle pairs in an axis-aligned box with
    per-direction periodicity: a cell (bin) list feeding a Verlet pair list
    that is kept between rebuilds (Sec. 7.3, Remark 1).

    Pair list. A build lists every pair closer than range + skin, range the
    interaction range (pair forces are zero beyond it, see
    interactionRange() in pairForces.H). update() rebuilds when any
    particle has moved more than skin/2 since the last build: a pair now
    closer than range was then closer than range + skin, so no interacting
    pair is ever missed. An optional refreshInterval > 0 rebuilds in
    addition every refreshInterval calls of update(), the paper's
    fixed-interval refresh; correctness never needs it. Displacements are
    measured by minimum image, so a particle the caller wraps through a
    periodic face has not moved. build(x, listed) lists only the pairs
    with at least one particle of listed[i] != 0: a processor's own
    particles and those that may become its own before the next build
    among its halo, whose pairs with each other are other processors'
    work (3.6 % of a processor's list in benchmarks/scale's pairs scene,
    10^5 particles on 2 ranks); the order of what is listed is unchanged.

    Cells. The cells span the box, or the window setWindow() gives (a
    decomposed run's processor bins only around its own particles; the
    pairs of the window's core are still all found, see setWindow). The
    cell size is at least range + skin (larger for dilute systems, to
    keep about one cell per particle at most over the binned volume), so a
    pair partner lies in the same or one of the 26 neighbouring cells. Each
    cell is paired with itself and with those of its neighbours that come
    before it in cell order (13 inside the box, where it is the half shell
    behind it): every pair is found exactly once. A periodic direction
    needs a box length of at least 3 (range + skin), so that the
    neighbouring cells are distinct and the minimum image is the only
    image in range; the constructor checks it and throws
    std::invalid_argument. Outside a periodic direction, and in a
    direction of the window, particles beyond the box (window) go to the
    edge cells.

    Layout. A build counting-sorts the particles by cell index (x fastest,
    z slowest; stable, so data in cell order keep their order) and stores
    the list compressed by row over the particles in cell order, each pair
    in the row of its later particle: every partner comes before its
    particle. The evaluation streams through the list; when the caller's
    arrays are in cell order too (reorder them with inCellOrder() after a
    build, then build again, as MD codes sort their particles every few
    hundred steps), it reads each particle's data first in the particle's
    own row, one sequential stream the hardware prefetches, and again as a
    partner while still in cache. Listed the other way round, a particle
    is first read as the partner of one a cell layer (N^(2/3) particles)
    before it, far ahead of the stream, from memory: the cost per particle
    then grew threefold from N = 1e3 to 1e6 (benchmarks/neighbourSearch).

    Indices refer to the positions given at the last build: call build()
    after adding, removing or reordering particles (update() rebuilds by
    itself only when the number changes). Indices are int.

    forEachPairDirect() and accumulatePairForcesDirect() are the O(N^2)
    all-pairs reference (Remark 1: results must not depend on the list).

Usage
    \verbatim
    const emp::Box box(lower, upper, {true, false, true});
    emp::NeighbourSearch search(box, range, skin);
    // optional, a processor of a decomposed run: bins only around the
    // points whose pairs it needs (its anchors)
    search.setWindow(emp::windowAround(box, anchors, range + skin));

    // each evaluation
    search.update(x);
    std::fill(F.begin(), F.end(), Eigen::Vector3d::Zero());
    search.accumulatePairForces
    (
        x,
        [&](const int i, const int j, const Eigen::Vector3d& rij)
        {
            return emp::pairForce(rij, v[j] - v[i], R[i], R[j], s[i]*s[j], c);
        },
        F
    );
    \endverbatim

Reference
    T. I. Zohdi, Embedded electromagnetically sensitive particle motion in
    functionalized fluids, Comp. Part. Mech. 1 (2014) 27-45.

\*---------------------------------------------------------------------------*/

#ifndef emp_neighbourSearch_H
#define emp_neighbourSearch_H

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace emp
{

/*---------------------------------------------------------------------------*\
                              Class Box Declaration
\*---------------------------------------------------------------------------*/

//- Axis-aligned box [lower, upper) with per-direction periodicity
class Box
{
    Eigen::Vector3d lower_;
    Eigen::Vector3d length_;
    Eigen::Vector3d invLength_;
    std::array<bool, 3> periodic_;

public:

    Box
    (
        const Eigen::Vector3d& lower,
        const Eigen::Vector3d& upper,
        const std::array<bool, 3>& periodic
    )
    :
        lower_(lower),
        length_(upper - lower),
        invLength_(length_.cwiseInverse()),
        periodic_(periodic)
    {
        if (!(length_.minCoeff() > 0))
        {
            std::ostringstream msg;
            msg << "Box: upper (" << upper.transpose() << ") must exceed "
                << "lower (" << lower.transpose() << ") in every direction";
            throw std::invalid_argument(msg.str());
        }
    }

    const Eigen::Vector3d& lower() const
    {
        return lower_;
    }

    const Eigen::Vector3d& length() const
    {
        return length_;
    }

    bool periodic(const int dir) const
    {
        return periodic_[dir];
    }

    //- Position x in box units: (x - lower)/length per direction
    Eigen::Vector3d local(const Eigen::Vector3d& x) const
    {
        return (x - lower_).cwiseProduct(invLength_);
    }

    //- Separation xj - xi, by minimum image in the periodic directions
    //  (any distance; rint rounds half to even, so swapping xi and xj
    //  negates the result exactly)
    Eigen::Vector3d separation
    (
        const Eigen::Vector3d& xi,
        const Eigen::Vector3d& xj
    ) const
    {
        Eigen::Vector3d r = xj - xi;
        for (int dir = 0; dir < 3; ++dir)
        {
            if (periodic_[dir])
            {
                r[dir] -= length_[dir]*std::rint(r[dir]*invLength_[dir]);
            }
        }
        return r;
    }
};


//- The part of the box a neighbour search bins over
//  (NeighbourSearch::setWindow): per direction either the whole box
//  (inactive) or the interval [lower, lower + width) of the coordinate,
//  a position in a periodic direction first unwrapped into
//  [lower, lower + L) (L the period)
struct SearchWindow
{
    std::array<bool, 3> active;
    Eigen::Vector3d lower;
    Eigen::Vector3d width;

    //- The whole box in every direction
    SearchWindow()
    :
        active{{false, false, false}},
        lower(Eigen::Vector3d::Zero()),
        width(Eigen::Vector3d::Zero())
    {}

    bool any() const
    {
        return active[0] || active[1] || active[2];
    }

    //- Coordinate dir of x, unwrapped into [lower, lower + L) when the
    //  direction is periodic (L its period)
    double unwrapped
    (
        const Box& box,
        const Eigen::Vector3d& x,
        const int dir
    ) const
    {
        const double d = x[dir] - lower[dir];
        if (!box.periodic(dir))
        {
            return x[dir];
        }
        const double L = box.length()[dir];
        return lower[dir] + (d - L*std::floor(d/L));
    }
};


//- The interval of coordinate dir that holds the points x (not empty),
//  as (lower, upper, found). In a non-periodic direction their least and
//  greatest coordinate. In a periodic one the complement of the largest
//  gap between them: the points are binned into bins about 'resolution'
//  wide around the period, the longest circular run of empty bins found,
//  and the points unwrapped from the middle of that run, so that a group
//  of points straddling the periodic face gets its short interval (upper
//  may then lie beyond the box; upper - lower < L, the period). found is
//  false when no bin is empty (the points go round the period)
struct PointsInterval
{
    double lower;
    double upper;
    bool found;
};

inline PointsInterval pointsInterval
(
    const Box& box,
    const std::vector<Eigen::Vector3d>& x,
    const int dir,
    const double resolution
)
{
    if (!box.periodic(dir))
    {
        double a = x[0][dir];
        double b = a;
        for (const Eigen::Vector3d& p : x)
        {
            a = std::min(a, p[dir]);
            b = std::max(b, p[dir]);
        }
        return {a, b, true};
    }

    // Occupied bins around the period
    const double L = box.length()[dir];
    const double lo = box.lower()[dir];
    const int nb = static_cast<int>
    (
        std::min(std::max(std::floor(L/resolution), 1.0), 4096.0)
    );
    std::vector<char> occupied(nb, 0);
    for (const Eigen::Vector3d& p : x)
    {
        double t = (p[dir] - lo)/L;
        t -= std::floor(t);
        occupied[std::min(static_cast<int>(t*nb), nb - 1)] = 1;
    }
    // The longest circular run of empty bins; it ends before 'start'
    int bestLength = 0, start = 0, run = 0;
    for (int k = 0; k < 2*nb; ++k)
    {
        run = occupied[k % nb] ? 0 : run + 1;
        if (run > bestLength && run <= nb)
        {
            bestLength = run;
            start = (k + 1) % nb;
        }
    }
    if (bestLength == 0 || bestLength >= nb)
    {
        return {lo, lo + L, false};
    }
    // Unwrapped from the middle of the gap, far from every point
    SearchWindow from;
    from.lower[dir] = lo + (start - 0.5*bestLength)*(L/nb);
    double a = from.unwrapped(box, x[0], dir);
    double b = a;
    for (const Eigen::Vector3d& p : x)
    {
        const double u = from.unwrapped(box, p, dir);
        a = std::min(a, u);
        b = std::max(b, u);
    }
    return {a, b, true};
}


//- pointsInterval of each direction
inline std::array<PointsInterval, 3> pointsIntervals
(
    const Box& box,
    const std::vector<Eigen::Vector3d>& x,
    const double resolution
)
{
    return
    {{
        pointsInterval(box, x, 0, resolution),
        pointsInterval(box, x, 1, resolution),
        pointsInterval(box, x, 2, resolution)
    }};
}


//- The window holding points whose intervals (pointsIntervals, on bins
//  about grow wide) are 'in', with 'grow' to spare on every side, active
//  only in the directions where it is shorter than the box: in a
//  non-periodic direction cut to the box, in a periodic one at most
//  L - grow long (see NeighbourSearch::setWindow). None: the whole box
inline SearchWindow windowAround
(
    const Box& box,
    const std::array<PointsInterval, 3>& in,
    const double grow
)
{
    SearchWindow w;
    if (!(grow > 0))
    {
        return w;
    }
    for (int dir = 0; dir < 3; ++dir)
    {
        const double L = box.length()[dir];
        const double lo = box.lower()[dir];
        // Round-off of the unwrapping: the window grows by it too
        const double eps = 1e-9*(L + std::abs(lo));
        if (!box.periodic(dir))
        {
            const double a = std::max(in[dir].lower - grow - eps, lo);
            const double b = std::min(in[dir].upper + grow + eps, lo + L);
            if (b - a > 0 && b - a < L)
            {
                w.active[dir] = true;
                w.lower[dir] = a;
                w.width[dir] = b - a;
            }
            continue;
        }
        if (!in[dir].found)
        {
            continue;
        }
        const double width = in[dir].upper - in[dir].lower + 2*(grow + eps);
        if (width <= L - grow)
        {
            w.active[dir] = true;
            w.lower[dir] = in[dir].lower - grow - eps;
            w.width[dir] = width;
        }
    }
    return w;
}


//- The window holding the points x with 'grow' to spare on every side
//  (the same from their intervals). None (the whole box) for no points
inline SearchWindow windowAround
(
    const Box& box,
    const std::vector<Eigen::Vector3d>& x,
    const double grow
)
{
    if (x.empty() || !(grow > 0))
    {
        return SearchWindow();
    }
    return windowAround(box, pointsIntervals(box, x, grow), grow);
}


//- Pair visitor adding the force of a pair on i to F[i] and its negative
//  to F[j]: Newton's third law by construction
template<class PairForce>
class PairForceSum
{
    PairForce force_;
    std::vector<Eigen::Vector3d>& F_;

public:

    PairForceSum(const PairForce& force, std::vector<Eigen::Vector3d>& F)
    :
        force_(force),
        F_(F)
    {}

    void operator()(const int i, const int j, const Eigen::Vector3d& rij)
    {
        const Eigen::Vector3d f = force_(i, j, rij);
        F_[i] += f;
        F_[j] -= f;
    }
};


//- Call visit(i, j, rij) once for every pair i < j closer than range,
//  rij = x_j - x_i by minimum image: the O(N^2) reference
template<class Visitor>
void forEachPairDirect
(
    const Box& box,
    const double range,
    const std::vector<Eigen::Vector3d>& x,
    Visitor visit
)
{
    const double range2 = range*range;
    const int n = static_cast<int>(x.size());
    for (int i = 0; i < n; ++i)
    {
        for (int j = i + 1; j < n; ++j)
        {
            const Eigen::Vector3d rij = box.separation(x[i], x[j]);
            if (rij.squaredNorm() < range2)
            {
                visit(i, j, rij);
            }
        }
    }
}


//- Add force(i, j, rij) to F[i] and its negative to F[j] for every pair
//  closer than range: the O(N^2) reference
template<class PairForce>
void accumulatePairForcesDirect
(
    const Box& box,
    const double range,
    const std::vector<Eigen::Vector3d>& x,
    const PairForce& force,
    std::vector<Eigen::Vector3d>& F
)
{
    forEachPairDirect(box, range, x, PairForceSum<PairForce>(force, F));
}


/*---------------------------------------------------------------------------*\
                        Class NeighbourSearch Declaration
\*---------------------------------------------------------------------------*/

class NeighbourSearch
{
    // Settings

        Box box_;
        double range_;
        double skin_;
        int refreshInterval_;

        //- The part of the box the builds bin over (setWindow)
        SearchWindow window_;


    // Cell list of the last build

        //- Number of cells per direction
        std::array<int, 3> nCells_;

        //- Do the cells wrap across the box's faces in each direction
        //  (periodic, no window)?
        std::array<bool, 3> wrap_;

        //- 1/width of the window's active directions
        Eigen::Vector3d invWidth_;

        //- Start of each cell's particles in cell order, size nCells + 1
        std::vector<int> cellStart_;

        //- Caller's index of each particle in cell order
        std::vector<int> order_;

        //- Scratch of a build, released after it (a copy of the
        //  positions and two ints per particle less between builds):
        //  positions in cell order; the counting sort's cell of each
        //  particle and next slot
        std::vector<Eigen::Vector3d> sorted_;
        std::vector<int> cellOf_;
        std::vector<int> next_;

        //- Which particles have their pairs listed (build(x, listed); by
        //  caller's index, kept for the rebuilds of update()), and the
        //  same in cell order (scratch of a build); empty: all
        std::vector<char> listed_;
        std::vector<char> sortedListed_;


    // Pair list of the last build, by row over the particles in cell order

        //- Start of particle a's partners in partners_, size N + 1
        std::vector<int> first_;

        //- Caller's index of each partner
        std::vector<int> partners_;


    // Rebuild bookkeeping

        std::vector<Eigen::Vector3d> x0_;
        int nBuilds_;
        int updatesSinceBuild_;


    // Private member functions

        //- Choose the cells for n particles
        void sizeCells(const int n)
        {
            // The extent binned in each direction: the window's or the
            // box's
            Eigen::Vector3d L = box_.length();
            for (int dir = 0; dir < 3; ++dir)
            {
                wrap_[dir] = box_.periodic(dir) && !window_.active[dir];
                if (window_.active[dir])
                {
                    L[dir] = window_.width[dir];
                    invWidth_[dir] = 1/L[dir];
                }
            }
            const double V = L.prod();
            const double h = std::max
            (
                range_ + skin_,
                std::cbrt(V/std::max(n, 1))
            );

            double total = 1;
            for (int dir = 0; dir < 3; ++dir)
            {
                const double fit = std::max(std::floor(L[dir]/h), 1.0);
                const double cells = std::min
                (
                    wrap_[dir] ? std::max(fit, 3.0) : fit,
                    double(INT_MAX)
                );
                nCells_[dir] = static_cast<int>(cells);
                total *= cells;
            }

            if (total >= INT_MAX)
            {
                std::ostringstream msg;
                msg << "NeighbourSearch: " << total << " cells for box "
                    << L.transpose() << " and cell size " << h
                    << " overflow int; shrink the box";
                throw std::invalid_argument(msg.str());
            }
        }

        //- Cell index of position x
        int cellIndex(const Eigen::Vector3d& x) const
        {
            const Eigen::Vector3d t = box_.local(x);

            int index = 0;
            int stride = 1;
            for (int dir = 0; dir < 3; ++dir)
            {
                const double s =
                    window_.active[dir]
                  ? (window_.unwrapped(box_, x, dir) - window_.lower[dir])
                   *invWidth_[dir]
                  : box_.periodic(dir) ? t[dir] - std::floor(t[dir]) : t[dir];
                const double n = nCells_[dir];
                index += stride*static_cast<int>
                (
                    std::min(std::max(s*n, 0.0), n - 1)
                );
                stride *= nCells_[dir];
            }
            return index;
        }

        //- The neighbours of a cell (of the 26 around it, wrapped across
        //  periodic faces, none beyond other faces) that come before it
        //  in cell order; returns their number
        int earlierNeighbours
        (
            const int cell,
            std::array<int, 26>& neighbours
        ) const
        {
            // Index term of the offsets -1, 0, 1 in each direction, -1
            // beyond a non-periodic face
            int term[3][3];
            int rest = cell;
            int stride = 1;
            for (int dir = 0; dir < 3; ++dir)
            {
                const int n = nCells_[dir];
                const int c = rest % n;
                rest /= n;
                for (int offset = -1; offset <= 1; ++offset)
                {
                    const int k = c + offset;
                    term[dir][offset + 1] =
                        (k >= 0 && k < n) || wrap_[dir]
                      ? stride*((k + n) % n)
                      : -1;
                }
                stride *= n;
            }

            int count = 0;
            for (const int tz : term[2])
            {
                for (const int ty : term[1])
                {
                    for (const int tx : term[0])
                    {
                        const int index = tx + ty + tz;
                        if (tx >= 0 && ty >= 0 && tz >= 0 && index < cell)
                        {
                            neighbours[count++] = index;
                        }
                    }
                }
            }
            return count;
        }

        //- Counting sort of the particles by cell
        void sortIntoCells(const std::vector<Eigen::Vector3d>& x)
        {
            const int n = static_cast<int>(x.size());
            cellOf_.resize(n);
            cellStart_.assign(nCells_[0]*nCells_[1]*nCells_[2] + 1, 0);
            for (int i = 0; i < n; ++i)
            {
                if (!x[i].allFinite())
                {
                    std::ostringstream msg;
                    msg << "NeighbourSearch: position of particle " << i
                        << " is not finite: " << x[i].transpose();
                    throw std::invalid_argument(msg.str());
                }
                cellOf_[i] = cellIndex(x[i]);
                ++cellStart_[cellOf_[i] + 1];
            }
            std::partial_sum
            (
                cellStart_.begin(), cellStart_.end(), cellStart_.begin()
            );

            next_.assign(cellStart_.begin(), cellStart_.end() - 1);
            order_.resize(n);
            sorted_.resize(n);
            for (int i = 0; i < n; ++i)
            {
                const int a = next_[cellOf_[i]]++;
                order_[a] = i;
                sorted_[a] = x[i];
            }
            sortedListed_.resize(listed_.size());
            for (std::size_t a = 0; a < listed_.size(); ++a)
            {
                sortedListed_[a] = listed_[order_[a]];
            }
        }

        //- List the particles b in [begin, end) closer than
        //  sqrt(listRange2) to particle a (indices in cell order); with
        //  onlyListed, only the b that are listed (a is not)
        template<bool onlyListed>
        void listPartners
        (
            const int a,
            const int begin,
            const int end,
            const double listRange2
        )
        {
            for (int b = begin; b < end; ++b)
            {
                if (onlyListed && !sortedListed_[b])
                {
                    continue;
                }
                const Eigen::Vector3d r =
                    box_.separation(sorted_[a], sorted_[b]);
                if (r.squaredNorm() < listRange2)
                {
                    partners_.push_back(order_[b]);
                }
            }
        }

        //- Particle a's row: its partners in its cell before it and in
        //  the earlier neighbouring cells
        template<bool onlyListed>
        void listRow
        (
            const int a,
            const int begin,
            const int nEarlier,
            const std::array<int, 26>& neighbours
        )
        {
            const double listRange2 = (range_ + skin_)*(range_ + skin_);
            listPartners<onlyListed>(a, begin, a, listRange2);
            for (int k = 0; k < nEarlier; ++k)
            {
                const int c = neighbours[k];
                listPartners<onlyListed>
                (
                    a, cellStart_[c], cellStart_[c + 1], listRange2
                );
            }
        }

        //- List the pairs closer than range + skin, cell by cell, each in
        //  the row of its later particle in cell order; with a listed
        //  mask only those with at least one listed particle
        void findPairs()
        {
            const int nCells = static_cast<int>(cellStart_.size()) - 1;

            first_.assign(1, 0);
            first_.reserve(sorted_.size() + 1);
            partners_.clear();
            std::array<int, 26> neighbours;
            for (int cell = 0; cell < nCells; ++cell)
            {
                const int begin = cellStart_[cell];
                const int end = cellStart_[cell + 1];
                if (begin == end)
                {
                    continue;
                }
                const int nEarlier = earlierNeighbours(cell, neighbours);

                for (int a = begin; a < end; ++a)
                {
                    if (sortedListed_.empty() || sortedListed_[a])
                    {
                        listRow<false>(a, begin, nEarlier, neighbours);
                    }
                    else
                    {
                        listRow<true>(a, begin, nEarlier, neighbours);
                    }
                    first_.push_back(static_cast<int>(partners_.size()));
                }
            }
        }

        //- Whether update() must rebuild for positions x
        bool needsBuild(const std::vector<Eigen::Vector3d>& x) const
        {
            if (nBuilds_ == 0 || x.size() != x0_.size())
            {
                return true;
            }
            if (refreshInterval_ > 0 && updatesSinceBuild_ >= refreshInterval_)
            {
                return true;
            }

            // The minimum image of a displacement is never longer than the
            // displacement: only one past the limit needs it
            const double limit2 = 0.25*skin_*skin_;
            for (std::size_t i = 0; i < x.size(); ++i)
            {
                if
                (
                    (x[i] - x0_[i]).squaredNorm() > limit2
                 && box_.separation(x0_[i], x[i]).squaredNorm() > limit2
                )
                {
                    return true;
                }
            }
            return false;
        }

        //- Throw unless a build was made for n particles
        void checkSize(const std::size_t n) const
        {
            if (nBuilds_ == 0 || n != x0_.size())
            {
                std::ostringstream msg;
                msg << "NeighbourSearch: data for " << n << " particles, "
                    << "the list was built for " << x0_.size() << " ("
                    << nBuilds_ << " builds); call build() or update() first";
                throw std::logic_error(msg.str());
            }
        }


        //- Build the cell and pair lists for positions x, with listed_
        void buildLists(const std::vector<Eigen::Vector3d>& x)
        {
            if (x.size() >= std::size_t(INT_MAX))
            {
                throw std::invalid_argument
                (
                    "NeighbourSearch: too many particles for int indices"
                );
            }
            // The last build's positions are not needed by this one: free
            // them first (the build's scratch takes their place)
            std::vector<Eigen::Vector3d>().swap(x0_);
            sizeCells(static_cast<int>(x.size()));
            sortIntoCells(x);
            findPairs();
            std::vector<Eigen::Vector3d>().swap(sorted_);
            std::vector<char>().swap(sortedListed_);
            std::vector<int>().swap(cellOf_);
            std::vector<int>().swap(next_);
            x0_ = x;
            updatesSinceBuild_ = 0;
            ++nBuilds_;
        }


public:

    // Constructor

        //- Search box, interaction range, skin (>= 0) and the optional
        //  fixed refresh interval in updates (0: none)
        NeighbourSearch
        (
            const Box& box,
            const double range,
            const double skin,
            const int refreshInterval = 0
        )
        :
            box_(box),
            range_(range),
            skin_(skin),
            refreshInterval_(refreshInterval),
            window_(),
            nCells_{{1, 1, 1}},
            wrap_{{false, false, false}},
            invWidth_(Eigen::Vector3d::Zero()),
            nBuilds_(0),
            updatesSinceBuild_(0)
        {
            if (!(range > 0) || !(skin >= 0) || refreshInterval < 0)
            {
                std::ostringstream msg;
                msg << "NeighbourSearch: need range > 0, skin >= 0 and "
                    << "refreshInterval >= 0, have range = " << range
                    << ", skin = " << skin
                    << ", refreshInterval = " << refreshInterval;
                throw std::invalid_argument(msg.str());
            }
            for (int dir = 0; dir < 3; ++dir)
            {
                const double L = box.length()[dir];
                if (box.periodic(dir) && L < 3*(range + skin))
                {
                    std::ostringstream msg;
                    msg << "NeighbourSearch: periodic direction " << dir
                        << " has box length " << L << " < 3 (range + skin)"
                        << " = " << 3*(range + skin) << "; enlarge the box,"
                        << " reduce the skin or make it non-periodic";
                    throw std::invalid_argument(msg.str());
                }
            }
        }


    // Member functions

        //- Bin the next builds over window w (default: the whole box),
        //  e.g. the part of the box one processor's particles and their
        //  partners fill in a decomposed run, which then has cells in
        //  O(N/P + halo), not O(N). A pair with a particle in the window's
        //  core (at least range + skin inside it in every active
        //  direction) is found, once; any other pair at most once, all
        //  with rij by minimum image. In an active direction the cells
        //  span [lower, lower + width) and do not wrap; positions beyond
        //  go to the edge cells; in a periodic one a position is first
        //  unwrapped into [lower, lower + L). There a core particle's
        //  partner closer than range + skin is its minimum image's
        //  unwrapped position, in the same or a neighbouring cell, as long
        //  as width <= L - (range + skin): a direction longer than that
        //  (or with width <= 0) falls back to the whole box
        void setWindow(const SearchWindow& w)
        {
            window_ = w;
            for (int dir = 0; dir < 3; ++dir)
            {
                const double L = box_.length()[dir];
                if
                (
                    !(w.width[dir] > 0)
                 || (box_.periodic(dir) && w.width[dir] > L - range_ - skin_)
                )
                {
                    window_.active[dir] = false;
                }
            }
        }

        //- Build the cell and pair lists for positions x
        void build(const std::vector<Eigen::Vector3d>& x)
        {
            std::vector<char>().swap(listed_);
            buildLists(x);
        }

        //- Build for positions x, listing only the pairs with at least
        //  one particle i of listed[i] != 0 (a processor's own particles
        //  among its halo's: the pairs of two halo particles are not its
        //  work); forEachPair then visits only those. The mask holds for
        //  the rebuilds of update() until the next build
        void build
        (
            const std::vector<Eigen::Vector3d>& x,
            const std::vector<char>& listed
        )
        {
            if (listed.size() != x.size())
            {
                std::ostringstream msg;
                msg << "NeighbourSearch: a listed mask of " << listed.size()
                    << " entries for " << x.size() << " particles";
                throw std::invalid_argument(msg.str());
            }
            listed_ = listed;
            buildLists(x);
        }

        //- Rebuild if needed for positions x (see Description); true if
        //  it rebuilt
        bool update(const std::vector<Eigen::Vector3d>& x)
        {
            ++updatesSinceBuild_;
            if (needsBuild(x))
            {
                if (listed_.size() != x.size())
                {
                    std::vector<char>().swap(listed_);
                }
                buildLists(x);
                return true;
            }
            return false;
        }

        //- Call visit(i, j, rij) once for every pair closer than range,
        //  rij = x_j - x_i by minimum image, from the pair list
        template<class Visitor>
        void forEachPair
        (
            const std::vector<Eigen::Vector3d>& x,
            Visitor visit
        ) const
        {
            checkSize(x.size());
            const double range2 = range_*range_;
            const int n = static_cast<int>(order_.size());
            for (int a = 0; a < n; ++a)
            {
                const int i = order_[a];
                const Eigen::Vector3d xi = x[i];
                for (int p = first_[a]; p < first_[a + 1]; ++p)
                {
                    const int j = partners_[p];
                    const Eigen::Vector3d rij = box_.separation(xi, x[j]);
                    if (rij.squaredNorm() < range2)
                    {
                        visit(i, j, rij);
                    }
                }
            }
        }

        //- Add force(i, j, rij) (the force on i) to F[i] and its negative
        //  to F[j] for every pair closer than range
        template<class PairForce>
        void accumulatePairForces
        (
            const std::vector<Eigen::Vector3d>& x,
            const PairForce& force,
            std::vector<Eigen::Vector3d>& F
        ) const
        {
            checkSize(F.size());
            forEachPair(x, PairForceSum<PairForce>(force, F));
        }

        //- Per-particle data in the cell order of the last build
        template<class T>
        std::vector<T> inCellOrder(const std::vector<T>& data) const
        {
            checkSize(data.size());
            std::vector<T> result;
            result.reserve(data.size());
            for (const int i : order_)
            {
                result.push_back(data[i]);
            }
            return result;
        }


    // Access

        const Box& box() const
        {
            return box_;
        }

        //- The positions given at the last build, by caller's index
        const std::vector<Eigen::Vector3d>& positionsAtBuild() const
        {
            return x0_;
        }

        double range() const
        {
            return range_;
        }

        double skin() const
        {
            return skin_;
        }

        //- Number of builds so far
        int nBuilds() const
        {
            return nBuilds_;
        }

        //- Number of listed pairs (closer than range + skin at the build)
        std::size_t nPairs() const
        {
            return partners_.size();
        }

        //- Number of cells per direction of the last build
        const std::array<int, 3>& nCells() const
        {
            return nCells_;
        }

        //- Number of cells of the last build
        long nBins() const
        {
            return long(nCells_[0])*nCells_[1]*nCells_[2];
        }

        //- The window of the next builds, its unusable directions
        //  inactive (setWindow)
        const SearchWindow& window() const
        {
            return window_;
        }
};

} // End namespace emp

#endif

// ************************************************************************* //
