/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Single-thread cost of the neighbour search and pair-force evaluation
    (neighbourSearch.H, pairForces.H) against the particle number N at a
    fixed volume fraction.

    Scene: N monodisperse spheres, R = 1 mm, in a fully periodic cube at
    volume fraction 0.15, placed by random sequential addition with an
    exclusion distance of 1.96 R (so that a few pairs touch, overlapping
    by up to 2 %), in random order. The pair force is the paper's Sec. 8
    setting (overlap contact K_p = 0.01, p_p = 2, friction K_f = 0.01,
    mu_s = 0.3, mu_d = 0.2, dt = 1e-4) plus a mass-based near-field force
    with a cut-off of 2 R (1 + 0.1): interaction range 2.2 R, skin 0.2 R.

    Columns, per particle:
        build     one build of the cell and pair lists
        eval      one evaluation: zero the forces, accumulate the pair
                  forces over the existing list (data in cell order)
        evalRnd   the same with the data in the random order of insertion
        check     update()'s displacement check when no rebuild is due
        pairs     listed pairs (closer than range + skin)
        inter     interacting pairs (closer than range)
        ratio     eval and build cost relative to N = 1e3
        bound     memory-traffic bound of eval: bytes touched per
                  evaluation over 37 GB/s (STREAM triad, one core)

    Every time is the mean of repeated calls over at least 0.5 s.

\*---------------------------------------------------------------------------*/

