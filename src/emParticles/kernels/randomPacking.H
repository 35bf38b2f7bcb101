/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    N non-overlapping spheres placed at random in an axis-aligned box by
    random sequential addition (RSA): each particle in turn is tried at
    uniformly random points until one keeps a surface gap of at least
    minGap to every particle already placed, and is never moved again.

    Radii. N radii are drawn first (constant; uniform in [Rmin, Rmax]; or
    normal(mean, sd) truncated to [Rmin, Rmax] by rejection), then placed
    largest first: the large ones find room while the box is empty.

    Box. In a non-periodic direction a centre keeps at least R from both
    faces (the sphere lies inside); in a periodic one it lies anywhere in
    [lower, upper) and the gap test uses the minimum image (Box of
    neighbourSearch.H). A periodic length must be at least 2 (2 Rmax +
    minGap), so that one image at most is within contact range. minGap
    applies between particles only, not to the faces.

    Region. An optional predicate accept(x) rejects trial centres, e.g.
    those outside a mesh. Volume fractions refer to regionVolume (default:
    the box volume); give the volume of the region accept() keeps.

    Cost. Placed particles sit in a cell list of cell size >= 2 Rmax +
    minGap (larger when dilute: about one cell per particle at most), so a
    trial tests the particles of 27 cells: O(1), O(N) for the packing
    while far from jamming.

    Failure. After maxAttempts consecutive failed trials for one particle,
    std::runtime_error names the particles placed of those requested, the
    volume fractions requested and reached, and the RSA jamming limit:
    equal spheres saturate at phi_s = 0.3841 (Zhang and Torquato), less
    with walls, a gap or a trimmed region. Bad arguments throw
    std::invalid_argument.

    Reproducibility. std::mt19937_64's output is fixed by the C++ standard;
    uniforms are its top 53 bits times 2^-53 (uniform01), not
    std::uniform_real_distribution, whose output is implementation-defined.
    The normal distribution uses Marsaglia's polar method (sqrt and log).
    The same seed gives the same packing with any conforming compiler and
    a correctly rounded std::log (glibc's).

Usage
    \verbatim
    const emp::Box box(lower, upper, {true, false, false});
    emp::PackingControls controls(seed);
    controls.minGap = 1e-5;
    const emp::Packing p = emp::randomPacking
    (
        box, 1000, emp::RadiusDistribution::uniform(1e-3, 2e-3), controls,
        [&](const Eigen::Vector3d& x) { return insideMesh(x); }
    );
    // p.x[i], p.R[i] (largest radius first), p.volumeFraction
    \endverbatim

Reference
    G. Zhang, S. Torquato, Precise algorithm to generate random sequential
    addition of hard hyperspheres at saturation, Phys. Rev. E 88 (2013)
    053312: phi_s = 0.384130 in three dimensions.

\*---------------------------------------------------------------------------*/

#ifndef emp_randomPacking_H
#define emp_randomPacking_H

#include "neighbourSearch.H"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace emp
{

//- Saturation volume fraction of RSA of equal spheres (Zhang, Torquato)
constexpr double rsaJammingLimit = 0.3841;

//- Least probability of [Rmin, Rmax] under a truncated normal's parent
//  (its rejection sampler needs 1/p draws per radius)
constexpr double minNormalMass = 1e-3;

//- Default consecutive failed trials for one particle before giving up
constexpr long defaultMaxPackingAttempts = 100000;


//- Uniform double in [0, 1): the top 53 bits of one draw times 2^-53
inline double uniform01(std::mt19937_64& gen)
{
    return static_cast<double>(gen() >> 11)*(1.0/9007199254740992.0);
}


//- Standard normal variate, Marsaglia's polar method (one of the pair)
inline double standardNormal(std::mt19937_64& gen)
{
    for (;;)
    {
        const double u = 2*uniform01(gen) - 1;
        const double v = 2*uniform01(gen) - 1;
        const double s = u*u + v*v;
        if (s > 0 && s < 1)
        {
            return u*std::sqrt(-2*std::log(s)/s);
        }
    }
}


/*---------------------------------------------------------------------------*\
                     Class RadiusDistribution Declaration
\*---------------------------------------------------------------------------*/

//- Particle radii: constant, uniform in [Rmin, Rmax], or normal(mean, sd)
//  truncated to [Rmin, Rmax]
class RadiusDistribution
{
public:

    enum class Type { constant, uniform, normal };

private:

    Type type_;
    double Rmin_;
    double Rmax_;
    double mean_;
    double sd_;

    RadiusDistribution
    (
        const Type type,
        const double Rmin,
        const double Rmax,
        const double mean,
        const double sd
    )
    :
        type_(type),
        Rmin_(Rmin),
        Rmax_(Rmax),
        mean_(mean),
        sd_(sd)
    {
        if (!(Rmin > 0 && Rmin <= Rmax && std::isfinite(Rmax)))
        {
            std::ostringstream msg;
            msg << "RadiusDistribution: need 0 < Rmin <= Rmax < inf, have "
                << "Rmin = " << Rmin << ", Rmax = " << Rmax;
            throw std::invalid_argument(msg.str());
        }
        if (type == Type::normal)
        {
            checkNormal();
        }
    }

    //- Standard normal density and upper tail
    static double phi(const double z)
    {
        return std::exp(-0.5*z*z)/std::sqrt(2*M_PI);
    }

    static double upperTail(const double z)
    {
        return 0.5*std::erfc(z/std::sqrt(2.0));
    }

    //- Standardized bounds of the truncated normal
    double a() const
    {
        return (Rmin_ - mean_)/sd_;
    }

    double b() const
    {
        return (Rmax_ - mean_)/sd_;
    }

    void checkNormal() const
    {
        if (!(sd_ > 0 && std::isfinite(sd_) && std::isfinite(mean_)))
        {
            std::ostringstream msg;
            msg << "RadiusDistribution: normal needs a finite mean and "
                << "0 < sd < inf, have mean = " << mean_ << ", sd = " << sd_;
            throw std::invalid_argument(msg.str());
        }
        if (!(normalMass() >= minNormalMass))
        {
            std::ostringstream msg;
            msg << "RadiusDistribution: [Rmin, Rmax] = [" << Rmin_ << ", "
                << Rmax_ << "] holds a fraction " << normalMass()
                << " < " << minNormalMass << " of normal(mean = " << mean_
                << ", sd = " << sd_ << "); move the mean into the range or "
                << "widen it";
            throw std::invalid_argument(msg.str());
        }
    }

public:

    // Constructors

        static RadiusDistribution constant(const double R)
        {
            return RadiusDistribution(Type::constant, R, R, R, 0);
        }

        static RadiusDistribution uniform(const double Rmin, const double Rmax)
        {
            return RadiusDistribution
            (
                Type::uniform, Rmin, Rmax, 0.5*(Rmin + Rmax), 0
            );
        }

        static RadiusDistribution normal
        (
            const double mean,
            const double sd,
            const double Rmin,
            const double Rmax
        )
        {
            return RadiusDistribution(Type::normal, Rmin, Rmax, mean, sd);
        }


    // Member functions

        //- One radius
        double sample(std::mt19937_64& gen) const
        {
            if (type_ == Type::uniform)
            {
                return Rmin_ + (Rmax_ - Rmin_)*uniform01(gen);
            }
            if (type_ == Type::normal)
            {
                for (;;)
                {
                    const double R = mean_ + sd_*standardNormal(gen);
                    if (R >= Rmin_ && R <= Rmax_)
                    {
                        return R;
                    }
                }
            }
            return Rmin_;
        }

        //- Probability of [Rmin, Rmax] under the untruncated normal
        double normalMass() const
        {
            // Subtract the smaller tails: no cancellation far out
            return a() > 0
                ? upperTail(a()) - upperTail(b())
                : upperTail(-b()) - upperTail(-a());
        }

        //- Expected radius; truncated normal: mean + sd (phi(a) - phi(b))/P
        double mean() const
        {
            if (type_ == Type::normal)
            {
                return mean_ + sd_*(phi(a()) - phi(b()))/normalMass();
            }
            return mean_;
        }


    // Access

        Type type() const
        {
            return type_;
        }

        double Rmin() const
        {
            return Rmin_;
        }

        double Rmax() const
        {
            return Rmax_;
        }

        //- Mean and sd of the untruncated normal
        double normalMean() const
        {
            return mean_;
        }

        double normalSd() const
        {
            return sd_;
        }

        bool monodisperse() const
        {
            return Rmin_ == Rmax_;
        }
};


//- Settings of randomPacking()
struct PackingControls
{
    //- Seed of std::mt19937_64
    std::uint64_t seed;

    //- Least surface gap between two particles, >= 0
    double minGap;

    //- Consecutive failed trials for one particle before giving up, >= 1
    long maxAttempts;

    //- Volume the fractions refer to; 0: the box volume
    double regionVolume;

    explicit PackingControls(const std::uint64_t seed)
    :
        seed(seed),
        minGap(0),
        maxAttempts(defaultMaxPackingAttempts),
        regionVolume(0)
    {}
};


//- Result of randomPacking(): centres and radii, largest radius first
struct Packing
{
    std::vector<Eigen::Vector3d> x;
    std::vector<double> R;

    //- Volume fractions of the drawn radii and of the packing: equal on
    //  success
    double requestedFraction;
    double volumeFraction;

    //- Trial points drawn in all
    long attempts;
};


/*---------------------------------------------------------------------------*\
                        Class PackingCells Declaration
\*---------------------------------------------------------------------------*/

//- Cell list of the particles placed so far, growing one at a time
class PackingCells
{
    const Box& box_;
    std::array<int, 3> nCells_;

    //- First particle of each cell, -1 if empty
    std::vector<int> head_;

    //- Next particle in the same cell, -1 at the end
    std::vector<int> next_;

    int coordinate(const Eigen::Vector3d& t, const int dir) const
    {
        const double s =
            box_.periodic(dir) ? t[dir] - std::floor(t[dir]) : t[dir];
        const double n = nCells_[dir];
        return static_cast<int>(std::min(std::max(s*n, 0.0), n - 1));
    }

    //- The distinct cell coordinates within one of c in direction dir
    std::vector<int> around(const int c, const int dir) const
    {
        const int n = nCells_[dir];
        std::vector<int> cs;
        for (int k = c - 1; k <= c + 1; ++k)
        {
            const int kk = box_.periodic(dir) ? (k + n) % n : k;
            if (kk >= 0 && kk < n && std::find(cs.begin(), cs.end(), kk)
                == cs.end())
            {
                cs.push_back(kk);
            }
        }
        return cs;
    }

public:

    //- Cells of size >= range for up to n particles in box
    PackingCells(const Box& box, const double range, const int n)
    :
        box_(box)
    {
        const Eigen::Vector3d& L = box.length();
        double h = std::max(range, std::cbrt(L.prod()/n));
        for (;;)
        {
            double total = 1;
            for (int dir = 0; dir < 3; ++dir)
            {
                nCells_[dir] = static_cast<int>
                (
                    std::max(std::min(std::floor(L[dir]/h), 1e9), 1.0)
                );
                total *= nCells_[dir];
            }
            if (total <= 2.0*n + 1)
            {
                break;
            }
            h *= 1.5;
        }
        head_.assign(nCells_[0]*nCells_[1]*nCells_[2], -1);
    }

    //- Add particle i (the next index) at x
    void insert(const int i, const Eigen::Vector3d& x)
    {
        const Eigen::Vector3d t = box_.local(x);
        const int cell = coordinate(t, 0)
            + nCells_[0]*(coordinate(t, 1) + nCells_[1]*coordinate(t, 2));
        next_.push_back(head_[cell]);
        head_[cell] = i;
    }

    //- Remove the particle inserted last, which was inserted at x
    void removeLast(const Eigen::Vector3d& x)
    {
        const Eigen::Vector3d t = box_.local(x);
        const int cell = coordinate(t, 0)
            + nCells_[0]*(coordinate(t, 1) + nCells_[1]*coordinate(t, 2));
        head_[cell] = next_.back();
        next_.pop_back();
    }

    //- Whether test(j) holds for a particle j in the 27 cells around x
    //  (all particles within range of x are among them)
    template<class Test>
    bool any(const Eigen::Vector3d& x, Test test) const
    {
        const Eigen::Vector3d t = box_.local(x);
        const std::vector<int> cx = around(coordinate(t, 0), 0);
        const std::vector<int> cy = around(coordinate(t, 1), 1);
        const std::vector<int> cz = around(coordinate(t, 2), 2);
        for (const int k : cz)
        {
            for (const int j : cy)
            {
                for (const int i : cx)
                {
                    const int cell = i + nCells_[0]*(j + nCells_[1]*k);
                    for (int p = head_[cell]; p >= 0; p = next_[p])
                    {
                        if (test(p))
                        {
                            return true;
                        }
                    }
                }
            }
        }
        return false;
    }

    const std::array<int, 3>& nCells() const
    {
        return nCells_;
    }
};


//- Sum of 4/3 pi R^3
inline double sphereVolume(const std::vector<double>& R)
{
    double V = 0;
    for (const double r : R)
    {
        V += 4.0/3.0*M_PI*r*r*r;
    }
    return V;
}


//- Throw std::invalid_argument unless n particles of radius up to Rmax
//  fit the box one by one, with valid controls
inline void checkPackingInput
(
    const Box& box,
    const int n,
    const double Rmax,
    const PackingControls& controls
)
{
    std::ostringstream msg;
    if (n < 1)
    {
        msg << "randomPacking: need n >= 1 particles, have " << n;
    }
    else if (!(controls.minGap >= 0 && std::isfinite(controls.minGap)))
    {
        msg << "randomPacking: need 0 <= minGap < inf, have "
            << controls.minGap;
    }
    else if (controls.maxAttempts < 1)
    {
        msg << "randomPacking: need maxAttempts >= 1, have "
            << controls.maxAttempts;
    }
    else if (!(controls.regionVolume >= 0))
    {
        msg << "randomPacking: need regionVolume >= 0 (0: the box volume), "
            << "have " << controls.regionVolume;
    }
    for (int dir = 0; dir < 3 && msg.str().empty(); ++dir)
    {
        const double L = box.length()[dir];
        const double need =
            box.periodic(dir) ? 2*(2*Rmax + controls.minGap) : 2*Rmax;
        if (L < need)
        {
            msg << "randomPacking: box length " << L << " in direction "
                << dir << " < " << need << (box.periodic(dir)
                ? " = 2 (2 Rmax + minGap), needed when periodic"
                : " = 2 Rmax, needed to fit the largest particle");
        }
    }
    if (!msg.str().empty())
    {
        throw std::invalid_argument(msg.str());
    }
}


//- Uniform trial centre for radius R: at least R from non-periodic faces
inline Eigen::Vector3d trialCentre
(
    const Box& box,
    const double R,
    std::mt19937_64& gen
)
{
    Eigen::Vector3d x;
    for (int dir = 0; dir < 3; ++dir)
    {
        const double L = box.length()[dir];
        const double u = uniform01(gen);
        x[dir] = box.periodic(dir)
            ? box.lower()[dir] + u*L
            : box.lower()[dir] + R + u*(L - 2*R);
    }
    return x;
}


//- The message of a packing that stopped at particle p.x.size()
inline std::string packingFailure
(
    const Packing& p,
    const int n,
    const double R,
    const long maxAttempts,
    const long nRejected
)
{
    std::ostringstream msg;
    msg << "randomPacking: placed " << p.x.size() << " of " << n
        << " requested particles: " << maxAttempts << " consecutive trials"
        << " for particle " << p.x.size() + 1 << " (radius " << R
        << ") failed (" << maxAttempts - nRejected << " too close to a "
        << "placed particle, " << nRejected << " rejected by accept). "
        << "Volume fraction requested " << p.requestedFraction
        << ", reached " << p.volumeFraction << "; random sequential "
        << "addition of equal spheres jams near " << rsaJammingLimit
        << " (less with walls, a minimum gap or a trimmed region). "
        << "Request fewer or smaller particles, a larger region or more "
        << "attempts.";
    return msg.str();
}


//- Up to maxAttempts trials to add a particle of radius R to p: true if
//  placed; nRejected counts the trials accept() refused
template<class Accept>
bool addParticle
(
    const Box& box,
    const double R,
    const PackingControls& controls,
    Accept& accept,
    std::mt19937_64& gen,
    PackingCells& cells,
    Packing& p,
    long& nRejected
)
{
    nRejected = 0;
    for (long attempt = 1; attempt <= controls.maxAttempts; ++attempt)
    {
        const Eigen::Vector3d x = trialCentre(box, R, gen);
        const bool tooClose = cells.any
        (
            x,
            [&](const int j)
            {
                const double d = R + p.R[j] + controls.minGap;
                return box.separation(x, p.x[j]).squaredNorm() < d*d;
            }
        );
        if (!tooClose && accept(x))
        {
            cells.insert(static_cast<int>(p.x.size()), x);
            p.x.push_back(x);
            p.R.push_back(R);
            p.attempts += attempt;
            return true;
        }
        nRejected += !tooClose;
    }
    p.attempts += controls.maxAttempts;
    return false;
}


//- The start of a packing of n particles: the input checked, the radii
//  drawn from gen (largest first), the region volume V, an empty packing
inline Packing startPacking
(
    const Box& box,
    const int n,
    const RadiusDistribution& radius,
    const PackingControls& controls,
    std::mt19937_64& gen,
    std::vector<double>& radii,
    double& V
)
{
    checkPackingInput(box, n, radius.Rmax(), controls);

    radii.resize(n);
    for (double& R : radii)
    {
        R = radius.sample(gen);
    }
    std::sort(radii.begin(), radii.end(), std::greater<double>());

    V = controls.regionVolume > 0 ? controls.regionVolume : box.length().prod();

    Packing p;
    p.requestedFraction = sphereVolume(radii)/V;
    p.volumeFraction = 0;
    p.attempts = 0;
    p.x.reserve(n);
    p.R.reserve(n);
    return p;
}


//- Place n particles of radii drawn from radius in box, centres kept by
//  accept(x) (see Description)
template<class Accept>
Packing randomPacking
(
    const Box& box,
    const int n,
    const RadiusDistribution& radius,
    const PackingControls& controls,
    Accept accept
)
{
    std::mt19937_64 gen(controls.seed);
    std::vector<double> radii;
    double V;
    Packing p = startPacking(box, n, radius, controls, gen, radii, V);

    PackingCells cells(box, 2*radii[0] + controls.minGap, n);
    for (const double R : radii)
    {
        long nRejected = 0;
        const bool placed =
            addParticle(box, R, controls, accept, gen, cells, p, nRejected);
        if (!placed)
        {
            p.volumeFraction = sphereVolume(p.R)/V;
            throw std::runtime_error
            (
                packingFailure(p, n, R, controls.maxAttempts, nRejected)
            );
        }
    }
    p.volumeFraction = sphereVolume(p.R)/V;
    return p;
}


//- randomPacking with the centres kept decided a batch at a time:
//  keptAll(xs) returns for each trial centre of xs whether it is kept. In
//  parallel it is a collective call (does any processor's mesh hold the
//  centre?), and every processor runs this function alike, calling it with
//  the same centres. A batch places up to batchSize particles as if every
//  trial free of overlaps were kept; the first centre keptAll refuses is
//  undone with every particle after it, and the sequence resumes from the
//  random state after that trial. The packing (centres, radii, attempts,
//  the failure message) equals randomPacking's with accept(x) =
//  keptAll({x})[0], to the bit.
template<class KeptAll>
Packing randomPackingInBatches
(
    const Box& box,
    const int n,
    const RadiusDistribution& radius,
    const PackingControls& controls,
    KeptAll keptAll,
    const std::size_t batchSize = 1024
)
{
    std::mt19937_64 gen(controls.seed);
    std::vector<double> radii;
    double V;
    Packing p = startPacking(box, n, radius, controls, gen, radii, V);
    PackingCells cells(box, 2*radii[0] + controls.minGap, n);

    // Where a trial of the batch left the sequence: the random state after
    // it, its attempt number, the refusals of its particle before it and
    // the packing's attempts before its particle
    struct trial
    {
        std::mt19937_64 gen;
        long attempt;
        long nRejected;
        long attemptsBefore;
    };
    std::vector<trial> trials;
    std::vector<Eigen::Vector3d> xs;
    trials.reserve(batchSize);
    xs.reserve(batchSize);

    std::size_t k = 0;          // the particle being placed
    long firstAttempt = 1;      // its next attempt
    long nRejected = 0;         // its trials refused so far
    while (k < radii.size() || !xs.empty())
    {
        bool exhausted = false;
        while (k < radii.size() && xs.size() < batchSize)
        {
            const double R = radii[k];
            bool placed = false;
            for
            (
                long attempt = firstAttempt;
                attempt <= controls.maxAttempts && !placed;
                ++attempt
            )
            {
                const Eigen::Vector3d x = trialCentre(box, R, gen);
                const bool tooClose = cells.any
                (
                    x,
                    [&](const int j)
                    {
                        const double d = R + p.R[j] + controls.minGap;
                        return box.separation(x, p.x[j]).squaredNorm() < d*d;
                    }
                );
                if (!tooClose)
                {
                    trials.push_back({gen, attempt, nRejected, p.attempts});
                    xs.push_back(x);
                    cells.insert(static_cast<int>(p.x.size()), x);
                    p.x.push_back(x);
                    p.R.push_back(R);
                    p.attempts += attempt;
                    placed = true;
                }
            }
            if (!placed)
            {
                exhausted = true;
                break;
            }
            ++k;
            firstAttempt = 1;
            nRejected = 0;
        }

        const std::vector<bool> kept =
            xs.empty() ? std::vector<bool>() : keptAll(xs);
        const std::size_t j =
            std::find(kept.begin(), kept.end(), false) - kept.begin();
        if (j == xs.size())
        {
            xs.clear();
            trials.clear();
            if (exhausted)
            {
                // as randomPacking: the particle's maxAttempts trials
                p.attempts += controls.maxAttempts;
                p.volumeFraction = sphereVolume(p.R)/V;
                throw std::runtime_error
                (
                    packingFailure
                    (
                        p, n, radii[k], controls.maxAttempts, nRejected
                    )
                );
            }
            continue;
        }

        // Centre j refused: it and the particles after it are undone
        const std::size_t first = p.x.size() - xs.size();
        while (p.x.size() > first + j)
        {
            cells.removeLast(p.x.back());
            p.x.pop_back();
            p.R.pop_back();
        }
        k = first + j;
        gen = trials[j].gen;
        firstAttempt = trials[j].attempt + 1;
        nRejected = trials[j].nRejected + 1;
        p.attempts = trials[j].attemptsBefore;
        xs.clear();
        trials.clear();
    }
    p.volumeFraction = sphereVolume(p.R)/V;
    return p;
}


//- Place n particles of radii drawn from radius in box (no predicate)
inline Packing randomPacking
(
    const Box& box,
    const int n,
    const RadiusDistribution& radius,
    const PackingControls& controls
)
{
    return randomPacking
    (
        box, n, radius, controls, [](const Eigen::Vector3d&) { return true; }
    );
}

} // End namespace emp

#endif

// ************************************************************************* //
