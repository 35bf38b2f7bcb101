/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    The forces, fields and integrator wired through the OpenFOAM cloud
    (the kernels have their own tests in tests/kernels): closed-form
    trajectories of doc/physics.md Sec. 1 and 4 in a prescribed flow,
    magnetization against a finite difference of the field, volField
    against the analytic field it samples, opt-in construction of effects,
    and the reinsert patch.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include "emParticleCloud.H"
#include "externalField.H"
#include "externalFields.H"
#include "particleCells.H"
#include "fixedValueFvPatchFields.H"
#include <unsupported/Eigen/MatrixFunctions>
#include <cmath>

using namespace emptest;

namespace
{

typedef std::pair<std::string, std::string> foamFile;

const double pi = 3.14159265358979323846;

foamFile controlDict(const std::string& endTime, const std::string& deltaT)
{
    return
    {
        "dictionary",
        "application emParticleFoam; startFrom startTime; startTime 0;\n"
        "stopAt endTime; endTime " + endTime + "; deltaT " + deltaT + ";\n"
        "writeControl timeStep; writeInterval 100000; writeFormat ascii;\n"
        "writePrecision 17; timeFormat general; timePrecision 10;\n"
        "runTimeModifiable false;\n"
    };
}

//- Fluid that is not solved: U is the given uniform velocity
foamFile prescribedFlow(const std::string& nu = "1e-2")
{
    return
    {
        "dictionary",
        "nu " + nu + "; rho 1000; flow prescribed;\n"
    };
}

foamFile uniformU(const std::string& U0)
{
    return
    {
        "volVectorField",
        "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform " + U0 + ";\n"
        "boundaryField { left { type cyclic; } right { type cyclic; }"
        " walls { type slip; } }"
    };
}

//- Dynamic cloud: one particle, the given forces and fields, phi-scheme
foamFile dynamicCloud
(
    const std::string& particle,
    const std::string& forces,
    const std::string& fields,
    const std::string& phi = "0.5",
    const std::string& defaults =
        "radius 1e-3; density 5000; specificCharge 1; gamma 0; species 1;",
    const std::string& integration = ""
)
{
    return
    {
        "dictionary",
        cloudProperties("dynamic", particle, "walls { type rebound; e 1; }",
            defaults)
      + "integration { phi " + phi + "; tolerance 1e-14; maxIterations 50; "
      + integration + " }\n"
        "forces { " + forces + " }\n" + fields
    };
}

//- Run the time loop (prescribed fluid, then particles) to endTime
void run(foamCase& c, Foam::emParticleCloud& cloud)
{
    while (c.runTime.loop())
    {
        c.fluid.solve();
        cloud.evolve();
    }
}

const Foam::emParticle& only(const Foam::emParticleCloud& cloud)
{
    EXPECT_EQ(cloud.size(), 1);
    return *cloud.begin();
}

} // End anonymous namespace


// Helix, E = 0 (doc/physics.md Sec. 1): q/m = 1 C/kg, B = 10 T along z gives
// omega = 10 rad/s; v0 = 2 m/s along x gives the gyration radius 0.2 m.
// x = x0 + r sin(wt), y = y0 + r (cos(wt) - 1). The trapezoidal rule
// (phi = 0.5) rotates by 2 atan(w dt/2) per step: over 500 steps of
// w dt = 0.01 the phase lags 4.2e-5 rad, 8.3e-6 m; tolerance 2e-5 m.
// Speed is conserved to round-off (1e-12).
TEST(particlePhysics, helixInUniformMagneticField)
{
    testCase tc
    (
        "helix",
        {
            {"system/controlDict", controlDict("0.5", "1e-3")},
            {"constant/transportProperties", prescribedFlow()},
            {"0/U", uniformU("(0 0 0)")},
            {"constant/emCloudProperties", dynamicCloud
            (
                "{ position (1 0.7 0.5); U (2 0 0); }",
                "lorentz {}",
                "magneticField { type uniform; value constant (0 0 10); }"
            )}
        }
    );
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);
    run(c, cloud);

    const Foam::emParticle& p = only(cloud);
    const double w = 10, r = 0.2, t = 0.5;
    EXPECT_NEAR(p.r().x(), 1 + r*std::sin(w*t), 2e-5);
    EXPECT_NEAR(p.r().y(), 0.7 + r*(std::cos(w*t) - 1), 2e-5);
    EXPECT_NEAR(p.r().z(), 0.5, 1e-14);
    EXPECT_NEAR(Foam::mag(p.U()), 2, 2e-12);
}


// B = 0 (doc/physics.md Sec. 1): a constant force q E gives x = x0 + a t^2/2.
// phi = 0.5 integrates it exactly (1e-12); phi = 1 moves with the new
// velocity and overshoots by exactly a t dt/2 (1e-12): phi reaches the
// tracking, not only the velocity.
TEST(particlePhysics, uniformElectricFieldAccelerates)
{
    for (const std::string phi : {"0.5", "1"})
    {
        testCase tc
        (
            "electric" + phi,
            {
                {"system/controlDict", controlDict("1", "0.01")},
                {"constant/transportProperties", prescribedFlow()},
                {"0/U", uniformU("(0 0 0)")},
                {"constant/emCloudProperties", dynamicCloud
                (
                    "{ position (0.5 0.5 0.5); U (0 0 0); }",
                    "lorentz {}",
                    "electricField { type uniform; value constant (1 0 0); }",
                    phi
                )}
            }
        );
        foamCase c(tc.dir());
        Foam::emParticleCloud cloud(c.fluid);
        run(c, cloud);

        const Foam::emParticle& p = only(cloud);
        const double overshoot = (phi == "1") ? 0.5*1*0.01 : 0;
        EXPECT_NEAR(p.r().x(), 0.5 + 0.5 + overshoot, 1e-12) << phi;
        EXPECT_NEAR(p.U().x(), 1, 1e-12) << phi;
    }
}


