/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Contact walls (wallInteraction.H) through the whole cloud: a particle
    driven onto a wall by a constant force rebounds with its surface at
    the wall, to the contact law's closed-form overlap, with the law's
    restitution; on an axis-aligned floor, at a vertex shared by four
    coplanar faces (one contact, not four), on an inclined floor and into
    the concave edge of two walls (one contact per wall).

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include "emParticleCloud.H"
#include "springDashpotContact.H"
#include <cmath>
#include <sstream>
#include <vector>

using namespace emptest;

namespace
{

const double pi = 3.14159265358979323846;

//- Particle: radius, density (m = 0.5236 kg), approach speed; the
//  constant force per unit mass along the approach, from Q/m = 0.01 C/kg
//  in E = 1 V/m
const double R = 0.05, rho = 1000, u0 = 0.1, g = 0.01;

//- Sub-step [s]: the spring-dashpot contact (kn 1e4) lasts 114 of them
const double h = 2e-4;

std::string str(const double x)
{
    std::ostringstream os;
    os.precision(17);
    os << x;
    return os.str();
}

std::string vec(const Foam::vector& v)
{
    return "(" + str(v.x()) + ' ' + str(v.y()) + ' ' + str(v.z()) + ")";
}

//- A plane of the wall: a point and the unit normal into the domain
struct plane
{
    Foam::point p;
    Foam::vector n;
};

//- What the particle did at one wall plane
struct impact
{
    //- Normal velocity into the domain before and after the contact
    double unBefore, unAfter;

    //- Largest overlap R - (distance of the centre to the plane)
    double overlap;

    //- Steps that ended in contact
    int nContact;
};

//- The box of the test case with its floor z = 0 tilted to z = slope y
//  (the cyclic x pair stays a translation)
std::pair<std::string, std::string> tiltedBox(const double slope)
{
    const std::string a = str(slope), b = str(1 + slope);
    return
    {
        "dictionary",
        "scale 1;\nvertices ( (0 0 0) (2 0 0) (2 1 " + a + ") (0 1 " + a
      + ")\n (0 0 1) (2 0 1) (2 1 " + b + ") (0 1 " + b + ") );\n"
        "blocks ( hex (0 1 2 3 4 5 6 7) (10 5 5) simpleGrading (1 1 1) );\n"
        "boundary (\n left { type cyclic; neighbourPatch right;"
        " faces ((0 4 7 3)); }\n right { type cyclic; neighbourPatch left;"
        " faces ((1 2 6 5)); }\n walls { type wall; faces ((0 1 5 4)"
        " (3 7 6 2) (0 3 2 1) (4 5 6 7)); }\n);\n"
    };
}

//- Run a particle from x0 at velocity U0 under the force per unit mass
//  g along 'pull' against contact walls with the given law, to endTime;
//  what it did at each of the planes
std::vector<impact> run
(
    const std::string& name,
    const double slope,
    const Foam::point& x0,
    const Foam::vector& U0,
    const Foam::vector& pull,
    const std::string& law,
    const std::vector<plane>& planes,
    const double endTime
)
{
    const int nSub = 5;
    auto files = stillFluidFiles("1e-2");
    files.insert
    ({
        {"system/blockMeshDict", tiltedBox(slope)},
        {"system/controlDict", controlDictFile(str(endTime), str(nSub*h))},
        {"constant/emCloudProperties", {"dictionary",
            cloudProperties
            (
                "dynamic",
                "{ position " + vec(x0) + "; U " + vec(U0) + "; }",
                "walls { type contact; law { " + law + " } }",
                "radius " + str(R) + "; density " + str(rho)
              + "; specificCharge " + str(g) + "; gamma 0; species 1;"
            )
          + "integration { phi 0.5; tolerance 1e-14; maxIterations 100;"
            " subSteps " + std::to_string(nSub) + "; }\n"
            "forces { lorentz {} }\n"
            "electricField { type uniform; value constant " + vec(pull)
          + "; }\n"}}
    });
    testCase tc(name, files);
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);

