/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Tests of springDashpotContact.H: linear spring-dashpot (Cundall-Strack)
    normal contact with the damping of a restitution coefficient.

\*---------------------------------------------------------------------------*/

#include "springDashpotContact.H"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <utility>

namespace
{

const double eps = std::numeric_limits<double>::epsilon();


// No dissipation for e = 1: zeta is exactly +0. Two closed forms: e =
// exp(-pi) gives ln(e)^2 = pi^2, zeta = pi/sqrt(2 pi^2) = 1/sqrt(2), and
// e = exp(-pi/sqrt(3)) gives zeta = (1/sqrt(3))/sqrt(4/3) = 1/2; tolerance
// 4 eps (a log, a sqrt and a division, each rounded once). Less
// restitution needs more damping: zeta falls strictly from near 1 at
// e = 1e-3 to 0 at e = 1, and stays in [0, 1) (always underdamped).
TEST(springDashpotContact, dampingRatio)
{
    const double zeta1 = emp::springDashpotDampingRatio(1);
    EXPECT_EQ(zeta1, 0);
    EXPECT_FALSE(std::signbit(zeta1));

    EXPECT_NEAR
    (
        emp::springDashpotDampingRatio(std::exp(-M_PI)),
        1/std::sqrt(2.0),
        4*eps
    );
    EXPECT_NEAR
    (
        emp::springDashpotDampingRatio(std::exp(-M_PI/std::sqrt(3.0))),
        0.5,
        4*eps
    );

    double previous = emp::springDashpotDampingRatio(1e-3);
    EXPECT_GT(previous, 0.9);
    EXPECT_LT(previous, 1);
    for (int k = 2; k <= 1000; ++k)
    {
        const double zeta = emp::springDashpotDampingRatio(k*1e-3);
        EXPECT_LT(zeta, previous) << "e = " << k*1e-3;
        EXPECT_GE(zeta, 0);
        previous = zeta;
    }
}


// e outside (0, 1] has no damping ratio: e = 0 would need infinite
// damping, e > 1 a negative one. Every function that takes e throws.
TEST(springDashpotContact, restitutionOutsideRangeThrows)
{
    const emp::SpringDashpotCoeffs bad{100, 1.5};
    const Eigen::Vector3d rij(1, 0, 0), v(-1, 0, 0);
    const double nan = std::numeric_limits<double>::quiet_NaN();

    for (const double e : {0.0, -0.5, 1 + 1e-15, 1.5, nan})
    {
        EXPECT_THROW
        (
            emp::springDashpotDampingRatio(e),
            std::invalid_argument
        ) << "e = " << e;
        EXPECT_THROW
        (
            emp::springDashpotDamping(1, e, 1),
            std::invalid_argument
        );
        EXPECT_THROW
        (
            emp::springDashpotContactDuration(1, e, 1),
            std::invalid_argument
        );
    }
    EXPECT_THROW
    (
        emp::springDashpotNormalForce(rij, v, 1, rij, 1, 1, 1, 1, bad),
        std::invalid_argument
    );
}


// m_eff = m_i m_j/(m_i + m_j): 3/4 for masses 1 and 3 and m/2 for equal
// masses, exact in binary; bit-for-bit symmetric. eta_n = 2 zeta sqrt(m_eff
// k_n): with zeta = 1/sqrt(2), m_eff = 0.75, k_n = 200 it is sqrt(300).
// t_c equals the defining form pi/sqrt(k_n/m_eff - (eta_n/(2 m_eff))^2) to
// 1e-14 relative (that form cancels, by at most 1/(1 - zeta^2) <= 3.2 for
// e >= 0.01); for e = 1 it is half the undamped period pi sqrt(m_eff/k_n).
TEST(springDashpotContact, effectiveMassDampingAndContactDuration)
{
    EXPECT_EQ(emp::effectiveMass(1, 3), 0.75);
    EXPECT_EQ(emp::effectiveMass(2.5, 2.5), 1.25);
    EXPECT_EQ(emp::effectiveMass(0.3, 7.1), emp::effectiveMass(7.1, 0.3));

    const double eta = emp::springDashpotDamping(200, std::exp(-M_PI), 0.75);
    EXPECT_NEAR(eta, std::sqrt(300.0), 8*eps*eta);

    const double kn = 3.7e4, meff = 2.1e-3;
    for (const double e : {0.01, 0.1, 0.5, 0.9, 0.99, 1.0})
    {
        const double etaN = emp::springDashpotDamping(kn, e, meff);
        const double c = etaN/(2*meff);
        const double defining = M_PI/std::sqrt(kn/meff - c*c);
        const double tc = emp::springDashpotContactDuration(kn, e, meff);
        EXPECT_NEAR(tc, defining, 1e-14*defining) << "e = " << e;
    }
    const double tc1 = emp::springDashpotContactDuration(kn, 1, meff);
    EXPECT_NEAR(tc1, M_PI*std::sqrt(meff/kn), 4*eps*tc1);
}


// Radii 0.5 and 0.75 at distance 1.2 overlap by delta = 0.05; j lies
// along n = (0, -1, 0) and v_j - v_i = (0.3, 0.4, 0.7) closes the pair at
// 0.4. Masses 1 and 3 (m_eff = 0.75), k_n = 100, e = exp(-pi) (zeta =
// 1/sqrt(2)): eta_n = sqrt(150) and f_n = 100 0.05 + 0.4 sqrt(150),
// pushing i along +y, away from j; the tangential velocity plays no part.
// Separating three times as fast, f_n = 5 - 1.2 sqrt(150) < 0: the
// dashpot outweighs the spring and pulls (not clipped). Tolerance 1e-14
// relative: 1.2 and 1.25 - 1.2 carry eps 1.25/0.05 relative to delta.
TEST(springDashpotContact, forceIsSpringPlusDashpot)
{
    const Eigen::Vector3d rij(0, -1.2, 0), vij(0.3, 0.4, 0.7);
    const double d = rij.norm();
    const Eigen::Vector3d n = emp::unitNormal(rij, d);
    const emp::SpringDashpotCoeffs c{100, std::exp(-M_PI)};

    const double f = 5 + 0.4*std::sqrt(150.0);
    const double fn =
        emp::springDashpotNormalForce(rij, vij, d, n, 0.5, 0.75, 1, 3, c);
    EXPECT_NEAR(fn, f, 1e-14*f);

    const Eigen::Vector3d Fi = -fn*n;
    EXPECT_EQ(Fi.x(), 0);
    EXPECT_NEAR(Fi.y(), f, 1e-14*f);
    EXPECT_EQ(Fi.z(), 0);

    const Eigen::Vector3d vSep = -3*vij;
    const double g = 5 - 1.2*std::sqrt(150.0);
    const double fSep =
        emp::springDashpotNormalForce(rij, vSep, d, n, 0.5, 0.75, 1, 3, c);
    EXPECT_LT(fSep, 0);
    EXPECT_NEAR(fSep, g, 1e-14*std::abs(g));
}


//- Two spheres on the x axis: positions and velocities of i (0) and j (1)
struct Pair
{
    Eigen::Vector3d x[2];
    Eigen::Vector3d v[2];
};


// Head-on collision, unequal spheres: R = 0.6, 0.9, m = 1, 2.5 (m_eff =
// 5/7), k_n = 2e4, approaching along x at +0.05 and -0.05 from first
// touch (d = R_i + R_j exactly). In contact the pair follows m_eff delta''
// + eta_n delta' + k_n delta = 0, which returns to delta = 0 after t_c with
// the closing speed 0.1 reversed and scaled by e. RK4 through the kernel's
// force, steps growing from 1e-10 T0 (T0 = pi sqrt(m_eff/k_n), the
// undamped t_c) to T0/4000, halved near the end while a stage would leave
// the contact, down to 1e-10 T0, and the last sliver delta/|delta'| added
// at constant speed. The touch itself (where the kernel gives 0, not the
// limit eta_n u) weighs 1e-10 T0/6, RK4's error is O((pi/4000)^4) = 4e-13:
// the separation/approach speed ratio is e and the duration t_c, both to
// 1e-6 (relative). The force is applied as -F to i and +F to j: momentum is
// conserved to round-off, at most 4 eps sum|m v| per step. For e < 1 the
// last force of the contact pulls (f_n < 0, not clipped); for e = 1 the
// bounce is elastic: kinetic energy is conserved to 1e-6 too.
void checkHeadOnCollision(const double e)
{
    const double Ri = 0.6, Rj = 0.9, m[2] = {1, 2.5}, v0 = 0.05;
    const emp::SpringDashpotCoeffs c{2e4, e};
    const double meff = emp::effectiveMass(m[0], m[1]);
    const double T0 = M_PI*std::sqrt(meff/c.kn);
    const double hMin = 1e-10*T0, hMax = T0/4000;

    Pair p;
    p.x[0] = Eigen::Vector3d::Zero();
    p.x[1] = Eigen::Vector3d(Ri + Rj, 0, 0);
    p.v[0] = Eigen::Vector3d(v0, 0, 0);
    p.v[1] = Eigen::Vector3d(-v0, 0, 0);

    const auto overlap = [&](const Pair& s)
    {
        return Ri + Rj - (s.x[1] - s.x[0]).norm();
    };
    const auto normalForce = [&](const Pair& s)
    {
        const Eigen::Vector3d rij = s.x[1] - s.x[0];
        const double d = rij.norm();
        const Eigen::Vector3d n = emp::unitNormal(rij, d);
        const double fn = emp::springDashpotNormalForce
        (
            rij, s.v[1] - s.v[0], d, n, Ri, Rj, m[0], m[1], c
        );
        return std::make_pair(fn, n);
    };
    // Time derivative of the state (x' = v, v' = F/m) and whether the
    // state is in contact
    const auto rate = [&](const Pair& s, Pair& ds)
    {
        const auto fn = normalForce(s);
        const Eigen::Vector3d Fi = -fn.first*fn.second;
        ds.x[0] = s.v[0];
        ds.x[1] = s.v[1];
        ds.v[0] = Fi/m[0];
        ds.v[1] = -Fi/m[1];
        return overlap(s) > 0;
    };
    const auto add = [](const Pair& s, const double h, const Pair& ds)
    {
        Pair r;
        for (int k = 0; k < 2; ++k)
        {
            r.x[k] = s.x[k] + h*ds.x[k];
            r.v[k] = s.v[k] + h*ds.v[k];
        }
        return r;
    };
    const auto momentum = [&](const Pair& s)
    {
        return Eigen::Vector3d(m[0]*s.v[0] + m[1]*s.v[1]);
    };
    const auto energy = [&](const Pair& s)
    {
        return 0.5*(m[0]*s.v[0].squaredNorm() + m[1]*s.v[1].squaredNorm());
    };

    const Eigen::Vector3d p0 = momentum(p);
    const double E0 = energy(p);
    const double scale = m[0]*v0 + m[1]*v0;
    const double approach = 2*v0;

    ASSERT_EQ(overlap(p), 0);

    double t = 0, h = hMin;
    bool ending = false;
    int nSteps = 0;
    while (true)
    {
        // One RK4 step; rejected if a later stage or the end is apart
        Pair k1, k2, k3, k4;
        rate(p, k1);
        bool inContact = rate(add(p, h/2, k1), k2);
        inContact = rate(add(p, h/2, k2), k3) && inContact;
        inContact = rate(add(p, h, k3), k4) && inContact;

        Pair next;
        for (int k = 0; k < 2; ++k)
        {
            next.x[k] = p.x[k]
              + h/6*(k1.x[k] + 2*k2.x[k] + 2*k3.x[k] + k4.x[k]);
            next.v[k] = p.v[k]
              + h/6*(k1.v[k] + 2*k2.v[k] + 2*k3.v[k] + k4.v[k]);
        }

        if (inContact && overlap(next) > 0)
        {
            p = next;
            t += h;
            ++nSteps;
            if (!ending)
            {
                h = std::min(2*h, hMax);
            }
        }
        else if (h > hMin)
        {
            ending = true;
            h /= 2;
        }
        else
        {
            break;
        }
        ASSERT_LT(nSteps, 100000) << "no end of contact";
    }

    // The last sliver of overlap at constant speed
    const double separation = (p.v[1] - p.v[0]).x();
    ASSERT_GT(separation, 0);
    const double tEnd = t + overlap(p)/separation;
    const double tc = emp::springDashpotContactDuration(c.kn, e, meff);
    const double fnEnd = normalForce(p).first;

    EXPECT_NEAR(separation/approach, e, 1e-6) << "e = " << e;
    EXPECT_NEAR(tEnd, tc, 1e-6*tc) << "e = " << e;
    EXPECT_LE((momentum(p) - p0).norm(), nSteps*4*eps*scale) << "e = " << e;
    EXPECT_EQ(p.x[0].y(), 0);
    EXPECT_EQ(p.v[1].z(), 0);
    if (e < 1)
    {
        EXPECT_LT(fnEnd, 0) << "e = " << e;
    }
    else
    {
        EXPECT_NEAR(energy(p), E0, 1e-6*E0);
    }
}


TEST(springDashpotContact, headOnCollisionRestitutionAndDuration)
{
    for (const double e : {0.9, 0.5, 0.1, 1.0})
    {
        checkHeadOnCollision(e);
    }
}


// Swapping i and j (rij -> -rij, vij -> -vij, n -> -n, R_i <-> R_j,
// m_i <-> m_j) gives the same f_n bit for bit, so the force on j, +f_n n,
// is exactly minus the force on i: in contact and apart, pushing and
// pulling (both occur among the samples), coincident centres included.
TEST(springDashpotContact, exactlyAntisymmetric)
{
    std::mt19937 gen(17);
    std::uniform_real_distribution<double> u(-1, 1);
    std::uniform_real_distribution<double> radius(0.3, 0.7);
    std::uniform_real_distribution<double> mass(0.1, 10);
    std::uniform_real_distribution<double> stiffness(1, 100);
    std::uniform_real_distribution<double> restitution(0.05, 1);

    int pushing = 0, pulling = 0;
    for (int k = 0; k < 1000; ++k)
    {
        const Eigen::Vector3d rij =
            k == 0
          ? Eigen::Vector3d::Zero()
          : Eigen::Vector3d(1.2*u(gen), 1.2*u(gen), 1.2*u(gen));
        const Eigen::Vector3d vij(5*u(gen), 5*u(gen), 5*u(gen));
        const double Ri = radius(gen), Rj = radius(gen);
        const double mi = mass(gen), mj = mass(gen);
        const emp::SpringDashpotCoeffs c
        {
            stiffness(gen),
            k == 1 ? 1.0 : restitution(gen)
        };

        const double d = rij.norm();
        const Eigen::Vector3d n = emp::unitNormal(rij, d);
        const Eigen::Vector3d nji = emp::unitNormal(-rij, (-rij).norm());
        EXPECT_EQ(nji, -n);

        const double fij = emp::springDashpotNormalForce
        (
            rij, vij, d, n, Ri, Rj, mi, mj, c
        );
        const double fji = emp::springDashpotNormalForce
        (
            -rij, -vij, (-rij).norm(), nji, Rj, Ri, mj, mi, c
        );
        EXPECT_EQ(fij, fji) << "k = " << k;
        EXPECT_EQ(Eigen::Vector3d(-fij*n), Eigen::Vector3d(fji*nji));

        pushing += fij > 0;
        pulling += fij < 0;
    }
    EXPECT_GT(pushing, 50);
    EXPECT_GT(pulling, 50);
}


// Apart (d > R_i + R_j) and at the touching point itself (d = R_i + R_j,
// delta = 0) the force is exactly zero, whether the spheres approach or
// separate: the dashpot acts only in contact.
TEST(springDashpotContact, zeroWithoutOverlap)
{
    const double Ri = 0.5, Rj = 0.75;
    const emp::SpringDashpotCoeffs c{1e3, 0.3};

    for (const double d : {1.25, 1.3, 100.0})
    {
        const Eigen::Vector3d rij(0, 0, d);
        const Eigen::Vector3d n = emp::unitNormal(rij, d);
        for (const double vz : {-10.0, 0.0, 10.0})
        {
            const Eigen::Vector3d vij(1, 2, vz);
            EXPECT_EQ
            (
                emp::springDashpotNormalForce
                (
                    rij, vij, d, n, Ri, Rj, 1, 2, c
                ),
                0
            ) << "d = " << d << ", vz = " << vz;
        }
    }
}


// Coincident centres have no normal: unitNormal is the zero vector (also
// for a separation of 1e-300, whose norm underflows to 0, as in
// contactForceTest.C). The approach rate is then 0 and f_n the finite
// spring force k_n (R_i + R_j), exactly, for any relative velocity; the
// force -f_n n on i is an exact zero, never a NaN.
TEST(springDashpotContact, coincidentCentresGiveFiniteForce)
{
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    const emp::SpringDashpotCoeffs c{50, 0.4};
    const Eigen::Vector3d v(1, -2, 3);

    for (const Eigen::Vector3d& rij :
        {zero, Eigen::Vector3d(1e-300, 0, 0)})
    {
        const double d = rij.norm();
        EXPECT_EQ(d, 0);
        const Eigen::Vector3d n = emp::unitNormal(rij, d);
        EXPECT_EQ(n, zero);

        const double fn =
            emp::springDashpotNormalForce(rij, v, d, n, 1, 2, 1, 3, c);
        EXPECT_TRUE(std::isfinite(fn));
        EXPECT_EQ(fn, 50*3.0);
        EXPECT_EQ(Eigen::Vector3d(-fn*n), zero);
    }
}

} // End anonymous namespace

// ************************************************************************* //
