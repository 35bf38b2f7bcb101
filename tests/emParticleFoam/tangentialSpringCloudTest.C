/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    The tangential spring friction (tangentialSpringPairLaw.H) through the
    whole cloud, beside the paper's Eq. (5.6): an oblique collision whose
    dissipated energy converges as the sub-step halves (the paper's changes
    with it), a pair under a tangential load below the Coulomb limit that
    does not creep (the paper's does), one above it that slides with the
    dynamic friction force, and the energy of a dashpot-free collision that
    never grows. Each runs two particles with evolve() in a frozen fluid.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include "emParticleCloud.H"
#include <cmath>
#include <functional>
#include <sstream>

using namespace emptest;

namespace
{

const double pi = 3.14159265358979323846;

//- Both particles: radius and density; mass 0.5236 kg
const double radius = 0.05, rho = 1000;
const double mass = rho*4.0/3.0*pi*radius*radius*radius;

std::string str(const double x)
{
    std::ostringstream os;
    os.precision(17);
    os << x;
    return os.str();
}

//- What a step of the pair gave: time, positions, velocities, kinetic
//  energy
struct pairState
{
    double t;
    Foam::point x[2];
    Foam::vector U[2];
    double E;
};


//- Run particles a (id 0) and b (id 1) from the given positions and
//  velocities with charges qa, qb in the uniform electric field E (no
//  drag, frozen fluid at rest, phi 0.5), fluid step dt and nSub particle
//  sub-steps; the given pairInteractions body; calls 'step' after every
//  step; writes the last time and returns its contact history file in
//  'history' if given
void runPair
(
    const std::string& name,
    const std::string& pairs,
    const Foam::point xa, const Foam::vector Ua, const double qa,
    const Foam::point xb, const Foam::vector Ub, const double qb,
    const Foam::vector& E,
    const double dt,
    const int nSub,
    const double endTime,
    const std::function<void(const pairState&)>& step,
    std::string* history = nullptr
)
{
    auto vec = [](const Foam::vector& v)
    {
        return "(" + str(v.x()) + ' ' + str(v.y()) + ' ' + str(v.z()) + ")";
    };
    testCase tc
    (
        name,
        withStillFluid
        ({
            {"system/controlDict", {"dictionary",
                "application emParticleFoam; startFrom startTime;"
                " startTime 0;\nstopAt endTime; endTime " + str(endTime)
              + "; deltaT " + str(dt) + ";\nwriteControl timeStep;"
                " writeInterval 1000000; writeFormat ascii;\n"
                "writePrecision 17; timeFormat general; timePrecision 10;\n"
                "runTimeModifiable false;\n"}},
            {"constant/emCloudProperties", {"dictionary",
                cloudProperties
                (
                    "dynamic",
                    "{ position " + vec(xa) + "; U " + vec(Ua) + "; charge "
                  + str(qa) + "; }\n{ position " + vec(xb) + "; U "
                  + vec(Ub) + "; charge " + str(qb) + "; }",
                    "walls { type rebound; e 1; }",
                    "radius " + str(radius) + "; density " + str(rho)
                  + "; charge 0; gamma 0; species 1;"
                )
              + "integration { phi 0.5; tolerance 1e-14; maxIterations 200;"
                " subSteps " + std::to_string(nSub) + "; }\n"
                "forces { lorentz {} }\n"
                "electricField { type uniform; value constant " + vec(E)
              + "; }\n"
                "pairInteractions { " + pairs + " }\n"}}
        })
    );
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);
    while (c.runTime.loop())
    {
        c.fluid.solve();
        cloud.evolve();
        pairState s;
        s.t = c.runTime.value();
        s.E = 0;
        for (const Foam::emParticle& p : cloud)
        {
            s.x[p.id()] = p.r();
            s.U[p.id()] = p.U();
            s.E += 0.5*p.mass()*Foam::magSqr(p.U());
        }
        step(s);
    }
    if (history)
    {
        c.runTime.writeNow();
        *history = fileText
        (
            tc.dir()/c.runTime.timeName()
           /"uniform/lagrangian/emCloud/contactHistory"
        );
    }
}


//- Normal contact: an elastic spring-dashpot (e = 1: no normal loss)
const std::string elastic = "contact { model springDashpot; kn 500; e 1; }";

//- The two friction laws, same Coulomb coefficients
const std::string spring =
    "friction { model tangentialSpring; kt 300; muS 0.4; muD 0.3; }";
const std::string paper = "friction { Kf 1e3; muS 0.4; muD 0.3; }";


//- An oblique collision: a and b approach at 0.2 m/s along x with a
//  tangential relative velocity 0.3 m/s along y, fluid step 1.6e-3 s with
//  nSub sub-steps; the kinetic energy lost (the normal contact is elastic:
//  all of it to friction) and the largest rise of the kinetic energy
//  over the collision's end
struct collisionResult
{
    double dissipated;
    double E0;
};

collisionResult oblique
(
    const std::string& name,
    const std::string& friction,
    const int nSub
)
{
    collisionResult r{0, 0};
    double E = 0;
    r.E0 = 0.5*mass*(2*(0.1*0.1 + 0.15*0.15));
    runPair
    (
        name, elastic + friction,
        Foam::point(0.9, 0.5, 0.5), Foam::vector(0.1, 0.15, 0), 0,
        Foam::point(0.9 + 2*radius + 2e-3, 0.5, 0.5),
        Foam::vector(-0.1, -0.15, 0), 0,
        Foam::vector(0, 0, 0), 1.6e-3, nSub, 0.12,
        [&](const pairState& s) { E = s.E; }
    );
    r.dissipated = r.E0 - E;
    return r;
}

} // End anonymous namespace


