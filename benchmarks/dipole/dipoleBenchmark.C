/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Single-thread cost of the dipole pair law (dipoleForce.H) against the
    contact law (pairForces.H, the overlap law of the paper's Sec. 8), in
    the neighbour search's pair loop (neighbourSearch.H) the solver uses.

    Scene: N = 20000 monodisperse spheres, R = 1 mm, in a fully periodic
    cube at volume fraction 0.15 (random sequential addition, least gap
    0), induced moments of a uniform field along z (beta 0.5, B 0.1 T, a
    fluid of mu_r 1), skin 0.2 R.

    Table 1, per pair: each law on its own list (range 2 R for contact,
    2 cutoff R for the dipole law), one evaluation (zero the forces,
    accumulate over the list) in ns per listed pair, and the same per
    particle in us:
        contact        the overlap law alone
        dipole         contact + dipole (cutoff 4), as a cloud runs it
        dipoleOnly     the dipole law alone (cutoff 4)
        contact@4      the overlap law on the dipole law's list: the
                       loop's cost per pair without the dipole arithmetic
    ratio: per listed pair, to contact on its own list.

    Table 2, range: contact + dipole for cutoff 1 ... 6, listed pairs per
    particle (closer than range + skin), interacting pairs (closer than
    the range), us per particle per evaluation and per build.

    Times are processor time (std::clock), the least of 5 means over
    batches of at least 0.1 s.

\*---------------------------------------------------------------------------*/

#include "neighbourSearch.H"
#include "pairForces.H"
#include "dipoleForce.H"
#include "randomPacking.H"
#include "cpuTiming.H"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <vector>

namespace
{

const double R = 1e-3;

struct Scene
{
    emp::Box box;
    std::vector<Eigen::Vector3d> x, v, mu;
    std::vector<double> R;
};

Scene scene(const int n)
{
    const double L = std::cbrt(n*4.0/3.0*M_PI*R*R*R/0.15);
    const emp::Box box({0, 0, 0}, {L, L, L}, {{true, true, true}});
    const emp::Packing p = emp::randomPacking
    (
        box, n, emp::RadiusDistribution::constant(R), emp::PackingControls(1)
    );
    Scene s{box, p.x, {}, {}, p.R};
    const Eigen::Vector3d m = emp::inducedMoment
    (
        0.5, R, Eigen::Vector3d(0, 0, 0.1), emp::magneticCoupling(1)
    );
    for (int i = 0; i < n; ++i)
    {
        s.v.push_back(Eigen::Vector3d(1e-3*(i % 7), -1e-3*(i % 5), 0));
        s.mu.push_back(m);
    }
    return s;
}

emp::PairForceCoeffs contactCoeffs()
{
    emp::PairForceCoeffs c;
    c.contactModel = emp::ContactModel::overlap;
    c.overlap = {0.01, 2};
    c.hertz = {0};
    c.withFriction = false;
    c.friction = {0, 0, 0, 0};
    c.withNearField = false;
    c.nearField = {0, 0, 0, 0, 0};
    return c;
}

//- One evaluation of 'force' over the list of 'search' [s], and the
//  listed pairs
template<class Force>
double evaluation
(
    const Scene& s,
    const emp::NeighbourSearch& search,
    const Force& force
)
{
    std::vector<Eigen::Vector3d> F(s.x.size());
    return secondsPerCall
    (
        [&]()
        {
            std::fill(F.begin(), F.end(), Eigen::Vector3d::Zero());
            search.accumulatePairForces(s.x, force, F);
        }
    );
}

} // End anonymous namespace


int main()
{
    const int n = 20000;
    const Scene s = scene(n);
    const emp::PairForceCoeffs contact = contactCoeffs();
    const double k = emp::magneticCoupling(1);

    auto contactForce = [&](const int i, const int j, const Eigen::Vector3d& r)
    {
        return emp::pairForce(r, s.v[j] - s.v[i], s.R[i], s.R[j], 1, contact);
    };
    auto dipoleWith = [&](const double cutoff, const bool withContact)
    {
        return [&s, &contact, k, cutoff, withContact]
        (
            const int i, const int j, const Eigen::Vector3d& r
        )
        {
            const double d = r.norm();
            const Eigen::Vector3d n = emp::unitNormal(r, d);
            Eigen::Vector3d F = emp::dipoleForce
            (
                n, d, s.mu[i], s.mu[j], {k, cutoff*(s.R[i] + s.R[j])}
            );
            if (withContact)
            {
                F -= emp::normalContactForce(d, s.R[i], s.R[j], contact)*n;
            }
            return F;
        };
    };

    std::printf
    (
        "# N = %d, volume fraction 0.15, R = 1 mm, skin 0.2 R\n"
        "# law          range/R  pairs/particle  ns/pair  us/particle"
        "  ratio\n", n
    );
    emp::NeighbourSearch near(s.box, 2*R, 0.2*R, 0);
    near.build(s.x);
    emp::NeighbourSearch far(s.box, 8*R, 0.2*R, 0);
    far.build(s.x);
    const double nNear = double(near.nPairs()), nFar = double(far.nPairs());
    const double tContact = evaluation(s, near, contactForce);
    struct Row { const char* name; double range, pairs, t; };
    const Row rows[] =
    {
        {"contact", 2, nNear, tContact},
        {"dipole", 8, nFar, evaluation(s, far, dipoleWith(4, true))},
        {"dipoleOnly", 8, nFar, evaluation(s, far, dipoleWith(4, false))},
        {"contact@4", 8, nFar, evaluation(s, far, contactForce)}
    };
    for (const Row& r : rows)
    {
        std::printf
        (
            "  %-12s %7.1f %15.2f %8.2f %12.4f %6.2f\n",
            r.name, r.range, r.pairs/n, 1e9*r.t/r.pairs, 1e6*r.t/n,
            (r.t/r.pairs)/(tContact/nNear)
        );
    }

    std::printf
    (
        "#\n# cutoff  range/R  listed/particle  interacting/particle"
        "  us/particle eval  us/particle build\n"
    );
    for (const double cutoff : {1.0, 1.5, 2.0, 3.0, 4.0, 6.0})
    {
        const double range = 2*cutoff*R;
        emp::NeighbourSearch search(s.box, range, 0.2*R, 0);
        search.build(s.x);
        long interacting = 0;
        search.forEachPair
        (
            s.x,
            [&](const int, const int, const Eigen::Vector3d& r)
            {
                interacting += r.norm() < range;
            }
        );
        const double tEval = evaluation(s, search, dipoleWith(cutoff, true));
        const double tBuild = secondsPerCall
        (
            [&]() { search.build(s.x); }
        );
        std::printf
        (
            "  %6.1f %8.1f %16.2f %21.2f %17.4f %18.4f\n",
            cutoff, 2*cutoff, double(search.nPairs())/n,
            double(interacting)/n, 1e6*tEval/n, 1e6*tBuild/n
        );
    }
    return 0;
}


// ************************************************************************* //