    std::vector<impact> result(planes.size(), impact{0, 0, 0, 0});
    std::vector<bool> before(planes.size(), true);
    while (c.runTime.loop())
    {
        c.fluid.solve();
        cloud.evolve();
        EXPECT_EQ(cloud.size(), 1);
        for (const Foam::emParticle& p : cloud)
        {
            for (std::size_t k = 0; k < planes.size(); ++k)
            {
                const double un = p.U() & planes[k].n;
                const double overlap =
                    R - ((p.r() - planes[k].p) & planes[k].n);
                impact& m = result[k];
                if (overlap > 0)
                {
                    ++m.nContact;
                    before[k] = false;
                    m.overlap = std::max(m.overlap, overlap);
                }
                else if (before[k])
                {
                    m.unBefore = un;
                }
                else if (m.unAfter == 0)
                {
                    m.unAfter = un;
                }
            }
        }
    }
    for (std::size_t k = 0; k < planes.size(); ++k)
    {
        std::cout << "    " << name << " plane " << k << ": normal velocity "
            << result[k].unBefore << " -> " << result[k].unAfter
            << ", e = " << -result[k].unAfter/result[k].unBefore
            << ", largest overlap " << result[k].overlap << " m in "
            << result[k].nContact << " steps\n";
    }
    return result;
}


//- The spring-dashpot's largest overlap from first touch at speed u:
//  (u/omega_n) exp(-zeta acos(zeta)/sqrt(1 - zeta^2)) (m_eff = m)
double springDashpotOverlap(const double kn, const double e, const double u)
{
    const double m = rho*4.0/3.0*pi*R*R*R;
    const double zeta = emp::springDashpotDampingRatio(e);
    return u/std::sqrt(kn/m)
        *std::exp(-zeta*std::acos(zeta)/std::sqrt(1 - zeta*zeta));
}


//- Hertz's largest overlap at a plane from first touch at speed u:
//  (15 m u^2/(16 E* sqrt(R)))^(2/5)
double hertzOverlap(const double Estar, const double u)
{
    const double m = rho*4.0/3.0*pi*R*R*R;
    return std::pow(15*m*u*u/(16*Estar*std::sqrt(R)), 0.4);
}


//- The approach speed at first touch after a gap s under g
double touchSpeed(const double s)
{
    return std::sqrt(u0*u0 + 2*g*s);
}

} // End anonymous namespace


// A particle (R 0.05 m, 0.524 kg) 0.01 m above the floor, moving down at
// 0.1 m/s under g = 0.01 m/s^2, centred over a vertex that four floor
// faces share. Spring-dashpot kn 1e4 N/m, e 0.9: the overlap is a damped
// oscillator of m_eff = m (the wall's mass infinite), the normal velocity
// leaves at -e times its arrival, the largest overlap is the closed form
// (u/omega_n) exp(-zeta acos(zeta)/sqrt(1 - zeta^2)) = 6.94e-4 m. Were
// the contact counted once per face (four), the overlap would be half.
// Tolerances: e to 2e-3 (the constant force shifts the oscillator by
// m g/k_n = 5e-7 m, 7e-4 of the overlap; velocities sampled at fluid
// steps g dt = 1e-5 m/s apart), the overlap to 1e-2 (the steps sample
// the maximum within (omega h)^2/8 = 1e-4; the force's shift).
TEST(wallContact, springDashpotDropAtAVertexOfFourFaces)
{
    const double e = 0.9, kn = 1e4;
    const std::vector<impact> r = run
    (
        "wallSpringDashpot", 0, Foam::point(1.0, 0.4, R + 0.01),
        Foam::vector(0, 0, -u0), Foam::vector(0, 0, -1),
        "model springDashpot; kn " + str(kn) + "; e " + str(e) + ";",
        {{Foam::point(0, 0, 0), Foam::vector(0, 0, 1)}}, 0.25
    );
    const double u = touchSpeed(0.01);
    EXPECT_NEAR(-r[0].unAfter/r[0].unBefore, e, 2e-3);
    EXPECT_NEAR(r[0].overlap, springDashpotOverlap(kn, e, u), 1e-2*r[0].overlap);
    EXPECT_GT(r[0].nContact, 0);
}