// A time-varying field through OpenFOAM's Function1: E(t) = (t, 0, 0) V/m
// as a table, q/m = 1 C/kg, from rest: v1(t) = t^2/2. The trapezoidal rule
// integrates a force linear in t exactly: v1(1) = 0.5 to 1e-12.
TEST(particlePhysics, timeVaryingUniformField)
{
    testCase tc
    (
        "function1",
        {
            {"system/controlDict", controlDict("1", "0.01")},
            {"constant/transportProperties", prescribedFlow()},
            {"0/U", uniformU("(0 0 0)")},
            {"constant/emCloudProperties", dynamicCloud
            (
                "{ position (0.5 0.5 0.5); U (0 0 0); }",
                "lorentz {}",
                "electricField { type uniform;"
                " value table ((0 (0 0 0)) (10 (10 0 0))); }"
            )}
        }
    );
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);
    run(c, cloud);
    EXPECT_NEAR(only(cloud).U().x(), 0.5, 1e-12);
}


// Stokes relaxation (doc/physics.md Sec. 4): in a uniform flow u, with Stokes
// drag 6 pi mu R (u - v), v = u (1 - exp(-t/tau)), tau = m/(6 pi mu R).
// rho_p = 5000, R = 1 mm, mu = 1000*1e-5 = 0.01: tau = 0.1111 s. Over
// t = 0.3 with dt = 1e-3 the trapezoidal rule errs by about
// (t/tau)(dt/tau)^2/12 |u - v| = 2e-5 |u - v|; tolerance 1e-5 * |u|.
TEST(particlePhysics, stokesRelaxationToFlowVelocity)
{
    testCase tc
    (
        "stokes",
        {
            {"system/controlDict", controlDict("0.3", "1e-3")},
            {"constant/transportProperties", prescribedFlow("1e-5")},
            {"0/U", uniformU("(0.2 0 0)")},
            {"constant/emCloudProperties", dynamicCloud
            (
                "{ position (1 0.5 0.5); U (0 0 0); }",
                "drag { law Stokes; }",
                ""
            )}
        }
    );
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);
    run(c, cloud);

    const Foam::emParticle& p = only(cloud);
    const double m = 5000*4.0/3.0*pi*1e-9;
    const double tau = m/(6*pi*0.01*1e-3);
    EXPECT_NEAR(p.U().x(), 0.2*(1 - std::exp(-0.3/tau)), 0.2e-5);
    EXPECT_NEAR(p.U().y(), 0, 1e-15);
}


// A charged Stokes particle under E in a uniform oblique B, in a uniform
// flow u (doc/physics.md Sec. 1, 4): m dv/dt = Q (E + v x B) + beta (u - v)
// is linear with fixed coefficients, so its exact solution is the matrix
// exponential of the system y' = M y, y = (v, r, 1), taken from Eigen.
// q/m = 1 C/kg, |B| = 70.7 T (omega = 70.7 rad/s), beta/m = 18 /s
// (R = 1 mm, rho_p = 5000, mu = 0.02), dt = 0.1 s: omega dt = 7.1 and
// dt/tau_p = 1.8, 10 steps of 2 sub-steps each. The exponential step is
// exact for this ODE: position to 1e-12 m, velocity to 1e-12 m/s (the
// motion is of order 0.1 m/s and 0.05 m; round-off and tracking only).
// The phi-scheme (phi 0.5) on the same case is off by more than 1e-4 m/s,
// so the test can tell the two apart.
TEST(particlePhysics, exponentialStepIsExactForChargedStokesParticle)
{
    const double q = 1, R = 1e-3, rhoP = 5000, mu = 1000*2e-5;
    const double m = rhoP*4.0/3.0*pi*R*R*R;
    const double beta = 6*pi*mu*R;
    const Eigen::Vector3d B(30, 40, 50), E(0.5, 0, 0.3), u(0.05, 0, 0);
    const Eigen::Vector3d r0(1, 0.5, 0.5), v0(0.1, -0.05, 0.02);
    const double t = 1;

    // Exact: y(t) = expm(t M) y(0)
    Eigen::Matrix<double, 7, 7> M;
    M.setZero();
    const Eigen::Vector3d w(q*B);
    M.block<3, 3>(0, 0) <<
        -beta/m, w.z(), -w.y(),
        -w.z(), -beta/m, w.x(),
        w.y(), -w.x(), -beta/m;
    M.block<3, 1>(0, 6) = q*E + beta/m*u;
    M.block<3, 3>(3, 0).setIdentity();
    Eigen::Matrix<double, 7, 1> y0;
    y0 << v0, r0, 1;
    const Eigen::Matrix<double, 7, 1> y = (t*M).exp()*y0;

    for (const std::string scheme : {"exponential", "phi"})
    {
        testCase tc
        (
            "exactExponential" + scheme,
            {
                {"system/controlDict", controlDict("1", "0.1")},
                {"constant/transportProperties", prescribedFlow("2e-5")},
                {"0/U", uniformU("(0.05 0 0)")},
                {"constant/emCloudProperties", {"dictionary",
                    cloudProperties
                    (
                        "dynamic",
                        "{ position (1 0.5 0.5); U (0.1 -0.05 0.02); }",
                        "walls { type rebound; e 1; }",
                        "radius 1e-3; density 5000; specificCharge 1;"
                        " gamma 0; species 1;"
                    )
                  + "integration { scheme " + scheme
                  + (scheme == "phi" ? "; phi 0.5" : "")
                  + "; tolerance 1e-14; maxIterations 50; subSteps 2; }\n"
                    "forces { lorentz {} drag { law Stokes; } }\n"
                    "electricField { type uniform; value constant"
                    " (0.5 0 0.3); }\n"
                    "magneticField { type uniform; value constant"
                    " (30 40 50); }\n"}}
            }
        );
        foamCase c(tc.dir());
        Foam::emParticleCloud cloud(c.fluid);
        run(c, cloud);

        const Foam::emParticle& p = only(cloud);
        double errR = 0, errV = 0;
        for (int d = 0; d < 3; ++d)
        {
            errR = std::max(errR, std::abs(p.r()[d] - y(3 + d)));
            errV = std::max(errV, std::abs(p.U()[d] - y(d)));
        }
        std::cout << "    " << scheme << ": error of r " << errR
            << " m, of v " << errV << " m/s\n";
        if (scheme == "exponential")
        {
            EXPECT_LT(errR, 1e-12);
            EXPECT_LT(errV, 1e-12);
        }
        else
        {
            EXPECT_GT(errV, 1e-4);
        }
    }
}