// The oblique collision (contact from t = 0.01 s for t_c = pi
// sqrt(m_eff/k_n) = 0.0718 s; friction coefficients mu_s 0.4, mu_d 0.3)
// with sub-steps h = 1.6e-3/nSub for nSub = 2, 4, 8, 16: the tangential
// spring (k_t 300 N/m) dissipates energy that converges with h: the change
// from h to h/2 shrinks at least 2.5x per halving (second order: 4x), and
// the finest two agree to 1e-5 of the dissipated energy. Measured: 40 %
// of E_0 dissipated, 6.78334e-3, 6.78382e-3, 6.78368e-3, 6.78368e-3 J;
// changes 4.8e-7, 1.4e-7, 1.4e-9 J (ratios 3.4, 98). The paper's
// Eq. (5.6) with K_f = 1e3 (chosen so that it mostly sticks: K_f v_t h below
// mu_s fn) dissipates about half as much with each halving of h: its
// change between h and h/2 is above 20 % of what it dissipates (measured
// 3.95e-3 J at h = 8e-4 s, 2.26e-3 J at 4e-4 s).
TEST(tangentialSpringCloud, obliqueCollisionDissipationConvergesWithSubStep)
{
    std::vector<double> D, P;
    for (const int nSub : {2, 4, 8, 16})
    {
        const collisionResult s =
            oblique("tsOblique" + std::to_string(nSub), spring, nSub);
        D.push_back(s.dissipated);
        if (nSub <= 4)
        {
            const collisionResult p =
                oblique("tsObliquePaper" + std::to_string(nSub), paper, nSub);
            P.push_back(p.dissipated);
        }
    }
    for (std::size_t k = 0; k < D.size(); ++k)
    {
        std::cout << "    h " << 1.6e-3/(2 << k) << " s: tangential spring"
            << " dissipates " << D[k] << " J of 0.01702 J";
        if (k < P.size())
        {
            std::cout << ", Eq. (5.6) " << P[k] << " J";
        }
        std::cout << "\n";
    }
    ASSERT_GT(D[0], 0.05*D[0] + 1e-4) << "friction dissipates nothing";
    for (std::size_t k = 2; k < D.size(); ++k)
    {
        const double before = std::abs(D[k - 1] - D[k - 2]);
        const double now = std::abs(D[k] - D[k - 1]);
        std::cout << "    change " << before << " -> " << now << " J (ratio "
            << before/std::max(now, 1e-300) << ")\n";
        EXPECT_LT(now, before/2.5) << k;
    }
    EXPECT_LT(std::abs(D[3] - D[2]), 1e-5*D[3]);
    EXPECT_GT(std::abs(P[1] - P[0]), 0.2*P[0]);
}