// The same drop with Hertz's law, E* = 4e6 Pa: elastic, so e = 1 (the
// constant force is conservative: the particle leaves the floor with the
// speed it arrived with); the largest overlap at a plane is
// (15 m u^2/(16 E* sqrt(R)))^(2/5) = 5.0e-4 m (R* = R). Tolerances: e to
// 1e-3, the overlap to 1e-2 (as above).
TEST(wallContact, hertzDropIsElastic)
{
    const double Estar = 4e6;
    const std::vector<impact> r = run
    (
        "wallHertz", 0, Foam::point(1.1, 0.5, R + 0.01),
        Foam::vector(0, 0, -u0), Foam::vector(0, 0, -1),
        "model Hertz; Estar " + str(Estar) + ";",
        {{Foam::point(0, 0, 0), Foam::vector(0, 0, 1)}}, 0.25
    );
    EXPECT_NEAR(-r[0].unAfter/r[0].unBefore, 1, 1e-3);
    EXPECT_NEAR
    (
        r[0].overlap, hertzOverlap(Estar, touchSpeed(0.01)), 1e-2*r[0].overlap
    );
}


// An inclined floor, z = 0.3 y (blockMesh, the faces not axis-aligned):
// the particle approaches along its normal under a force along it, at the
// floor vertex (1, 0.4, 0.12): the same restitution and overlap as on the
// flat floor, to the same tolerances.
TEST(wallContact, inclinedFloor)
{
    const double e = 0.9, kn = 1e4, slope = 0.3;
    const Foam::vector n(Foam::vector(0, -slope, 1)/std::sqrt(1 + slope*slope));
    const Foam::point foot(1.0, 0.4, 0.4*slope);
    const std::vector<impact> r = run
    (
        "wallInclined", slope, foot + (R + 0.01)*n, -u0*n, -n,
        "model springDashpot; kn " + str(kn) + "; e " + str(e) + ";",
        {{foot, n}}, 0.25
    );
    EXPECT_NEAR(-r[0].unAfter/r[0].unBefore, e, 2e-3);
    EXPECT_NEAR
    (
        r[0].overlap, springDashpotOverlap(kn, e, touchSpeed(0.01)),
        1e-2*r[0].overlap
    );
}


// Into the concave edge of the floor z = 0 and the side wall y = 0, at
// 45 degrees, no force: the particle touches both walls at once, one
// contact each (two linear oscillators at right angles), so each normal
// velocity leaves at -e times its arrival and each overlap is the closed
// form for the normal speed u/sqrt(2). Tolerances as above.
TEST(wallContact, concaveEdgeOfTwoWalls)
{
    const double e = 0.9, kn = 1e4, a = R + 0.01;
    const double un = u0/std::sqrt(2.0);
    const std::vector<impact> r = run
    (
        "wallEdge", 0, Foam::point(1.05, a, a), Foam::vector(0, -un, -un),
        Foam::vector(0, 0, 0),
        "model springDashpot; kn " + str(kn) + "; e " + str(e) + ";",
        {
            {Foam::point(0, 0, 0), Foam::vector(0, 0, 1)},
            {Foam::point(0, 0, 0), Foam::vector(0, 1, 0)}
        },
        0.25
    );
    for (const impact& m : r)
    {
        EXPECT_NEAR(-m.unAfter/m.unBefore, e, 2e-3);
        EXPECT_NEAR
        (
            m.overlap, springDashpotOverlap(kn, e, un), 1e-2*m.overlap
        );
    }
}