// The fluid velocity a particle sees (footnote 8 of the paper): the mean
// over the cells whose centres lie inside it, else its own cell's value.
// Checked against a brute-force scan of all cells, to round-off.
TEST(particlePhysics, fluidVelocityIsMeanOverCellsInsideParticle)
{
    testCase tc("meanOverParticle", {});
    foamCase c(tc.dir());
    Foam::volVectorField U
    (
        Foam::IOobject("Utest", c.runTime.timeName(), c.mesh),
        c.mesh,
        Foam::dimensionedVector(Foam::dimVelocity, Foam::Zero)
    );
    const Foam::volVectorField& C = c.mesh.C();
    forAll(U, celli)
    {
        U[celli] = Foam::vector(C[celli].z(), C[celli].x()*C[celli].y(), 1);
    }

    Foam::DynamicList<Foam::label> work;
    for (const double R : {0.05, 0.25, 0.45})
    {
        const Foam::point x(0.93, 0.47, 0.52);
        const Foam::label celli = c.mesh.findCell(x);
        Foam::vector sum(Foam::Zero);
        int n = 0;
        forAll(C, i)
        {
            if (Foam::mag(C[i] - x) < R)
            {
                sum += U[i];
                ++n;
            }
        }
        const Foam::vector expected = n ? sum/n : U[celli];
        const Foam::vector mean =
            Foam::meanOverParticle(U, x, R, celli, work);
        EXPECT_LT(Foam::mag(mean - expected), 1e-14) << "R " << R << " n " << n;
    }
}


// Magnetization, Eq. (3.15), F = -gamma grad(B.B): for the dipole field
// the force the cloud applies equals a central difference of gamma B.B
// taken from the same field object (h = 1e-5 m, relative error of the
// difference ~ (h/d)^2 = 1e-8 at distance d ~ 0.1 m; tolerance 1e-6
// relative). In a uniform field it is exactly zero.
TEST(particlePhysics, magnetizationIsMinusGradientOfGammaBB)
{
    const std::string particle = "{ position (1.03 0.41 0.37); U (0 0 0); }";
    const std::string defaults =
        "radius 1e-3; density 5000; charge 0; gamma 2e-3; species 1;";
    testCase tc
    (
        "magnetization",
        {
            {"constant/emCloudProperties", dynamicCloud
            (
                particle,
                "magnetization {}",
                "magneticField { type dipole; moment (0 0 1e5);"
                " origin (1 0.5 -0.3); }",
                "0.5",
                defaults
            )}
        }
    );
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);
    const Foam::emParticle& p = only(cloud);
    Foam::externalField& B = *cloud.externalFieldPtr("magneticField");
    B.setTime(0);

    const Foam::vector x = p.r(), v = Foam::Zero, Uf = Foam::Zero;
    emp::LinearizedForce F = emp::noForce();
    cloud.forcePtr("magnetization")->add({p, x, v, p.cell(), Uf, nullptr}, F);

    const double h = 1e-5, gamma = 2e-3;
    for (int dir = 0; dir < 3; ++dir)
    {
        Foam::vector dx(Foam::Zero);
        dx[dir] = h;
        const double BBplus = Foam::magSqr(B.value(x + dx, p.cell()));
        const double BBminus = Foam::magSqr(B.value(x - dx, p.cell()));
        const double fd = -gamma*(BBplus - BBminus)/(2*h);
        EXPECT_NEAR(F.Fexplicit[dir], fd, 1e-6*F.Fexplicit.norm()) << dir;
    }
    EXPECT_GT(F.Fexplicit.norm(), 0);

    // Uniform field: exactly zero
    testCase tcu
    (
        "magnetizationUniform",
        {
            {"constant/emCloudProperties", dynamicCloud
            (
                particle,
                "magnetization {}",
                "magneticField { type uniform; value constant (0.3 -2 7); }",
                "0.5",
                defaults
            )}
        }
    );
    foamCase cu(tcu.dir());
    Foam::emParticleCloud cloudU(cu.fluid);
    const Foam::emParticle& pu = only(cloudU);
    F = emp::noForce();
    cloudU.forcePtr("magnetization")->add({pu, x, v, pu.cell(), Uf, nullptr}, F);
    EXPECT_EQ(F.Fexplicit.norm(), 0);
}


