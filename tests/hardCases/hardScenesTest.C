/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Hard scenes, one table row each, replayed through the real solver by
    one harness (as LAMMPS's force-style tests replay their data files).
    Every row checks what any scene must keep: exit status 0, no NaN or
    Inf in the time series, the particle count, and a bound on every
    particle velocity component that follows from energy (stated per row);
    rows with a closed form also check the final speed against it, and the
    gyration rows the position and velocity at every step against the
    closed form of the motion (the turning direction and the phase).

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include <cmath>
#include <complex>
#include <functional>
#include <sstream>

using namespace emptest;

namespace
{

//- Columns of timeSeries.dat (0-based)
const int colUmean = 5, colUmin = 8, colUmax = 11, colN = 17;

struct scene
{
    std::string name;
    std::string endTime, deltaT;

    //- fvSolution's staggered dictionary (empty: sequential coupling)
    std::string staggered;

    //- Particle list, their defaults, and the rest of emCloudProperties
    std::string particles, defaults, cloud;

    //- Particles expected throughout
    double count;

    //- Bound on |U_i| of every particle at every step, from energy
    double speedBound;

    //- Closed form of the final speed of particle 0 (a single-particle
    //  scene), and its tolerance; negative: none
    double finalSpeed, finalTol;

    //- The walls' patch interaction (empty: rebound, e = 1)
    std::string walls;

    //- Closed form (x y z Ux Uy Uz) of particle 0 after n steps of
    //  deltaT (the cloud writes trajectories every step), and the
    //  tolerances of position and velocity; empty: none
    std::function<std::vector<double>(long n)> closedForm;
    double positionTol, velocityTol;

    //- Scenes of equal masses without an energy source, that write
    //  trajectories every step: the total kinetic energy may exceed the
    //  initial one by at most this fraction; 0 (as left out): not checked
    double kineticGain;
};

std::string str(const double x)
{
    std::ostringstream os;
    os.precision(17);
    os << x;
    return os.str();
}

const std::string charged =
    "radius 1e-3; density 5000; specificCharge 1; gamma 0; species 1;";

//- The motion of the gyration rows in the plane across B = B e3, as
//  complex numbers z = x + i y, w = Ux + i Uy. Newton's law with the
//  Lorentz force and Stokes drag, m dv/dt = Q v x B - (m/tau_p) v, is
//  dw/dt = lambda w with lambda = -1/tau_p - i omega, omega = Q B/m: the
//  velocity turns clockwise about B for Q B > 0 (Eq. 2.5: v0 e1 goes
//  towards -e2) while it decays, w(t) = w0 exp(lambda t), z(t) = z0 +
//  w0 (exp(lambda t) - 1)/lambda. The exponential step is exact for it.
//  The trapezoidal step (phi 0.5) multiplies w by g = (1 + lambda h/2)/
//  (1 - lambda h/2) per step and moves z by h (w_n + w_n+1)/2, so after
//  n steps w0 g^n and z0 + w0 (g^n - 1)/lambda: the same turning
//  direction, arg g = -2 atan(omega h/2) per step without drag (the
//  Cayley rotation) instead of -omega h
std::vector<double> gyrationClosedForm
(
    const long n,
    const double h,
    const double omega,
    const double rate,
    const bool trapezoidal
)
{
    typedef std::complex<double> complex;
    const complex lambda(-rate, -omega);
    const complex growth =
        trapezoidal
      ? std::pow((1.0 + 0.5*h*lambda)/(1.0 - 0.5*h*lambda), double(n))
      : std::exp(lambda*(double(n)*h));
    const complex w0(0.01, 0), z0(1, 0.5);
    const complex w = w0*growth;
    const complex z = z0 + w0*(growth - 1.0)/lambda;
    return {z.real(), z.imag(), 0.5, w.real(), w.imag(), 0};
}


//- A particle of Q/m = 1 C/kg at v = 0.01 m/s across B = omegaDt/dt
//  along z, dt = 0.1 s, 10 steps, the phi-scheme (phi 0.5) or the
//  exponential step, with or without Stokes drag in still water
//  (tau_p = 1.11 s)
scene gyration
(
    const double omegaDt,
    const bool drag,
    const std::string& scheme = "phi"
)
{
    const double dt = 0.1;
    const std::string B = str(omegaDt/dt);
    std::ostringstream name;
    name << (drag ? "gyrationStokes_" : "gyration_") << scheme << '_'
        << omegaDt;
    std::string tag = name.str();
    for (char& c : tag)
    {
        if (c == '.' || c == '+')
        {
            c = 'p';
        }
    }
    // Stokes: 1/tau_p = 9 mu/(2 R^2 rho_p) = 0.9 /s
    const double omega = omegaDt/dt, rate = drag ? 0.9 : 0;
    const bool trapezoidal = scheme == "phi";
    return
    {
        tag, "1", "0.1", "",
        "{ position (1 0.5 0.5); U (0.01 0 0); }", charged,
        "integration { "
      + std::string(trapezoidal ? "phi 0.5;" : "scheme exponential;")
      + " tolerance 1e-13; maxIterations 20; }\n"
        "forces { lorentz {} " + std::string(drag ? "drag { law Stokes; }" : "")
      + " }\nmagneticField { type uniform; value constant (0 0 " + B + "); }\n"
        "trajectories { interval 1; }\n",
        1,
        // The Cayley rotation keeps |v| (to round-off eps omega dt, the
        // kernel's stated limit); drag only removes energy
        0.01*(1 + 1e-12*(1 + omegaDt)),
        // Closed form: |v| is kept without drag; with Stokes drag the
        // exponential step is exact, |v| = v0 exp(-t/tau_p), tau_p =
        // 2 R^2 rho_p/(9 mu) = 10/9 s (the phi-scheme only bounds it)
        drag && trapezoidal ? -1 : 0.01*(drag ? std::exp(-0.9) : 1),
        1e-12*(1 + omegaDt),
        "",
        [=](const long n)
        {
            return gyrationClosedForm(n, dt, omega, rate, trapezoidal);
        },
        // The trajectories' 12 digits of x ~ 1 (their last digit 1e-11
        // m, measured departures up to 5e-12 m) and of v (1e-14 m/s),
        // and the step's round-off eps omega dt on v (as above); the
        // gyration radius v0/omega is 1e-7 m to 1e-2 m, a wrong turn
        // moves the particle by up to twice that
        1e-11 + 1e-12*(1 + omegaDt)*0.01/omega,
        1e-14 + 1e-12*(1 + omegaDt)*0.01
    };
}


const std::vector<scene>& scenes()
{
    static const std::vector<scene> table = []
    {
        std::vector<scene> t;
        for (const double omegaDt : {0.1, 10.0, 1e4})
        {
            t.push_back(gyration(omegaDt, false));
            t.push_back(gyration(omegaDt, true));
            t.push_back(gyration(omegaDt, false, "exponential"));
            t.push_back(gyration(omegaDt, true, "exponential"));
        }

        // Two particles started touching (surfaces 0 apart), approaching
        // at 0.1 m/s, the overlap law's Kp raised by 1e6 over the rve's,
        // 50 sub-steps: elastic, so no speed above the initial 0.05
        t.push_back
        ({
            "startedTouching", "0.2", "0.05",
            "staggered { tolerance 1e-3; Kd 10; maxDeltaT 0.05;"
            " minDeltaT 1e-7; }\n",
            "{ position (0.999 0.5 0.5); U (0.05 0 0); }\n"
            "{ position (1.001 0.5 0.5); U (-0.05 0 0); }",
            "radius 1e-3; density 5000; charge 0; gamma 0; species 1;",
            "integration { phi 0.5; tolerance 1e-10; maxIterations 50;"
            " subSteps 50; }\nforces {}\n"
            "pairInteractions { contact { model overlap; Kp 1e4; pp 2; } }\n",
            2, 0.05*(1 + 1e-3), -1, 0
        });

        // Re-entry through the cyclic x pair three times per fluid step:
        // 6 m/s in the 2 m long box, dt 1, no force: the velocity is kept
        // exactly and the particle never lost
        t.push_back
        ({
            "periodicCrossing", "5", "1", "",
            "{ position (1 0.5 0.5); U (6 0 0); }",
            "radius 1e-3; density 5000; charge 0; gamma 0; species 1;",
            "integration { phi 0.5; tolerance 1e-12; maxIterations 20; }\n"
            "forces {}\n",
            1, 6, 6, 0
        });

        // A near-field pair (Eq. 11.1, mass basis, a1 1e3, beta1 2,
        // a2 6.25e-3, beta2 4: balance at d* = 2.5 mm) released at rest
        // 6 mm apart: the attraction drives them close until the
        // repulsive core turns them, 1.5 m/s at d*, every 4 ms. Energy:
        // with V(d) = -w (a1/d - a2/(3 d^3)), w = m^2, each particle's
        // speed is at most sqrt((V(d0) - V(d*))/m)
        {
            const double pi = 3.14159265358979323846;
            const double m = 5000*4.0/3.0*pi*1e-9;
            const double a1 = 1e3, a2 = 6.25e-3, d0 = 6e-3;
            const double dStar = std::sqrt(a2/a1);
            const auto V = [&](const double d)
            {
                return -m*m*(a1/d - a2/(3*d*d*d));
            };
            t.push_back
            ({
                "nearFieldPair", "0.02", "1e-3", "",
                "{ position (0.997 0.5 0.5); U (0 0 0); }\n"
                "{ position (1.003 0.5 0.5); U (0 0 0); }",
                "radius 1e-3; density 5000; charge 0; gamma 0; species 1;",
                "integration { phi 0.5; tolerance 1e-12; maxIterations 50;"
                " subSteps 20; }\nforces {}\n"
                "pairInteractions { contact { model none; } nearField {"
                " basis mass; a1 1e3; beta1 2; a2 6.25e-3; beta2 4;"
                " cutoff 1e-2; } }\n",
                2, std::sqrt((V(d0) - V(dStar))/m)*(1 + 1e-3), -1, 0
            });
        }

        // A 3 x 3 x 3 pack of touching-close spheres (radius 0.05 at
        // spacing 0.1004) moving with alternating velocities into each
        // other: stiff contact, friction and Stokes drag in still fluid,
        // rebound walls at e = 1. Energy: the contact forces derive from
        // a potential (Eq. 5.2 along n_ij, equal and opposite), friction
        // and drag only dissipate, the walls reflect, and at t = 0 no
        // pair touches, so the kinetic energy plus the contact potential
        // never exceeds the initial kinetic energy: with equal masses,
        // sum |v|^2 at every step at most the initial sum, up to the
        // trapezoidal rule's error in the contacts (measured 0; slack
        // 1e-3, as for the restitution of the stiff head-on contact).
        // The speed of one particle follows (it could hold it all):
        // sqrt(27) |v0|, |v0| = 0.05 sqrt(3)
        {
            std::ostringstream ps;
            int k = 0;
            for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
            for (int l = 0; l < 3; ++l, ++k)
            {
                const double s = (k % 2) ? -0.05 : 0.05;
                ps  << "{ position (" << 0.8 + 0.1004*i << ' '
                    << 0.4 + 0.1004*j << ' ' << 0.4 + 0.1004*l << "); U ("
                    << s << ' ' << -s << ' ' << s << "); }\n";
            }
            t.push_back
            ({
                "densePack", "0.5", "0.05",
                "staggered { tolerance 1e-3; Kd 10; maxDeltaT 0.05;"
                " minDeltaT 1e-7; }\n",
                ps.str(),
                "radius 0.05; density 1000; charge 0; gamma 0; species 1;",
                "integration { phi 0.5; tolerance 1e-10; maxIterations 50;"
                " subSteps 20; }\nforces { drag { law Stokes; } }\n"
                "pairInteractions { contact { model overlap; Kp 1e4; pp 2; }"
                " friction { Kf 0.01; muS 0.3; muD 0.2; } }\n"
                "trajectories { interval 1; }\n",
                27, std::sqrt(27.0)*0.05*std::sqrt(3.0), -1, 0, "", {}, 0,
                0, 1e-3
            });
        }
        // A magnetizable particle (R 5 mm, 5000 kg/m^3, gamma -100, so
        // drawn towards stronger field) released at rest 0.2 m from a
        // dipole of 100 A m^2 that lies 0.1 m behind the floor, on its
        // axis; the floor a spring-dashpot contact wall (kn 1e6, e 0.8).
        // Energy: gamma B.B is the potential, the contact only stores or
        // dissipates, so the speed is bounded by sqrt(2 |gamma| (B.B(z_c)
        // - B.B(z_0))/m), z_c the closest the centre gets: the surface at
        // the wall with an overlap below R/2 (the law's largest overlap
        // at the bound's speed is 0.05 R), B.B = (mu0/4pi 2 m_d/r^3)^2 on
        // the axis. At every dt from 1e-3 to 2e-2
        {
            const double pi = 3.14159265358979323846;
            const double R = 5e-3, m = 5000*4.0/3.0*pi*R*R*R, gamma = 100;
            const auto BB = [](const double r)
            {
                const double B = 1e-7*2*100/(r*r*r);
                return B*B;
            };
            const double bound =
                std::sqrt(2*gamma*(BB(0.1 + R/2) - BB(0.2))/m);
            for (const std::string dt : {"1e-3", "5e-3", "1e-2", "2e-2"})
            {
                std::string tag = "dipoleWall_dt" + dt;
                for (char& c : tag)
                {
                    if (c == '-')
                    {
                        c = 'm';
                    }
                }
                t.push_back
                ({
                    tag, "0.3", dt, "",
                    "{ position (1 0.5 0.1); U (0 0 0); }",
                    "radius 5e-3; density 5000; charge 0; gamma -100;"
                    " species 1;",
                    "integration { phi 0.5; tolerance 1e-10;"
                    " maxIterations 50; }\nforces { magnetization {} }\n"
                    "magneticField { type dipole; moment (0 0 100);"
                    " origin (1 0.5 -0.1); }\n",
                    1, bound, -1, 0,
                    "walls { type contact; law { model springDashpot;"
                    " kn 1e6; e 0.8; } }"
                });
            }
        }
        return t;
    }();
    return table;
}

} // End anonymous namespace


class hardScene : public testing::TestWithParam<scene> {};

TEST_P(hardScene, staysBounded)
{
    const scene& s = GetParam();
    testCase tc
    (
        s.name,
        {
            {"system/controlDict", {"dictionary",
                "application emParticleFoam; startFrom startTime;"
                " startTime 0;\nstopAt endTime; endTime " + s.endTime
              + "; deltaT " + s.deltaT + ";\nwriteControl adjustableRunTime;"
                " writeInterval " + s.endTime + ";\nwriteFormat ascii;"
                " writePrecision 17; timeFormat general;\ntimePrecision 10;"
                " runTimeModifiable false;\n"}},
            {"system/fvSolution", {"dictionary",
                "solvers { p { solver PCG; preconditioner DIC;"
                " tolerance 1e-12; relTol 0; } pFinal { $p; } }\n"
                "PISO { momentumPredictor no; nCorrectors 2;"
                " nNonOrthogonalCorrectors 0; pRefCell 0; pRefValue 0; }\n"
              + s.staggered}},
            {"constant/transportProperties", {"dictionary",
                "nu 1e-6; rho 1000; flow prescribed;\n"}},
            {"0/U", {"volVectorField",
                "dimensions [0 1 -1 0 0 0 0];\n"
                "internalField uniform (0 0 0);\nboundaryField {"
                " left { type cyclic; } right { type cyclic; }"
                " walls { type slip; } }"}},
            {"constant/emCloudProperties", {"dictionary",
                cloudProperties
                (
                    "dynamic", s.particles,
                    s.walls.empty() ? "walls { type rebound; e 1; }" : s.walls,
                    s.defaults
                )
              + s.cloud}}
        }
    );
    ASSERT_EQ(runInCase(tc.dir(), "emParticleFoam"), 0)
        << fileText(tc.dir()/"log.test");
    const auto rows = timeSeries(tc.dir());
    ASSERT_FALSE(rows.empty());
    double largest = 0;
    for (const auto& row : rows)
    {
        for (const double x : row)
        {
            ASSERT_TRUE(std::isfinite(x)) << "t = " << row[0];
        }
        EXPECT_EQ(row[colN], s.count) << "t = " << row[0];
        for (int c = 0; c < 3; ++c)
        {
            largest = std::max
            (
                largest,
                std::max(std::abs(row[colUmin + c]), std::abs(row[colUmax + c]))
            );
        }
    }
    if (s.kineticGain > 0)
    {
        // sum |v|^2 per written time (keys: t in ps)
        std::map<long, double> sum;
        for (const auto& p : trajectories(tc.dir(), 1e-12))
        {
            const std::vector<double>& v = p.second;
            sum[p.first.first] += v[3]*v[3] + v[4]*v[4] + v[5]*v[5];
        }
        ASSERT_EQ(sum.size(), rows.size() + 1);
        const double initial = sum.begin()->second;
        double gain = 0;
        for (const auto& e : sum)
        {
            gain = std::max(gain, e.second/initial - 1);
            EXPECT_LE(e.second, (1 + s.kineticGain)*initial)
                << "t = " << 1e-12*e.first;
        }
        std::cout << "    " << s.name << ": largest kinetic energy over"
            << " the initial 1 + " << gain << ", final "
            << sum.rbegin()->second/initial << '\n';
    }
    std::cout << "    " << s.name << ": largest velocity component "
        << largest << " m/s, bound " << s.speedBound << ", " << rows.size()
        << " steps\n";
    EXPECT_LE(largest, s.speedBound);
    if (s.finalSpeed >= 0)
    {
        const auto& last = rows.back();
        const double speed = std::sqrt
        (
            last[colUmean]*last[colUmean]
          + last[colUmean + 1]*last[colUmean + 1]
          + last[colUmean + 2]*last[colUmean + 2]
        );
        EXPECT_NEAR(speed, s.finalSpeed, s.finalTol*s.finalSpeed);
    }
    if (s.closedForm)
    {
        const auto steps = trajectories(tc.dir(), std::stod(s.deltaT));
        EXPECT_EQ(steps.size(), rows.size() + 1);
        double dx = 0, dU = 0;
        for (const auto& step : steps)
        {
            ASSERT_EQ(step.first.second, 0);
            const std::vector<double> exact = s.closedForm(step.first.first);
            for (int c = 0; c < 3; ++c)
            {
                dx = std::max(dx, std::abs(step.second[c] - exact[c]));
                dU = std::max
                (
                    dU,
                    std::abs(step.second[3 + c] - exact[3 + c])
                );
                EXPECT_NEAR(step.second[c], exact[c], s.positionTol)
                    << "x_" << c << " after " << step.first.first
                    << " steps";
                EXPECT_NEAR(step.second[3 + c], exact[3 + c], s.velocityTol)
                    << "U_" << c << " after " << step.first.first
                    << " steps";
            }
        }
        std::cout << "    " << s.name << ": largest departure from the"
            << " closed form " << dx << " m, " << dU << " m/s\n";
    }
}

INSTANTIATE_TEST_SUITE_P
(
    table,
    hardScene,
    testing::ValuesIn(scenes()),
    [](const testing::TestParamInfo<scene>& info)
    {
        return info.param.name;
    }
);


// ************************************************************************* //