// 'type stick; at surface;': the particle of the drops above, 0.01 m
// above the floor at 0.1 m/s under g = 0.01 m/s^2, deposits at the end of
// the step in which its surface first touches the floor, t_touch =
// (sqrt(u0^2 + 2 g s) - u0)/g = 0.0995 s (dt 1e-3; at its centre it would
// reach the floor only at 0.55 s): the cloud loses it in the step that
// ends in [t_touch, t_touch + dt], and the floor has one deposit of its
// mass, on one face.
TEST(wallContact, stickAtTheSurface)
{
    auto files = stillFluidFiles("1e-2");
    files.insert
    ({
        {"system/controlDict", controlDictFile("0.2", "1e-3")},
        {"constant/emCloudProperties", {"dictionary",
            cloudProperties
            (
                "dynamic",
                "{ position (1.1 0.5 " + str(R + 0.01) + "); U (0 0 -0.1); }",
                "walls { type stick; at surface; }",
                "radius " + str(R) + "; density " + str(rho)
              + "; specificCharge " + str(g) + "; gamma 0; species 1;"
            )
          + "integration { phi 0.5; tolerance 1e-14; maxIterations 100; }\n"
            "forces { lorentz {} }\n"
            "electricField { type uniform; value constant (0 0 -1); }\n"}}
    });
    testCase tc("wallStickAtSurface", files);
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);
    double tGone = -1;
    while (c.runTime.loop())
    {
        c.fluid.solve();
        cloud.evolve();
        if (cloud.size() == 0 && tGone < 0)
        {
            tGone = c.runTime.value();
        }
    }
    const double tTouch = (touchSpeed(0.01) - u0)/g;
    std::cout << "    deposited at t = " << tGone << " s (touch at " << tTouch
        << " s)\n";
    EXPECT_GE(tGone, tTouch);
    EXPECT_LE(tGone, tTouch + 1e-3 + 1e-12);
    EXPECT_EQ(cloud.patchInteraction().nDeposited(), 1);
}


// A particle at 10 m/s, 0.01 m from the floor, at dt 0.01 s: the first
// iterate of the first step puts its centre 0.09 m behind the wall. That
// iterate fails (no field is taken there in an accepted step): the step
// is rejected and retried with a smaller dt until the particle iteration
// converges (restarts counted in the time series), and the particle
// leaves the floor upwards, no faster than it came and no slower than
// e = 0.9 allows less a tenth: the steps the control chose, about 1e-3 s,
// resolve the 2.3e-3 s contact coarsely (omega h about 1.4; measured
// 9.44 m/s, 30 restarts in 15 steps).
TEST(wallContact, centreBehindTheWallRejectsTheStep)
{
    auto files = stillFluidFiles("1e-2");
    files.insert
    ({
        {"system/controlDict", controlDictFile("0.05", "0.01")},
        {"system/fvSolution", fvSolutionFile("")},
        {"constant/emCloudProperties", {"dictionary",
            cloudProperties
            (
                "dynamic",
                "{ position (1.1 0.5 " + str(R + 0.01) + "); U (0 0 -10); }",
                "walls { type contact; law { model springDashpot; kn 1e6;"
                " e 0.9; } }",
                "radius " + str(R) + "; density " + str(rho)
              + "; charge 0; gamma 0; species 1;"
            )
          + "integration { phi 0.5; tolerance 1e-12; maxIterations 50; }\n"
            "forces {}\n"}}
    });
    testCase tc("wallCrossing", files);
    ASSERT_EQ(runInCase(tc.dir(), "emParticleFoam"), 0)
        << fileText(tc.dir()/"log.test");
    const auto rows = timeSeries(tc.dir());
    ASSERT_FALSE(rows.empty());
    double restarts = 0;
    for (const auto& row : rows)
    {
        restarts += row[4];
        EXPECT_EQ(row[17], 1);
    }
    const double vz = rows.back()[7];
    std::cout << "    " << rows.size() << " steps, " << restarts
        << " restarts, final vz " << vz << " m/s, first dt " << rows[0][1]
        << "\n";
    EXPECT_GE(restarts, 1);
    EXPECT_NE
    (
        fileText(tc.dir()/"log.test").find("behind a contact wall"),
        std::string::npos
    ) << "the steps were not rejected for the centre behind the wall";
    EXPECT_GT(vz, 0.9*9);
    EXPECT_LT(vz, 10);
}