// A force that declares its linearization independent of the velocity
// (particleForce::velocityIndependentLinearization) lets the phi-scheme
// take its first iterate as the fixed point, without a second one: so its
// linearization at two different velocities must be the same bit for bit.
// Stokes drag, Lorentz and magnetization in uniform fields declare it;
// Chow's drag does not, and at Re = 60 and 20 its beta differs (the test
// can tell a force whose linearization does depend on v).
TEST(particlePhysics, velocityIndependentLinearizationIsExact)
{
    const std::string particle = "{ position (1.03 0.41 0.37); U (0 0 0); }";
    const std::string defaults =
        "radius 1e-3; density 5000; specificCharge 1; gamma 2e-3;"
        " species 1;";
    const auto linearizeAt =
        [](const Foam::emParticleCloud& cloud, const Foam::word& name,
           const Foam::vector& v)
        {
            const Foam::emParticle& p = only(cloud);
            const Foam::vector x = p.r(), Uf(0.2, 0, 0);
            emp::LinearizedForce F = emp::noForce();
            cloud.forcePtr(name)->add({p, x, v, p.cell(), Uf, nullptr}, F);
            return F;
        };
    const Foam::vector v1(Foam::Zero), v2(0.3, -0.2, 0.1);

    testCase tc
    (
        "velocityIndependent",
        {
            {"constant/transportProperties", prescribedFlow("1e-5")},
            {"constant/emCloudProperties", dynamicCloud
            (
                particle,
                "drag { law Stokes; } lorentz {} magnetization {}",
                "electricField { type uniform; value constant (0 0 1); }\n"
                "magneticField { type uniform; value constant (0.3 -2 7); }",
                "0.5",
                defaults
            )}
        }
    );
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);
    for (const Foam::word name : {"drag", "lorentz", "magnetization"})
    {
        ASSERT_TRUE
        (
            cloud.forcePtr(name)->velocityIndependentLinearization()
        ) << name;
        const emp::LinearizedForce F1 = linearizeAt(cloud, name, v1);
        const emp::LinearizedForce F2 = linearizeAt(cloud, name, v2);
        EXPECT_EQ(F1.Q, F2.Q) << name;
        EXPECT_EQ(F1.beta, F2.beta) << name;
        EXPECT_EQ(F1.B, F2.B) << name;
        EXPECT_EQ(F1.u, F2.u) << name;
        EXPECT_EQ(F1.Fexplicit, F2.Fexplicit) << name;
    }
    EXPECT_GT(linearizeAt(cloud, "drag", v1).beta, 0);
    EXPECT_GT(linearizeAt(cloud, "lorentz", v1).B.norm(), 0);

    testCase tcChow
    (
        "velocityDependent",
        {
            {"constant/transportProperties", prescribedFlow("1e-5")},
            {"constant/emCloudProperties", dynamicCloud
            (
                particle, "drag { law Chow; }", "", "0.5", defaults
            )}
        }
    );
    foamCase cChow(tcChow.dir());
    Foam::emParticleCloud chow(cChow.fluid);
    EXPECT_FALSE(chow.forcePtr("drag")->velocityIndependentLinearization());
    EXPECT_NE
    (
        linearizeAt(chow, "drag", v1).beta,
        linearizeAt(chow, "drag", v2).beta
    );
}


// A volField external field sampled from a linear field reproduces the
// analytic linearGradient field and its grad(B.B) anywhere in a cell, to
// round-off (1e-11 relative): the cell reconstruction is exact for linear
// fields. The field does not vary along the cyclic x1 direction.
TEST(particlePhysics, volFieldMatchesAnalyticLinearField)
{
    const std::string fields =
        "magneticField { type volField; field B0; }\n"
        "electricField { type linearGradient; value (1 2 3);"
        " origin (0.5 0.5 0.5); gradient (0 1 2  0 0 3  0 -1 0.5); }\n";
    testCase tc
    (
        "volField",
        {
            {"constant/emCloudProperties", dynamicCloud
            (
                "{ position (1 0.5 0.5); U (0 0 0); }",
                "lorentz {}",
                fields
            )}
        }
    );

    // Write constant/B0 = the linear field at cell and face centres
    const Foam::tensor G(0, 1, 2, 0, 0, 3, 0, -1, 0.5);
    const Foam::vector value0(1, 2, 3), origin(Foam::vector::uniform(0.5));
    writeLinearField
    (
        tc.dir(), "B0", "constant", Foam::dimless, value0, origin, G
    );

    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);
    Foam::externalField& sampled = *cloud.externalFieldPtr("magneticField");
    Foam::externalField& exact = *cloud.externalFieldPtr("electricField");
    sampled.setTime(0);
    exact.setTime(0);

    const Foam::volVectorField& C = c.mesh.C();
    for (const Foam::label celli : {0, 7, 61, 124, 249})
    {
        const Foam::point x = C[celli] + Foam::vector(0.07, -0.05, 0.09);
        ASSERT_EQ(c.mesh.findCell(x), celli);
        const Foam::vector F0 = exact.value(x, -1);
        const Foam::vector g0 = exact.gradMagSqr(x, -1);
        EXPECT_LT(Foam::mag(sampled.value(x, celli) - F0), 1e-11*Foam::mag(F0))
            << celli;
        EXPECT_LT
        (
            Foam::mag(sampled.gradMagSqr(x, celli) - g0),
            1e-11*Foam::mag(g0)
        ) << celli;
    }

    // The same file with each interpolation (meshFieldInterpolation.H),
    // the tet searched or given by a particle located there. linear is
    // exact everywhere (1e-11 relative, round-off); cellPoint is exact in
    // the interior (61, 124) and in a cell on one flat wall (24), whose
    // point values are then exact; in cells at an edge or corner of the
    // walls (0, 7, 249) OpenFOAM's point value there averages the face
    // centres next to it, half a cell off the point, so cellPoint is off
    // there by up to |G| h/2 (h = 0.2, measured 0.11-0.19 of that); cell
    // is the cell's value, off by exactly G (x - C_c): first order
    const Foam::labelHashSet edgeCells{0, 7, 249};
    for (const std::string scheme : {"cellPoint", "cell", "linear"})
    {
        Foam::IStringStream is("type volField; field B0; interpolation "
            + scheme + ";");
        const Foam::dictionary dict(is);
        Foam::autoPtr<Foam::externalField> field
        (
            Foam::externalField::New("magneticField", c.mesh, dict)
        );
        for (const Foam::label celli : {0, 7, 24, 61, 124, 249})
        {
            for (const Foam::vector& d :
                {Foam::vector(0.07, -0.05, 0.09),
                 Foam::vector(-0.09, 0.02, -0.03)})
            {
                const Foam::point x = C[celli] + d;
                const Foam::emParticle p(c.mesh, x, celli, Foam::Zero, 1e-3,
                    1000, 0, 0, 1, 0, 0);
                const Foam::vector exactF = exact.value(x, -1);
                const Foam::vector expected =
                    scheme == "cell" ? exactF - (G & d) : exactF;
                const double tol =
                    scheme == "cellPoint" && edgeCells.found(celli)
                  ? 0.5*0.2*Foam::mag(G)
                  : 1e-11*Foam::mag(exactF);
                EXPECT_LT(Foam::mag(field->value(x, celli) - expected), tol)
                    << scheme << " cell " << celli;
                EXPECT_LT
                (
                    Foam::mag(field->valueAt(x, celli, &p) - expected), tol
                ) << scheme << " cell " << celli << " at a particle";
            }
        }
    }
}


