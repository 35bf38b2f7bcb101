/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    The spring-dashpot contact law (springDashpotPairLaw.H,
    kernels/springDashpotContact.H) through the whole cloud: a head-on
    collision of two particles of unequal mass, stepped with evolve(),
    against the closed forms of the damped oscillator the overlap obeys.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include "emParticleCloud.H"
#include "springDashpotContact.H"
#include <cmath>
#include <sstream>

using namespace emptest;

namespace
{

typedef std::pair<std::string, std::string> foamFile;

const double pi = 3.14159265358979323846;

//- Particle a (id 0) and b (id 1): radii, density, velocities along x
const double radiusA = 0.05, radiusB = 0.04, rho = 1000;
const double speedA = 0.1, speedB = -0.1;

//- Spring stiffness [N/m] and particle sub-step [s]
const double kn = 500, h = 2e-4;

double mass(const double R)
{
    return rho*4.0/3.0*pi*R*R*R;
}

std::string str(const double x)
{
    std::ostringstream os;
    os.precision(17);
    os << x;
    return os.str();
}


//- What one collision gave
struct collision
{
    //- Separation over approach speed (v_b - v_a)_after/(v_a - v_b)_before
    double e;

    //- Largest |P(t) - P(0)| over the steps [kg m/s]
    double momentumError;

    //- Kinetic energy after/before - 1
    double energyChange;

    //- Number of steps that end with the particles overlapping, and the
    //  first and last of them (1 the first step)
    int nContactSteps, firstContact, lastContact;

    //- Least distance between the surfaces (negative: overlap) [m]
    double minGap;
};


//- Run the head-on collision of a (at x = 0.9) and b, gap 0.01013 m
//  between the surfaces (first touch after 253.25 sub-steps), no drag, a
//  frozen fluid, phi 0.5, the given restitution coefficient and particle
//  sub-steps per fluid step (fluid step nSub*h)
collision collide(const std::string& name, const double e, const int nSub)
{
    const double dt = nSub*h;
    const double xb = 0.9 + radiusA + radiusB + 0.01013;
    testCase tc
    (
        name,
        withStillFluid
        ({
            {"system/controlDict", {"dictionary",
                "application emParticleFoam; startFrom startTime;"
                " startTime 0;\nstopAt endTime; endTime 0.16; deltaT "
              + str(dt) + ";\nwriteControl timeStep; writeInterval 100000;"
                " writeFormat ascii;\nwritePrecision 17; timeFormat general;"
                " timePrecision 10;\nrunTimeModifiable false;\n"}},
            {"constant/emCloudProperties", {"dictionary",
                cloudProperties
                (
                    "dynamic",
                    "{ position (0.9 0.5 0.5); U (" + str(speedA) + " 0 0); }\n"
                    "{ position (" + str(xb) + " 0.5 0.5); U (" + str(speedB)
                  + " 0 0); radius " + str(radiusB) + "; }",
                    "walls { type rebound; e 1; }",
                    "radius " + str(radiusA) + "; density " + str(rho)
                  + "; charge 0; gamma 0; species 1;"
                )
              + "integration { phi 0.5; tolerance 1e-14; maxIterations 100;"
                " subSteps " + std::to_string(nSub) + "; }\n"
                "forces {}\n"
                "pairInteractions { contact { model springDashpot; kn "
              + str(kn) + "; e " + str(e) + "; } }\n"}}
        })
    );
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);

    const double ma = mass(radiusA), mb = mass(radiusB);
    const Foam::vector P0(ma*speedA + mb*speedB, 0, 0);
    const double E0 = 0.5*ma*speedA*speedA + 0.5*mb*speedB*speedB;

    collision result{0, 0, 0, 0, 0, 0, 1};
    int step = 0;
    while (c.runTime.loop())
    {
        ++step;
        c.fluid.solve();
        cloud.evolve();
        Foam::vector P(Foam::Zero);
        Foam::point x[2];
        for (const Foam::emParticle& p : cloud)
        {
            P += p.mass()*p.U();
            x[p.id()] = p.r();
        }
        result.momentumError =
            std::max(result.momentumError, double(Foam::mag(P - P0)));
        const double gap = Foam::mag(x[1] - x[0]) - (radiusA + radiusB);
        result.minGap = std::min(result.minGap, gap);
        if (gap < 0)
        {
            if (result.nContactSteps++ == 0)
            {
                result.firstContact = step;
            }
            result.lastContact = step;
        }
    }

    Foam::vector U[2];
    double E = 0;
    for (const Foam::emParticle& p : cloud)
    {
        U[p.id()] = p.U();
        E += 0.5*p.mass()*Foam::magSqr(p.U());
    }
    result.e = (U[1].x() - U[0].x())/(speedA - speedB);
    result.energyChange = E/E0 - 1;
    return result;
}

//- The run's numbers, for the log
void print(const std::string& what, const collision& c, const double tc)
{
    std::cout << "    " << what << ": e measured " << c.e
        << ", kinetic energy after/before - 1 = " << c.energyChange
        << ", momentum error " << c.momentumError << " kg m/s, contact"
        << " steps " << c.firstContact << " to " << c.lastContact << " ("
        << c.nContactSteps << ", t_c/h = " << tc/h << "), least gap "
        << c.minGap << " m\n";
}

} // End anonymous namespace