// The dashpot-free spring in the closed pair: over the whole collision
// the kinetic energy plus the spring energies never exceeds the initial
// energy: the kinetic energy after the collision is below E_0 (friction
// only takes), and at every step of 4 sub-steps KE stays below E_0 (1 +
// 1e-9) (the normal spring's and the tangential spring's energies are
// positive, so KE <= E_0 is implied by no energy gain).
TEST(tangentialSpringCloud, dashpotFreeSpringGainsNoEnergy)
{
    const double E0 = 0.5*mass*(2*(0.1*0.1 + 0.15*0.15));
    for (const std::string mu : {"muS 0.4; muD 0.3;", "muS 10; muD 10;"})
    {
    double worst = 0, last = 0;
    runPair
    (
        "tsEnergy" + std::to_string(mu.size()),
        elastic + "friction { model tangentialSpring; kt 300; " + mu + " }",
        Foam::point(0.9, 0.5, 0.5), Foam::vector(0.1, 0.15, 0), 0,
        Foam::point(0.9 + 2*radius + 2e-3, 0.5, 0.5),
        Foam::vector(-0.1, -0.15, 0), 0,
        Foam::vector(0, 0, 0), 1.6e-3, 4, 0.12,
        [&](const pairState& s)
        {
            worst = std::max(worst, s.E/E0 - 1);
            last = s.E;
        }
    );
    std::cout << "    " << mu << " largest KE/E0 - 1 over the steps "
        << worst << ", after " << last/E0 - 1 << "\n";
    EXPECT_LT(worst, 1e-9) << mu;
    EXPECT_LT(last, E0*(1 - 1e-3)) << mu << " friction took nothing";
    }
}


namespace
{

//- a (charge +1) left of b (charge -1), a gap of 1e-5 m, at rest, in the
//  field E = (1, Ey, 0) V/m: the normal load 1 N presses them together
//  (and holds them), the tangential load Ey N pulls a along +y and b along
//  -y. Normal contact k_n 1e4 N/m, e 0.1 (damped); the friction given;
//  fluid step 2e-3 s, 4 sub-steps. Every step's state, and the written
//  contact history at the end
std::vector<pairState> loadedPair
(
    const std::string& name,
    const std::string& friction,
    const double Ey,
    const double endTime,
    std::string* history = nullptr
)
{
    std::vector<pairState> states;
    runPair
    (
        name,
        "contact { model springDashpot; kn 1e4; e 0.1; } " + friction,
        Foam::point(0.95, 0.5, 0.5), Foam::vector(0, 0, 0), 1,
        Foam::point(0.95 + 2*radius + 1e-5, 0.5, 0.5), Foam::vector(0, 0, 0),
        -1, Foam::vector(1, Ey, 0), 2e-3, 4, endTime,
        [&](const pairState& s) { states.push_back(s); },
        history
    );
    return states;
}

//- The state at time t
const pairState& at(const std::vector<pairState>& states, const double t)
{
    for (const pairState& s : states)
    {
        if (s.t > t - 1e-9)
        {
            return s;
        }
    }
    return states.back();
}

//- The unit normal from a to b, and the part of the load (1, Ey, 0) on a
//  normal to it
Foam::vector normal(const pairState& s)
{
    return (s.x[1] - s.x[0])/Foam::mag(s.x[1] - s.x[0]);
}

double tangentialLoad(const pairState& s, const double Ey)
{
    const Foam::vector load(1, Ey, 0), n(normal(s));
    return Foam::mag(load - (load & n)*n);
}

//- The numbers of the list 'key' of a contactHistory file
std::vector<double> historyList(const std::string& text, const std::string& key)
{
    std::vector<double> values;
    const std::size_t at = text.find(key);
    if (at == std::string::npos)
    {
        return values;
    }
    const std::size_t end = text.find(';', at);
    std::string list = text.substr(at + key.size(), end - at - key.size());
    for (char& c : list)
    {
        if (c == '(' || c == ')')
        {
            c = ' ';
        }
    }
    std::istringstream is(list);
    double v;
    while (is >> v)
    {
        values.push_back(v);
    }
    return values;
}

} // End anonymous namespace