// Drag in a linear shear flow u = (gamma z, 0, 0) (prescribed, walls at
// the flow's values; gamma = 1/s), Stokes drag with tau = m/beta = 0.1 s
// (R = 0.01 m, rho_p 45000, mu 10): a particle launched across the shear
// at w0 = 4 m/s from z0 = 0.31 follows (doc/verification.md Sec. 13)
//     z = z0 + w0 tau (1 - e^(-t/tau)),
//     x = x0 + a (t - tau (1 - e^(-t/tau))) + b tau (1 - e^(-t/tau) (1 + t/tau)),
// a = gamma (z0 + w0 tau), b = -gamma w0 tau. Steps of 0.05 s in 10
// sub-steps: the first step crosses the cell face z = 0.4 (cells 0.2
// high). cellPoint and linear are exact for the linear flow on this hex
// mesh: the two runs agree to 1e-12 m, and both the closed form to the
// phi-scheme's own error (h/tau = 0.05); the cell value (of the cell the
// particle starts each step in) is first order in the step's
// displacement.
TEST(particlePhysics, shearFlowSeenAtTrackedIterates)
{
    const double tau = 0.1, w0 = 4, z0 = 0.31, x0 = 1.03, t = 0.3;
    const double a = z0 + w0*tau, b = -w0*tau, e = std::exp(-t/tau);
    const Foam::vector exact
    (
        x0 + a*(t - tau*(1 - e)) + b*tau*(1 - e*(1 + t/tau)),
        0.47,
        z0 + w0*tau*(1 - e)
    );
    std::map<std::string, Foam::vector> end;
    for (const std::string scheme : {"cellPoint", "linear", "cell"})
    {
        testCase tc
        (
            "shearFlow" + scheme,
            {
                {"system/controlDict", controlDict("0.3", "0.05")},
                {"constant/transportProperties", prescribedFlow()},
                {"constant/emCloudProperties", dynamicCloud
                (
                    "{ position (1.03 0.47 0.31); U (0 0 4); }",
                    "drag { law Stokes; }",
                    "fluidVelocity { interpolation " + scheme + "; }",
                    "0.5",
                    "radius 0.01; density 45000; charge 0; gamma 0;"
                    " species 1;",
                    "subSteps 10;"
                )}
            }
        );
        writeLinearField
        (
            tc.dir(), "U", "0", Foam::dimVelocity, Foam::Zero, Foam::Zero,
            Foam::tensor(0, 0, 1, 0, 0, 0, 0, 0, 0)
        );
        foamCase c(tc.dir());
        Foam::emParticleCloud cloud(c.fluid);
        run(c, cloud);
        end[scheme] = only(cloud).r();
        std::cout << "    " << scheme << ": error "
            << Foam::mag(end[scheme] - exact) << " m" << std::endl;
    }
    EXPECT_LT(Foam::mag(end["cellPoint"] - end["linear"]), 1e-12);
    EXPECT_LT(Foam::mag(end["cellPoint"] - exact), 1e-4);
    EXPECT_GT(Foam::mag(end["cell"] - exact), 1e-3);
}


// A charged particle in a linear volField E = (0, 0, -k (z - 0.5))
// (k = 100 V/m^2, q/m = 1: a harmonic oscillation of omega = 10 rad/s
// in z between 0.31 and 0.69, crossing the faces z = 0.4 and 0.6 within
// steps of 0.05 s in 4 sub-steps), and the same field given in closed
// form (linearGradient): the integrator is the same, so the volField runs
// differ from the closed-form run only by their interpolation: to
// round-off (1e-10 m) for cellPoint and linear, at first order for cell.
TEST(particlePhysics, linearVolFieldSeenAtTrackedIterates)
{
    const std::string gradient =
        "value (0 0 0); origin (0 0 0.5); gradient (0 0 0  0 0 0  0 0 -100);";
    std::map<std::string, Foam::vector> end;
    for (const std::string scheme : {"exact", "cellPoint", "linear", "cell"})
    {
        const std::string field =
            scheme == "exact"
          ? "electricField { type linearGradient; " + gradient + " }"
          : "electricField { type volField; field E0; interpolation "
            + scheme + "; }";
        testCase tc
        (
            "linearVolField" + scheme,
            {
                {"system/controlDict", controlDict("0.6", "0.05")},
                {"constant/transportProperties", prescribedFlow()},
                {"0/U", uniformU("(0 0 0)")},
                {"constant/emCloudProperties", dynamicCloud
                (
                    "{ position (1.03 0.47 0.31); U (0.3 0 0); }",
                    "lorentz {}", field, "0.5",
                    "radius 1e-3; density 5000; specificCharge 1; gamma 0;"
                    " species 1;",
                    "subSteps 4;"
                )}
            }
        );
        writeLinearField
        (
            tc.dir(), "E0", "constant", Foam::dimless, Foam::Zero,
            Foam::vector(0, 0, 0.5), Foam::tensor(0, 0, 0, 0, 0, 0, 0, 0, -100)
        );
        foamCase c(tc.dir());
        Foam::emParticleCloud cloud(c.fluid);
        run(c, cloud);
        end[scheme] = only(cloud).r();
    }
    for (const std::string scheme : {"cellPoint", "linear", "cell"})
    {
        std::cout << "    " << scheme << ": difference from the closed-form"
            << " field " << Foam::mag(end[scheme] - end["exact"]) << " m"
            << std::endl;
    }
    EXPECT_LT(Foam::mag(end["cellPoint"] - end["exact"]), 1e-10);
    EXPECT_LT(Foam::mag(end["linear"] - end["exact"]), 1e-10);
    EXPECT_GT(Foam::mag(end["cell"] - end["exact"]), 1e-4);
}