#include "neighbourSearch.H"
#include "pairForces.H"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace
{

typedef std::vector<Eigen::Vector3d> vectorList;

const double R = 1e-3;
const double volumeFraction = 0.15;
const double streamBandwidth = 37e9;


//- Particle data the pair force reads
struct Particles
{
    vectorList x;
    vectorList v;
    std::vector<double> R;
    std::vector<double> s;
};


//- Side of the cube holding n spheres at the volume fraction
double boxLength(const int n)
{
    return std::cbrt(n*4.0/3.0*M_PI*R*R*R/volumeFraction);
}


//- Random sequential addition of n centres at least dMin apart in a
//  periodic cube of side L, on a grid of cells of diagonal dMin that each
//  hold at most one centre
vectorList randomSequentialAddition
(
    const int n,
    const double L,
    const double dMin,
    std::mt19937& gen
)
{
    const int nc = static_cast<int>(L/(dMin/std::sqrt(3.0)));
    const double h = L/nc;
    const int reach = static_cast<int>(std::ceil(dMin/h));
    std::vector<int> grid(std::size_t(nc)*nc*nc, -1);
    std::uniform_real_distribution<double> u(0, L);
    const emp::Box box({0, 0, 0}, {L, L, L}, {{true, true, true}});

    vectorList x;
    while (static_cast<int>(x.size()) < n)
    {
        const Eigen::Vector3d trial(u(gen), u(gen), u(gen));
        const int c[3] =
        {
            std::min(int(trial[0]/h), nc - 1),
            std::min(int(trial[1]/h), nc - 1),
            std::min(int(trial[2]/h), nc - 1)
        };

        bool free = true;
        for (int i = -reach; i <= reach && free; ++i)
        {
            for (int j = -reach; j <= reach && free; ++j)
            {
                for (int k = -reach; k <= reach && free; ++k)
                {
                    const int cell = grid
                    [
                        ((c[0] + i + nc) % nc)
                      + nc*(((c[1] + j + nc) % nc) + nc*((c[2] + k + nc) % nc))
                    ];
                    free = cell < 0
                        || box.separation(x[cell], trial).norm() >= dMin;
                }
            }
        }

        if (free)
        {
            grid[c[0] + nc*(c[1] + nc*c[2])] = static_cast<int>(x.size());
            x.push_back(trial);
        }
    }
    return x;
}


//- The scene of n particles
Particles scene(const int n)
{
    std::mt19937 gen(n);
    std::normal_distribution<double> u(0, 0.01);
    const emp::NearFieldBasis mass = emp::NearFieldBasis::mass;
    const double m = 5000*4.0/3.0*M_PI*R*R*R;

    Particles p;
    p.x = randomSequentialAddition(n, boxLength(n), 1.96*R, gen);
    for (int i = 0; i < n; ++i)
    {
        p.v.push_back(Eigen::Vector3d(u(gen), u(gen), u(gen)));
        p.R.push_back(R);
        p.s.push_back(emp::nearFieldStrength(mass, R, m, 0, 1));
    }
    return p;
}


//- Contact, friction (paper Sec. 8) and near-field to 2.2 R
emp::PairForceCoeffs coeffs()
{
    emp::PairForceCoeffs c;
    c.contactModel = emp::ContactModel::overlap;
    c.overlap = {0.01, 2};
    c.hertz = {0};
    c.withFriction = true;
    c.friction = {0.01, 0.3, 0.2, 1e-4};
    c.withNearField = true;
    c.nearField = {1e-6, 2, 1e-6*std::pow(2.1*R, 2), 4, 2.2*R};
    return c;
}


//- Mean seconds per call of f, over repeated calls of at least 0.5 s
template<class Function>
double secondsPerCall(const Function& f)
{
    typedef std::chrono::steady_clock clock;
    f();
    int calls = 0;
    const clock::time_point start = clock::now();
    double elapsed = 0;
    while (elapsed < 0.5)
    {
        f();
        ++calls;
        elapsed = std::chrono::duration<double>(clock::now() - start).count();
    }
    return elapsed/calls;
}


//- Per-particle costs [us] and counts of one N
struct Result
{
    int n;
    double build, eval, evalRandom, check, pairs, interacting, bound;
};


//- Seconds per evaluation of the pair forces of p over search's list
double evaluationTime
(
    const emp::NeighbourSearch& search,
    const Particles& p,
    const emp::PairForceCoeffs& c
)
{
    vectorList F(p.x.size());
    const auto force = [&](const int i, const int j, const Eigen::Vector3d& r)
    {
        return emp::pairForce(r, p.v[j] - p.v[i], p.R[i], p.R[j],
            p.s[i]*p.s[j], c);
    };

    return secondsPerCall
    (
        [&]()
        {
            std::fill(F.begin(), F.end(), Eigen::Vector3d::Zero());
            search.accumulatePairForces(p.x, force, F);
        }
    );
}


Result measure(const int n)
{
    const emp::PairForceCoeffs c = coeffs();
    const double L = boxLength(n);
    const emp::Box box({0, 0, 0}, {L, L, L}, {{true, true, true}});
    emp::NeighbourSearch search(box, emp::interactionRange(R, c), 0.2*R);

    Particles p = scene(n);
    search.build(p.x);
    const double evalRandom = evaluationTime(search, p, c);

    p.x = search.inCellOrder(p.x);
    p.v = search.inCellOrder(p.v);
    p.R = search.inCellOrder(p.R);
    p.s = search.inCellOrder(p.s);

    Result r;
    r.n = n;
    r.build = secondsPerCall([&]() { search.build(p.x); });
    r.eval = evaluationTime(search, p, c);
    r.evalRandom = evalRandom;
    r.check = secondsPerCall([&]() { search.update(p.x); });

    long interacting = 0;
    search.forEachPair
    (
        p.x, [&](int, int, const Eigen::Vector3d&) { ++interacting; }
    );
    r.pairs = double(search.nPairs())/n;
    r.interacting = double(interacting)/n;

    // x, v, R, s read; F zeroed, then read and written; order and row
    // start of each particle, one partner index per listed pair
    const double bytes = n*(24 + 24 + 8 + 8 + 24 + 48 + 4 + 4)
        + 4.0*search.nPairs();
    r.bound = bytes/streamBandwidth;

    for (double* t : {&r.build, &r.eval, &r.evalRandom, &r.check, &r.bound})
    {
        *t *= 1e6/n;
    }
    return r;
}

} // End anonymous namespace


int main()
{
    std::printf
    (
        "Neighbour search + pair forces, one thread, volume fraction %.2f,"
        " range 2.2 R, skin 0.2 R\n"
        "times in us per particle; ratio = cost / cost at N = 1e3\n\n",
        volumeFraction
    );
    std::printf
    (
        "%8s %5s %8s %8s %8s %8s %6s %6s %10s %11s %8s\n",
        "N", "phi", "build", "eval", "evalRnd", "check", "pairs", "inter",
        "ratioEval", "ratioBuild", "bound"
    );

    Result base = {0, 0, 0, 0, 0, 0, 0, 0};
    for (const int n : {1000, 10000, 100000, 1000000})
    {
        const Result r = measure(n);
        if (n == 1000)
        {
            base = r;
        }
        std::printf
        (
            "%8d %5.2f %8.4f %8.4f %8.4f %8.4f %6.3f %6.3f %10.2f %11.2f"
            " %8.4f\n",
            r.n, volumeFraction, r.build, r.eval, r.evalRandom, r.check,
            r.pairs, r.interacting, r.eval/base.eval, r.build/base.build,
            r.bound
        );
        std::fflush(stdout);
    }
    return 0;
}

// ************************************************************************* //