// Stick: the tangential load 0.2 N is below mu_s fn = 0.4 N. With the
// spring (k_t 1e3 N/m, eta_t 20 kg/s) the pair holds: at t = 1 s the
// relative velocity is below 1e-9 m/s, b moved less than 1e-8 m from
// t = 0.5 s, and the spring's displacement in the written contact history
// carries the tangential load: |xi| = F_t/k_t to 1e-6, F_t = 0.202 N the
// part of the load (1, 0.2) N normal to the contact (the normal tilted by
// b's 2e-4 m). The geometric displacement of b exceeds |xi| by the drift
// before contact (2e-6 m), less than 1e-5 m. The paper's law, whose stick
// force K_f v_t dt vanishes at rest, creeps: b and a drift apart at about
// F/(K_f h) = 4e-3 m/s.
TEST(tangentialSpringCloud, stickBelowTheCoulombLimitDoesNotCreep)
{
    std::string history;
    const std::vector<pairState> spring = loadedPair
    (
        "tsStick",
        "friction { model tangentialSpring; kt 1e3; etat 20; muS 0.4;"
        " muD 0.3; }",
        0.2, 1, &history
    );
    const pairState& s0 = at(spring, 0.5);
    const pairState& s1 = spring.back();
    const double dy0 = s0.x[1].y() - s0.x[0].y();
    const double dy1 = s1.x[1].y() - s1.x[0].y();
    const double dv = Foam::mag(s1.U[1] - s1.U[0]);
    const std::vector<double> xi = historyList(history, "xi");
    ASSERT_EQ(xi.size(), 4u) << history;     // count and one vector
    const double xiMag = std::sqrt(xi[1]*xi[1] + xi[2]*xi[2] + xi[3]*xi[3]);
    const double Ft = tangentialLoad(s1, 0.2);
    std::cout << "    spring: relative displacement " << dy0 << " m at"
        << " 0.5 s, " << dy1 << " m at 1 s; |xi| " << xiMag << " m, F_t/k_t "
        << Ft/1e3 << " m; relative velocity " << dv << " m/s\n";
    EXPECT_NEAR(xiMag, Ft/1e3, 1e-6*Ft/1e3);
    EXPECT_LT(std::abs(dy1 - dy0), 1e-8);
    EXPECT_LT(dv, 1e-9);
    EXPECT_GT(-dy1, xiMag);
    EXPECT_LT(-dy1 - xiMag, 1e-5);

    const std::vector<pairState> paper = loadedPair
    (
        "tsStickPaper", "friction { Kf 1e5; muS 0.4; muD 0.3; }", 0.2, 1
    );
    const pairState& p0 = at(paper, 0.5);
    const pairState& p1 = paper.back();
    const double py0 = p0.x[1].y() - p0.x[0].y();
    const double py1 = p1.x[1].y() - p1.x[0].y();
    std::cout << "    Eq. (5.6) with K_f h = 50 kg/s: relative displacement "
        << py0 << " m at 0.5 s, " << py1 << " m at 1 s, relative velocity "
        << p1.U[1].y() - p1.U[0].y() << " m/s (F/(K_f h) = 4e-3 m/s)\n";
    EXPECT_GT(std::abs(py1 - py0), 1e-3) << "the paper's law held";
}


// Slip: the tangential load 0.5 N is above mu_s fn = 0.4 N; the pair
// slides. At t = 0.1 s (the normal oscillation damped out) the contact
// force on a, m dU_a/dt minus the load (central difference over two fluid
// steps), has a tangential part mu_d = 0.3 times its normal part, to
// 1e-3 (measured 0.299994: fn 0.959 N, the normal tilted by the slide,
// sliding at 0.085 m/s).
TEST(tangentialSpringCloud, slipAboveTheCoulombLimitAtTheDynamicForce)
{
    const std::vector<pairState> states = loadedPair
    (
        "tsSlip",
        "friction { model tangentialSpring; kt 1e3; etat 20; muS 0.4;"
        " muD 0.3; }",
        0.5, 0.12
    );
    std::size_t k = 0;
    while (states[k].t < 0.1 - 1e-9)
    {
        ++k;
    }
    ASSERT_LT(k + 1, states.size());
    const double dt = states[k + 1].t - states[k].t;
    const Foam::vector a((states[k + 1].U[0] - states[k - 1].U[0])/(2*dt));
    const Foam::vector Fc(mass*a - Foam::vector(1, 0.5, 0));
    const Foam::vector n(normal(states[k]));
    const double fn = -(Fc & n);
    const double ft = Foam::mag(Fc - (Fc & n)*n);
    const double slide = states[k].U[0].y() - states[k].U[1].y();
    std::cout << "    at t = " << states[k].t << ": normal force " << fn
        << " N, friction " << ft << " N, ratio " << ft/fn << " (mu_d 0.3),"
        << " sliding at " << slide << " m/s\n";
    EXPECT_GT(slide, 0.01) << "not sliding";
    EXPECT_NEAR(ft/fn, 0.3, 1e-3);
}


// ************************************************************************* //