// A magnetizable particle (gamma = -1e-3: drawn to strong field) flies at
// 3 m/s onto a rebound wall (z = 1, e = 1), a dipole (moment 6250 A m^2
// along z) 0.05 m behind it; one step of 0.05 s takes the straight line
// from z = 0.9 to 1.05: onto the dipole, where the field is singular.
// The iterate is tracked: reflected at the wall to z ~ 0.95, where the
// field is evaluated. Energy bounds the speed: 1/2 m v^2 <= 1/2 m v0^2 +
// |gamma| (B.B at the wall's nearest point - B.B at the start), and the
// particle ends inside, moving away from the wall.
TEST(particlePhysics, iterateBeyondReboundWallIsEvaluatedWhereTracked)
{
    const Eigen::Vector3d x0(1.03, 0.47, 0.9), dipole(1.03, 0.47, 1.05);
    const double v0 = 3, gamma = 1e-3, R = 0.01, rho = 5000;
    testCase tc
    (
        "reboundDipole",
        {
            {"system/controlDict", controlDict("0.05", "0.05")},
            {"constant/transportProperties", prescribedFlow()},
            {"0/U", uniformU("(0 0 0)")},
            {"constant/emCloudProperties", dynamicCloud
            (
                "{ position (1.03 0.47 0.9); U (0 0 3); }",
                "magnetization {}",
                "magneticField { type dipole; moment (0 0 6250);"
                " origin (1.03 0.47 1.05); }",
                "0.5",
                "radius 0.01; density 5000; charge 0; gamma -1e-3;"
                " species 1;"
            )}
        }
    );
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);
    run(c, cloud);
    const Foam::emParticle& p = only(cloud);

    const emp::DipoleField B(Eigen::Vector3d(0, 0, 6250), dipole);
    const double m = rho*4.0/3.0*pi*R*R*R;
    const double BBwall = B.value(Eigen::Vector3d(1.03, 0.47, 1)).squaredNorm();
    const double BB0 = B.value(x0).squaredNorm();
    const double bound = std::sqrt(v0*v0 + 2*gamma*(BBwall - BB0)/m);
    std::cout << "    speed " << Foam::mag(p.U()) << " m/s, bound " << bound
        << " m/s, z " << p.r().z() << std::endl;
    ASSERT_TRUE(std::isfinite(Foam::mag(p.U())));
    EXPECT_LT(Foam::mag(p.U()), bound);
    EXPECT_LT(p.U().z(), 0);
    EXPECT_GT(p.r().z(), 0.9);
    EXPECT_LT(p.r().z(), 1);
}


// A field file of the wrong size stops the run with the file's name and
// both sizes.
TEST(particlePhysics, volFieldOfWrongSizeIsAnError)
{
    testCase tc
    (
        "volFieldWrongSize",
        {
            {"constant/B0", {"volVectorField",
                "dimensions [0 0 0 0 0 0 0];\n"
                "internalField nonuniform List<vector> 2((0 0 1) (0 0 2));\n"
                "boundaryField { left { type cyclic; } right { type cyclic; }"
                " walls { type zeroGradient; } }"}},
            {"constant/emCloudProperties", dynamicCloud
            (
                "{ position (1 0.5 0.5); U (0 0 0); }",
                "lorentz {}",
                "magneticField { type volField; field B0; }"
            )}
        }
    );
    foamCase c(tc.dir());
    std::string message;
    try
    {
        Foam::emParticleCloud cloud(c.fluid);
    }
    catch (const Foam::error& err)
    {
        message = err.message() + " " + err.sourceFileName();
        const Foam::IOerror* io = dynamic_cast<const Foam::IOerror*>(&err);
        if (io)
        {
            message += " " + io->ioFileName();
        }
    }
    EXPECT_NE(message.find("B0"), std::string::npos) << message;
    EXPECT_NE(message.find("250"), std::string::npos) << message;
}