// Spring-dashpot contact through the cloud: a (R 0.05 m) and b (R 0.04 m),
// rho 1000 kg/m^3, m_eff = m_a m_b/(m_a + m_b) = 0.1773 kg, approach at
// 0.2 m/s along x, k_n = 500 N/m, e = 0.5, no drag, phi 0.5, sub-step
// h = 2e-4 s. The overlap is a damped oscillator: the pair separates at e
// times the approach speed after t_c = sqrt((pi^2 + ln^2 e) m_eff/k_n) =
// 0.0606 s = 303 h (doc/physics.md Sec. 5, springDashpotContact.H).
//  - e: the trapezoidal rule is second order for the oscillator (and
//    exact in energy without damping), but the dashpot force jumps by
//    eta_n u at first touch (and back at release) inside a step: a
//    first-order error, of order 2 zeta omega_n h = 4.6e-3 at most.
//    Measured e - 0.5 = -1.94e-4 (a separate model of the scheme in
//    double precision gives the same); tolerance 6e-4, about 3 times
//    that.
//  - momentum: the pair force is antisymmetric bit for bit, so the total
//    momentum (|P| = 0.0255 kg m/s) changes only by the round-off of the
//    velocities, a random walk of ~eps |m v| = 6e-18 kg m/s per step:
//    measured 5.2e-17 (and 3.8e-17 with 4 sub-steps per fluid step),
//    tolerance 1e-15 kg m/s.
//  - duration: the steps that end in overlap are one run whose length N h
//    is t_c to within one step (where in its step contact begins and
//    ends); the integrator's phase error (omega h)^2/12 ~ 4e-6 t_c is
//    smaller: measured N = 303 for t_c/h = 302.91, tolerance h + 1e-4 t_c.
TEST(springDashpot, headOnRestitutionThroughTheCloud)
{
    const double e = 0.5;
    const double meff = emp::effectiveMass(mass(radiusA), mass(radiusB));
    const double tc = emp::springDashpotContactDuration(kn, e, meff);
    ASSERT_GT(tc/h, 200);

    const collision c = collide("springDashpotE05", e, 1);
    print("e = 0.5", c, tc);

    EXPECT_LT(c.minGap, 0);
    EXPECT_NEAR(c.e, e, 6e-4);
    EXPECT_LT(c.momentumError, 1e-15);
    EXPECT_EQ(c.nContactSteps, c.lastContact - c.firstContact + 1);
    EXPECT_NEAR(c.nContactSteps*h, tc, h + 1e-4*tc);

    // The pair forces over 4 sub-steps per fluid step conserve momentum too
    const collision sub = collide("springDashpotE05sub", e, 4);
    print("e = 0.5, 4 sub-steps", sub, tc);
    EXPECT_LT(sub.minGap, 0);
    EXPECT_LT(sub.momentumError, 1e-15);
}


// e = 1: no damping, the force k_n delta is continuous (only its slope
// jumps at touch and release), so the trapezoidal rule, which conserves a
// linear oscillator's energy exactly, leaves an error of second order in
// omega h from the two kinks. Measured E_after/E_before - 1 = -1.42e-5
// (no energy gained): tolerance 4.5e-5, about 3 times that; the
// separation over approach speed 1 - 7.9e-6, tolerance 2.5e-5. Momentum
// and duration (N = 296 for t_c/h = 295.80) as for e = 0.5.
TEST(springDashpot, elasticCollisionConservesEnergy)
{
    const double meff = emp::effectiveMass(mass(radiusA), mass(radiusB));
    const double tc = emp::springDashpotContactDuration(kn, 1, meff);
    ASSERT_GT(tc/h, 200);

    const collision c = collide("springDashpotE1", 1, 1);
    print("e = 1", c, tc);

    EXPECT_LT(c.minGap, 0);
    EXPECT_LT(std::abs(c.energyChange), 4.5e-5);
    EXPECT_NEAR(c.e, 1, 2.5e-5);
    EXPECT_LT(c.momentumError, 1e-15);
    EXPECT_EQ(c.nContactSteps, c.lastContact - c.firstContact + 1);
    EXPECT_NEAR(c.nContactSteps*h, tc, h + 1e-4*tc);
}


// The contact's onset is implicit: the step that carries the pair into
// contact must see the pair force at its end (phiSchemeMotion iterates at
// least twice with pair forces). Taken explicitly, as the iteration did
// when it stopped after one iterate in free flight, e - 0.5 was +9.7e-4
// (+2.14e-3 with 4 sub-steps of the same h) and the elastic collision
// gained energy (+6.2e-5). Converged: e - 0.5 = -1.94e-4, the same with 4
// sub-steps of the same h to round-off (the sub-steps are the same
// trapezoidal steps), and E_after/E_before - 1 = -1.42e-5 at e = 1;
// tolerances about 3 times those.
TEST(springDashpot, contactOnsetIsImplicit)
{
    const collision c = collide("springDashpotOnset", 0.5, 1);
    const collision sub = collide("springDashpotOnsetSub", 0.5, 4);
    const collision elastic = collide("springDashpotOnsetE1", 1, 1);
    EXPECT_NEAR(c.e, 0.5, 6e-4);
    EXPECT_NEAR(sub.e, c.e, 1e-10);
    EXPECT_LT(std::abs(elastic.energyChange), 4.5e-5);
}


// ************************************************************************* //