// ************************************************************************* //


// The shortcut of an exact first iterate (phiSchemeMotion::exactIterate):
// with Stokes drag and the Lorentz force in uniform steady fields, and no
// pair forces or contact walls, a particle's first iterate is its fixed
// point, so the iteration ends there (and F(t) is held from the step
// before). A contact wall makes the full iteration run (its first iterate
// is never taken as converged) and every F(t) be linearized; out of the
// particle's reach it adds no force. So a particle gyrating in the middle
// of the box (B (0 0 2) T, E (0.01 0 0) V/m, 5 sub-steps) in a fluid at
// rest must follow the same path to the last bit with rebound walls (the
// shortcut) and with contact walls (the iteration): a skipped iterate or
// a wrong force would differ by a step's change, ~1e-4 m/s. Also with E
// growing in time (F(t) and F(t + h) differ; none held).
TEST(wallContact, anExactFirstIterateEndsTheIteration)
{
    const auto path = [](const std::string& name, const std::string& walls,
        const std::string& E)
    {
        auto files = stillFluidFiles("1e-2");
        files.insert
        ({
            {"system/blockMeshDict", tiltedBox(0)},
            {"system/controlDict", controlDictFile("0.2", "0.01")},
            {"constant/emCloudProperties", {"dictionary",
                cloudProperties
                (
                    "dynamic",
                    "{ position (1 0.5 0.5); U (0.01 0.02 0.005); }",
                    walls,
                    "radius " + str(R) + "; density " + str(rho)
                  + "; specificCharge " + str(g) + "; gamma 0; species 1;"
                )
              + "integration { phi 0.5; tolerance 1e-12; maxIterations 50;"
                " subSteps 5; }\n"
                "forces { lorentz {} drag { law Stokes; } }\n"
                "fluidVelocity { interpolation cell; }\n"
                "electricField { type uniform; value " + E + "; }\n"
                "magneticField { type uniform; value constant (0 0 2); }\n"}}
        });
        testCase tc(name, files);
        foamCase c(tc.dir());
        Foam::emParticleCloud cloud(c.fluid);
        std::vector<Foam::vector> states;
        while (c.runTime.loop())
        {
            c.fluid.solve();
            cloud.evolve();
            for (const Foam::emParticle& p : cloud)
            {
                states.push_back(p.r());
                states.push_back(p.U());
            }
        }
        return states;
    };
    for
    (
        const std::string E
      : {"constant (0.01 0 0)", "table ((0 (0.01 0 0)) (1 (0.5 0 0)))"}
    )
    {
        const bool steady = E.find("table") == std::string::npos;
        const std::string tag(steady ? "Steady" : "InTime");
        const std::vector<Foam::vector> exact =
            path("exactIterate" + tag, "walls { type rebound; e 1; }", E);
        const std::vector<Foam::vector> iterated = path
        (
            "iteratedToTheEnd" + tag,
            "walls { type contact; law { model springDashpot; kn 1e4;"
            " e 0.9; } }",
            E
        );
        ASSERT_EQ(exact.size(), 40u) << E;
        ASSERT_EQ(iterated.size(), exact.size()) << E;
        for (std::size_t k = 0; k < exact.size(); ++k)
        {
            for (Foam::direction d = 0; d < 3; ++d)
            {
                EXPECT_EQ(exact[k][d], iterated[k][d])
                    << E << ", entry " << k;
            }
        }
        // It moved: the comparison is not of a particle at rest
        EXPECT_GT(Foam::mag(exact[38] - Foam::point(1, 0.5, 0.5)), 1e-3);
    }
}