// Effects are opt-in: a case naming only drag builds no Lorentz or
// magnetization force and reads no field, even if field dictionaries (here
// one whose file does not exist) are present; the log says what is not
// simulated.
TEST(particlePhysics, unnamedEffectsAreNotConstructed)
{
    testCase tc
    (
        "optIn",
        {
            {"constant/emCloudProperties", dynamicCloud
            (
                "{ position (1 0.5 0.5); U (0 0 0); }",
                "drag { law Chow; }",
                "magneticField { type volField; field doesNotExist; }\n"
                "electricField { type uniform; value constant (0 0 1); }\n"
            )}
        }
    );
    foamCase c(tc.dir());
    testing::internal::CaptureStdout();
    Foam::emParticleCloud cloud(c.fluid);
    std::cout.flush();
    const std::string text = testing::internal::GetCapturedStdout();

    EXPECT_EQ(cloud.forcePtr("lorentz"), nullptr);
    EXPECT_EQ(cloud.forcePtr("magnetization"), nullptr);
    EXPECT_NE(cloud.forcePtr("drag"), nullptr);
    EXPECT_EQ(cloud.nExternalFields(), 0);
    EXPECT_EQ(cloud.forcePtr("gravity"), nullptr);
    EXPECT_NE(text.find("not simulated: gravity lorentz magnetization"
        " pairInteractions"), std::string::npos) << text;
}


// Periodic re-insertion (the paper's RVE): plain patches at x = 0 and 2;
// a particle leaving one re-enters through the other with its velocity,
// nothing is lost, and the count of re-insertions is kept. Ballistic
// flight over t = 1 (20 steps): x = wrap(x0 + u t), to 1e-8.
TEST(particlePhysics, reinsertAtOppositePatchKeepsVelocity)
{
    const std::string patchU =
        "boundaryField { left { type fixedValue; value uniform (0 0 0); }"
        " right { type fixedValue; value uniform (0 0 0); }"
        " walls { type slip; } }";
    const std::string blockMesh =
        "scale 1;\n"
        "vertices ((0 0 0) (2 0 0) (2 1 0) (0 1 0)"
        " (0 0 1) (2 0 1) (2 1 1) (0 1 1));\n"
        "blocks (hex (0 1 2 3 4 5 6 7) (10 5 5) simpleGrading (1 1 1));\n"
        "boundary (\n"
        " left { type patch; faces ((0 4 7 3)); }\n"
        " right { type patch; faces ((1 2 6 5)); }\n"
        " walls { type wall; faces ((0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); }\n"
        ");\n";
    testCase tc
    (
        "reinsert",
        {
            {"system/blockMeshDict", {"dictionary", blockMesh}},
            {"constant/transportProperties", prescribedFlow()},
            {"0/U", {"volVectorField",
                "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (0 0 0);\n"
                + patchU}},
            {"0/p", {"volScalarField",
                "dimensions [0 2 -2 0 0 0 0];\ninternalField uniform 0;\n"
                "boundaryField { left { type zeroGradient; }"
                " right { type zeroGradient; } walls { type zeroGradient; } }"}},
            {"constant/emCloudProperties", {"dictionary", cloudProperties
            (
                "ballistic",
                "{ position (1.9 0.5 0.5); U (1 0.1 0); }\n"
                "{ position (0.3 0.3 0.7); U (-1.5 0 0.05); }",
                "walls { type rebound; e 1; }\n"
                "left { type reinsert; neighbourPatch right; }\n"
                "right { type reinsert; neighbourPatch left; }"
            )}}
        }
    );
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);
    run(c, cloud);

    ASSERT_EQ(cloud.size(), 2);
    for (const Foam::emParticle& p : cloud)
    {
        const Foam::vector U0 =
            p.id() == 0 ? Foam::vector(1, 0.1, 0) : Foam::vector(-1.5, 0, 0.05);
        const Foam::point x0 =
            p.id() == 0 ? Foam::point(1.9, 0.5, 0.5) : Foam::point(0.3, 0.3, 0.7);
        Foam::point x = x0 + U0*1.0;
        x.x() -= 2*std::floor(x.x()/2);
        EXPECT_LT(Foam::mag(p.r() - x), 1e-8) << p.id();
        EXPECT_EQ(p.U(), U0) << p.id();
    }
    EXPECT_EQ(cloud.patchInteraction().nReinserted(), 2);
}


// A reinsert pair must be two parallel opposite planes: naming a curved or
// folded patch (the four walls) is an error that names it.
TEST(particlePhysics, reinsertOntoNonPlanarPatchIsAnError)
{
    testCase tc
    (
        "reinsertBad",
        {
            {"constant/emCloudProperties", {"dictionary", cloudProperties
            (
                "ballistic",
                "{ position (1 0.5 0.5); U (0 0 0); }",
                "walls { type reinsert; neighbourPatch left; }"
            )}}
        }
    );
    foamCase c(tc.dir());
    const std::string message = cloudError(c);
    EXPECT_NE(message.find("walls"), std::string::npos) << message;
    EXPECT_NE(message.find("not planar"), std::string::npos) << message;
}


