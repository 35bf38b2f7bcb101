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

    Columns, times in us per particle:
        build     one build of the cell and pair lists
        eval      one evaluation: zero the forces, accumulate the pair
                  forces over the existing list (data in cell order)
        evalRnd   the same with the data in the random order of insertion
        check     update()'s displacement check when no rebuild is due
        steps     steps per rebuild in the run below (the fastest particle
                  moving skin/2)
        step      what a time step pays, measured over runs to the third
                  rebuild: the particles drift by v dt, dt = 1e-4 s (the
                  integration's memory traffic, ~0.002 us), then update()
                  and one evaluation; about eval + check + build/steps
        pairs     listed pairs (closer than range + skin)
        inter     interacting pairs (closer than range)
        ratio     eval, build and step cost relative to N = 1e3
        bound     memory-traffic bound of eval: the bytes one evaluation
                  touches (x, v, R, s read, F zeroed, read and written,
                  the list read: ~146 B a particle) over the bandwidth of
                  a triad (STREAM convention) measured on one core first

    The bound is near 0.004 us (146 B at ~35 GB/s), not the 0.05 us once
    estimated: the evaluation is bounded by its arithmetic, not by memory
    traffic (at N = 1e3, in cache, two thirds of it is the pair force,
    40 % the two std::pow calls of the near-field force). Its growth with
    N is memory latency: with each pair listed in the row of its later
    particle (see neighbourSearch.H) it grows by 1.4-1.8 from N = 1e3 to
    1e6; listed in the row of the earlier particle, by 2.3-3.

    Cloud mode, for the scale benchmark (benchmarks/scale/run): the cost of
    the same work on a given cloud, to compare the solver's pair phase with

        neighbourSearchBenchmark -positions FILE -radius R -skin S
            -box "x0 y0 z0 x1 y1 z1" [-Kp 0.01] [-pp 2]
            [-nearField "a1 beta1 a2 beta2 cutoff"]

    FILE: one "position (x y z)" per particle (emPlaceParticles' output
    includeFile), all of radius R, in a box periodic in every direction,
    the overlap contact law alone (range 2 R, skin S), or with -nearField
    also the near-field force of those coefficients (range: the larger of
    2 R and the cutoff; the scale benchmark's pairs scene). With -repeat K it
    only builds the list and runs K checks and evaluations, untimed, for
    an instruction count (valgrind --tool=callgrind: the difference of two
    K). Otherwise it prints one line of
    N, build, eval (data in cell order), evalGiven (data in the file's
    order), check and the listed and interacting pairs per particle, the
    times in us per particle as above.

    Times are processor time (std::clock: the time this one thread ran)
    and means over many calls, or over whole runs: each is the least of 5
    means over batches of at least 0.1 s (of 2 or more runs for step).
    Other programs on the machine only add time, by competing for the
    core, its caches and the memory; expect 10-30 % variation even so.

\*---------------------------------------------------------------------------*/

#include "neighbourSearch.H"
#include "pairForces.H"
#include "cpuTiming.H"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <random>
#include <vector>

namespace
{

typedef std::vector<Eigen::Vector3d> vectorList;

const double R = 1e-3;
const double volumeFraction = 0.15;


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


//- Bytes per second of the triad a = b + 3 c over arrays of 64 MB each
//  (beyond the caches), counting 24 B an element as STREAM does: the
//  best of 10 passes after one to touch the pages
double triadBandwidth()
{
    const std::size_t n = std::size_t(1) << 23;
    std::vector<double> a(n, 0), b(n, 1), c(n, 2);

    double best = 0;
    for (int pass = 0; pass < 11; ++pass)
    {
        const double start = cpuSeconds();
        for (std::size_t k = 0; k < n; ++k)
        {
            a[k] = b[k] + 3*c[k];
        }
        const double seconds = cpuSeconds() - start;
        if (pass > 0)
        {
            best = std::max(best, 24.0*n/seconds);
        }
        std::swap(a, b);
    }
    return best;
}


//- The pair force over the particles' arrays
emp::PairForceOver forceOf(const Particles& p, const emp::PairForceCoeffs& c)
{
    return {p.v, p.R, p.s, c};
}


//- Zero F, then add the pair forces of p over search's list
void evaluate
(
    const emp::NeighbourSearch& search,
    const Particles& p,
    const emp::PairForceCoeffs& c,
    vectorList& F
)
{
    std::fill(F.begin(), F.end(), Eigen::Vector3d::Zero());
    search.accumulatePairForces(p.x, forceOf(p, c), F);
}


//- Seconds per evaluation of the pair forces of p over search's list
double evaluationTime
(
    const emp::NeighbourSearch& search,
    const Particles& p,
    const emp::PairForceCoeffs& c
)
{
    vectorList F(p.x.size());
    return secondsPerCall([&]() { evaluate(search, p, c, F); });
}


//- Move the particles by v dt, wrapped back into the periodic cube of
//  side L: the time integration of a run, reduced to its memory traffic
void drift(Particles& p, const double dt, const double L)
{
    for (std::size_t i = 0; i < p.x.size(); ++i)
    {
        Eigen::Vector3d& x = p.x[i];
        x += dt*p.v[i];
        for (int dir = 0; dir < 3; ++dir)
        {
            if (x[dir] < 0)
            {
                x[dir] += L;
            }
            else if (x[dir] >= L)
            {
                x[dir] -= L;
            }
        }
    }
}


//- Seconds per step and steps per build of runs from the particles at
//  start: each step drift(), update() and an evaluation, to the third
//  rebuild; the least mean of at least 2 runs and 0.5 s
struct StepCost
{
    double seconds, stepsPerBuild;
};

StepCost stepCost
(
    emp::NeighbourSearch& search,
    const Particles& start,
    const emp::PairForceCoeffs& c
)
{
    const double L = search.box().length()[0];
    const int buildsPerRun = 3;
    Particles p(start);
    vectorList F(p.x.size());

    StepCost least = {HUGE_VAL, 0};
    double total = 0;
    for (int run = 0; run < 2 || total < 0.5; ++run)
    {
        p.x = start.x;
        search.build(p.x);
        const int lastBuild = search.nBuilds() + buildsPerRun;
        const double runStart = cpuSeconds();
        long steps = 0;
        while (search.nBuilds() < lastBuild)
        {
            drift(p, c.friction.dt, L);
            search.update(p.x);
            evaluate(search, p, c, F);
            ++steps;
        }
        const double seconds = cpuSeconds() - runStart;
        total += seconds;
        if (seconds/steps < least.seconds)
        {
            least = {seconds/steps, double(steps)/buildsPerRun};
        }
    }
    return least;
}


//- Per-particle costs [us] and counts of one N
struct Result
{
    int n;
    double build, eval, evalRandom, check, stepsPerBuild, step;
    double pairs, interacting, bound;
};


Result measure(const int n, const double bandwidth)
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
    r.bound = bytes/bandwidth;

    const StepCost run = stepCost(search, p, c);
    r.step = run.seconds;
    r.stepsPerBuild = run.stepsPerBuild;

    for
    (
        double* t
      : {&r.build, &r.eval, &r.evalRandom, &r.check, &r.step, &r.bound}
    )
    {
        *t *= 1e6/n;
    }
    return r;
}


//- The centres of a file of "position (x y z)" entries
vectorList readPositions(const char* file)
{
    std::ifstream is(file);
    if (!is)
    {
        std::fprintf(stderr, "cannot read %s\n", file);
        std::exit(1);
    }
    vectorList x;
    std::string line;
    while (std::getline(is, line))
    {
        const std::size_t at = line.find("position");
        const std::size_t open = line.find('(', at);
        if (at == std::string::npos || open == std::string::npos)
        {
            continue;
        }
        std::istringstream in(line.substr(open + 1));
        Eigen::Vector3d p;
        if (in >> p[0] >> p[1] >> p[2])
        {
            x.push_back(p);
        }
    }
    return x;
}


//- Cloud mode: the costs of one line on the given particles
int cloud(int argc, char* argv[])
{
    const char* file = nullptr;
    double radius = 0, skin = 0, Kp = 0.01, pp = 2;
    long repeat = -1;
    double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    double near[5] = {0, 0, 0, 0, 0};
    bool withNear = false;
    for (int a = 1; a + 1 < argc; a += 2)
    {
        const std::string key(argv[a]);
        if (key == "-positions") file = argv[a + 1];
        else if (key == "-radius") radius = std::atof(argv[a + 1]);
        else if (key == "-skin") skin = std::atof(argv[a + 1]);
        else if (key == "-Kp") Kp = std::atof(argv[a + 1]);
        else if (key == "-pp") pp = std::atof(argv[a + 1]);
        else if (key == "-repeat") repeat = std::atol(argv[a + 1]);
        else if (key == "-nearField")
        {
            std::istringstream in(argv[a + 1]);
            withNear = bool(in >> near[0] >> near[1] >> near[2] >> near[3] >> near[4]);
            if (!withNear || near[4] <= 0)
            {
                std::fprintf(stderr, "-nearField needs a1 beta1 a2 beta2 cutoff > 0\n");
                return 1;
            }
        }
        else if (key == "-box")
        {
            std::istringstream in(argv[a + 1]);
            in >> lo[0] >> lo[1] >> lo[2] >> hi[0] >> hi[1] >> hi[2];
        }
        else
        {
            std::fprintf(stderr, "unknown option %s\n", argv[a]);
            return 1;
        }
    }
    Particles p;
    p.x = readPositions(file);
    const int n = int(p.x.size());
    if (n == 0 || radius <= 0 || hi[0] <= lo[0])
    {
        std::fprintf(stderr, "need -positions, -radius > 0 and -box\n");
        return 1;
    }
    p.v.assign(n, Eigen::Vector3d::Zero());
    p.R.assign(n, radius);
    p.s.assign(n, 1);

    emp::PairForceCoeffs c = coeffs();
    c.overlap = {Kp, pp};
    c.withFriction = false;
    c.withNearField = withNear;
    if (withNear)
    {
        c.nearField = {near[0], near[1], near[2], near[3], near[4]};
    }
    const emp::Box box
    (
        {lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}, {{true, true, true}}
    );
    emp::NeighbourSearch search(box, emp::interactionRange(radius, c), skin);
    search.build(p.x);
    if (repeat >= 0)
    {
        // For instruction counts (valgrind): K checks and evaluations in
        // cell order, untimed; the difference of two K over their
        // difference is the cost of one
        p.x = search.inCellOrder(p.x);
        p.v = search.inCellOrder(p.v);
        p.R = search.inCellOrder(p.R);
        p.s = search.inCellOrder(p.s);
        search.build(p.x);
        vectorList F(p.x.size());
        for (long k = 0; k < repeat; ++k)
        {
            search.update(p.x);
            evaluate(search, p, c, F);
        }
        std::printf("%d particles, %ld evaluations, F[0] %g\n", n, repeat, F[0][0]);
        return 0;
    }
    const double evalGiven = evaluationTime(search, p, c);
    p.x = search.inCellOrder(p.x);
    p.v = search.inCellOrder(p.v);
    p.R = search.inCellOrder(p.R);
    p.s = search.inCellOrder(p.s);
    const double build = secondsPerCall([&]() { search.build(p.x); });
    const double eval = evaluationTime(search, p, c);
    const double check = secondsPerCall([&]() { search.update(p.x); });
    long interacting = 0;
    search.forEachPair
    (
        p.x, [&](int, int, const Eigen::Vector3d&) { ++interacting; }
    );
    std::printf
    (
        "%8s %7s %7s %9s %7s %7s %7s\n"
        "%8d %7.4f %7.4f %9.4f %7.4f %7.3f %7.3f\n",
        "N", "build", "eval", "evalGiven", "check", "pairs", "inter",
        n, 1e6*build/n, 1e6*eval/n, 1e6*evalGiven/n, 1e6*check/n,
        double(search.nPairs())/n, double(interacting)/n
    );
    return 0;
}

} // End anonymous namespace


int main(int argc, char* argv[])
{
    if (argc > 1)
    {
        return cloud(argc, argv);
    }

    const double bandwidth = triadBandwidth();
    std::printf
    (
        "Neighbour search + pair forces, one thread, volume fraction %.2f,"
        " range 2.2 R, skin 0.2 R\n"
        "times in us per particle; ratio = cost / cost at N = 1e3;"
        " bound at a triad bandwidth of %.1f GB/s\n\n",
        volumeFraction, bandwidth/1e9
    );
    std::printf
    (
        "%8s %5s %7s %7s %7s %7s %5s %7s %6s %6s %9s %10s %9s %7s\n",
        "N", "phi", "build", "eval", "evalRnd", "check", "steps", "step",
        "pairs", "inter", "ratioEval", "ratioBuild", "ratioStep", "bound"
    );

    Result base = {};
    for (const int n : {1000, 10000, 100000, 1000000})
    {
        const Result r = measure(n, bandwidth);
        if (n == 1000)
        {
            base = r;
        }
        std::printf
        (
            "%8d %5.2f %7.4f %7.4f %7.4f %7.4f %5.1f %7.4f %6.3f %6.3f"
            " %9.2f %10.2f %9.2f %7.4f\n",
            r.n, volumeFraction, r.build, r.eval, r.evalRandom, r.check,
            r.stepsPerBuild, r.step, r.pairs, r.interacting,
            r.eval/base.eval, r.build/base.build, r.step/base.step, r.bound
        );
        std::fflush(stdout);
    }
    return 0;
}

// ************************************************************************* //