// Pair contact through the cloud (Eqs. 5.2-5.4, overlap law): two equal
// particles approach head-on along x1, touch, and separate. No drag, a
// frozen fluid: total momentum is conserved to round-off (1e-15 kg m/s,
// the pair force is antisymmetric bit for bit); the bounce is elastic up to
// the trapezoidal rule's energy error O((omega dt)^2), omega ~ 160 1/s at
// the deepest overlap, (omega dt)^2 = 1e-3 at dt = 2e-4 s. Measured gain
// 9.2e-8 (9.7e-6 while the contact's onset was taken explicitly, see
// springDashpotCloudTest.C): tolerance 3e-7; and the pair is found
// across the cyclic x1 pair too (the second run places the particles on
// both sides of x1 = 0 | 2).
TEST(particlePhysics, headOnContactThroughTheCloud)
{
    struct pairCase { std::string name, xa, xb; };
    for (const pairCase& pc :
        {
            pairCase{"contact", "(0.9 0.5 0.5)", "(1.1 0.5 0.5)"},
            pairCase{"contactPeriodic", "(1.9 0.5 0.5)", "(0.1 0.5 0.5)"}
        })
    {
        testCase tc
        (
            pc.name,
            {
                {"system/controlDict", controlDict("2", "2e-4")},
                {"constant/transportProperties", prescribedFlow()},
                {"0/U", uniformU("(0 0 0)")},
                {"constant/emCloudProperties", {"dictionary",
                    cloudProperties
                    (
                        "dynamic",
                        "{ position " + pc.xa + "; U (0.1 0 0); }\n"
                        "{ position " + pc.xb + "; U (-0.1 0 0); }",
                        "walls { type rebound; e 1; }",
                        "radius 0.05; density 1000; charge 0; gamma 0;"
                        " species 1;"
                    )
                  + "integration { phi 0.5; tolerance 1e-14;"
                    " maxIterations 100; }\n"
                    "forces {}\n"
                    "pairInteractions { contact { model overlap; Kp 1e6;"
                    " pp 1; } }\n"}}
            }
        );
        foamCase c(tc.dir());
        Foam::emParticleCloud cloud(c.fluid);
        const double m = 1000*4.0/3.0*pi*std::pow(0.05, 3);
        const double E0 = 2*0.5*m*0.1*0.1;
        double minGap = 1;
        while (c.runTime.loop())
        {
            c.fluid.solve();
            cloud.evolve();
            Foam::vector P(Foam::Zero);
            std::vector<Foam::point> x;
            for (const Foam::emParticle& p : cloud)
            {
                P += p.mass()*p.U();
                x.push_back(p.r());
            }
            ASSERT_LT(Foam::mag(P), 1e-15) << pc.name << " t " << c.runTime.value();
            double d = std::abs(x[0].x() - x[1].x());
            d = std::min(d, 2 - d);
            minGap = std::min(minGap, d - 0.1);
        }

        // They touched and bounced: velocities reversed, energy not gained
        EXPECT_LT(minGap, 0) << pc.name;
        double E = 0;
        for (const Foam::emParticle& p : cloud)
        {
            E += 0.5*p.mass()*Foam::magSqr(p.U());
            EXPECT_LT(p.U().x()*(p.id() == 0 ? 1 : -1), 0) << pc.name;
        }
        std::cout << "    " << pc.name << ": kinetic energy after/before - 1 = "
            << E/E0 - 1 << '\n';
        EXPECT_LE(E, E0*(1 + 3e-7)) << pc.name;
        EXPECT_GT(E, 0.9*E0) << pc.name;
    }
}


// ************************************************************************* //


// An effect named at zero strength is not evaluated, and the log says so
// beside the effects not simulated: magnetization with gamma 0 for every
// particle (in a dipole field), and the Lorentz force with E and B zero
// everywhere at every time (uniform, constant). With gamma 1e-3 the
// magnetization is evaluated, and a B that is zero now but varies in time
// keeps the Lorentz force. The particle (gamma 0, q/m 1 in the
// zero-strength cloud) moves as without the two forces: the same
// trajectory to the bit after 10 steps.
TEST(particlePhysics, effectsNamedAtZeroStrengthAreNotEvaluated)
{
    const std::string particle = "{ position (1.03 0.41 0.37); U (0.1 0 0); }";
    auto logOf = [&]
    (
        const std::string& name,
        const std::string& forces,
        const std::string& fields,
        const std::string& gamma,
        Foam::vector* end
    )
    {
        testCase tc
        (
            name,
            {
                {"system/controlDict", controlDict("0.1", "0.01")},
                {"constant/transportProperties", prescribedFlow()},
                {"0/U", uniformU("(0.2 0 0)")},
                {"constant/emCloudProperties", dynamicCloud
                (
                    particle, "drag { law Stokes; } " + forces, fields, "0.5",
                    "radius 1e-3; density 5000; specificCharge 1; gamma "
                  + gamma + "; species 1;"
                )}
            }
        );
        foamCase c(tc.dir());
        testing::internal::CaptureStdout();
        Foam::emParticleCloud cloud(c.fluid);
        run(c, cloud);
        std::cout.flush();
        *end = only(cloud).r();
        return testing::internal::GetCapturedStdout();
    };
    const std::string dipole =
        "magneticField { type dipole; moment (0 0 1e5); origin (1 0.5 -0.3); }"
        "\n";
    const std::string zeroE =
        "electricField { type uniform; value constant (0 0 0); }\n";
    Foam::vector xZero, xNone, xGamma, xVarying;

    const std::string zero = logOf
    (
        "zeroStrength", "lorentz {} magnetization {}",
        "magneticField { type uniform; value constant (0 0 0); }\n" + zeroE,
        "0", &xZero
    );
    EXPECT_NE(zero.find("named at zero strength, not evaluated: lorentz"
        " magnetization\n"), std::string::npos) << zero;

    const std::string none = logOf("noneNamed", "", "", "0", &xNone);
    EXPECT_NE(none.find("named at zero strength, not evaluated: -"),
        std::string::npos) << none;
    EXPECT_EQ(xZero, xNone);

    const std::string gamma = logOf
    (
        "gammaNonZero", "magnetization {}", dipole, "1e-3", &xGamma
    );
    EXPECT_NE(gamma.find("named at zero strength, not evaluated: -"),
        std::string::npos) << gamma;
    EXPECT_NE(xGamma, xNone);

    const std::string gammaZero = logOf
    (
        "gammaZero", "magnetization {}", dipole, "0", &xGamma
    );
    EXPECT_NE(gammaZero.find("named at zero strength, not evaluated:"
        " magnetization\n"), std::string::npos) << gammaZero;

    const std::string varying = logOf
    (
        "varyingB", "lorentz {}",
        "magneticField { type uniform;"
        " value table ((0 (0 0 0)) (1 (0 0 100))); }\n",
        "0", &xVarying
    );
    EXPECT_NE(varying.find("named at zero strength, not evaluated: -"),
        std::string::npos) << varying;
    EXPECT_NE(xVarying, xNone);
}
