/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    The dipole pair law (dipolePairLaw.H, kernels/dipoleForce.H) through
    the whole cloud, stepped with evolve(): momentum of a cloud of induced
    dipoles in contact, energy without drag against the shifted dipole
    potential at the integrator's order, and two particles released
    nearly side by side that end head to tail along the field; two
    particles of different contrasts against the closed form.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include "emParticleCloud.H"
#include "dipoleForce.H"
#include "eigenVector.H"
#include <cmath>
#include <sstream>
#include <vector>

using namespace emptest;

namespace
{

//- Radius, density, contrast and the applied B [T] along z
const double R = 1e-3, rho = 5000, beta = 0.5, Bz = 0.03;

//- The cut-off in contact distances
const double cutoff = 4;

std::string str(const double x)
{
    std::ostringstream os;
    os.precision(17);
    os << x;
    return os.str();
}

//- The emCloudProperties of particles 'particles' with the dipole law (a
//  magnetic fluid of mu_r 1), the contact law 'contact', the forces
//  'forces' and 'subSteps' particle sub-steps per fluid step
std::string dipoleCloud
(
    const std::string& particles,
    const std::string& contact,
    const std::string& forces,
    const int subSteps
)
{
    return
        cloudProperties
        (
            "dynamic", particles, "walls { type rebound; e 1; }",
            "radius " + str(R) + "; density " + str(rho)
          + "; charge 0; gamma 0; species 1;"
        )
      + "integration { phi 0.5; tolerance 1e-14; maxIterations 100;"
        " subSteps " + std::to_string(subSteps) + "; }\n"
        "forces { " + forces + " }\n"
        "magneticField { type uniform; value constant (0 0 " + str(Bz)
      + "); }\n"
        "pairInteractions { contact { " + contact + " }\n"
        " dipole { field magnetic; fluidRelativePermeability 1; beta "
      + str(beta) + "; cutoff " + str(cutoff) + "; } }\n";
}

//- The case files: still fluid, endTime and deltaT, the cloud
std::map<std::string, std::pair<std::string, std::string>> caseFiles
(
    const std::string& endTime,
    const std::string& deltaT,
    const std::string& cloud
)
{
    return withStillFluid
    ({
        {"system/controlDict", controlDictFile(endTime, deltaT)},
        {"constant/emCloudProperties", {"dictionary", cloud}}
    });
}

//- The moment every particle carries: 4 pi beta R^3 B/mu0
Eigen::Vector3d moment()
{
    return emp::inducedMoment
    (
        beta, R, Eigen::Vector3d(0, 0, Bz), emp::magneticCoupling(1)
    );
}

//- Kinetic energy plus the shifted dipole energy of the cloud (all pairs)
double totalEnergy(const Foam::emParticleCloud& cloud)
{
    std::vector<Eigen::Vector3d> x;
    double E = 0;
    for (const Foam::emParticle& p : cloud)
    {
        E += 0.5*p.mass()*Foam::magSqr(p.U());
        x.push_back(Foam::toEigen(p.r()));
    }
    const Eigen::Vector3d mu = moment();
    const emp::DipoleCoeffs coeffs{emp::magneticCoupling(1), cutoff*2*R};
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        for (std::size_t j = i + 1; j < x.size(); ++j)
        {
            const Eigen::Vector3d r(x[j] - x[i]);
            E += emp::dipoleEnergy(r/r.norm(), r.norm(), mu, mu, coeffs);
        }
    }
    return E;
}

//- Two particles at 2.5 R, 75 degrees from the field, released at rest
//  without drag or contact; h = deltaT/subSteps. Returns the largest
//  |E - E0| over the run and (in speed) the final speed of particle 0
double energyDrift(const int subSteps, double& speed)
{
    const double theta = 75*M_PI/180, d = 2.5*R;
    testCase tc
    (
        "dipoleEnergy" + std::to_string(subSteps),
        caseFiles
        (
            "0.2", "0.002",
            dipoleCloud
            (
                "{ position (1 0.5 0.5); U (0 0 0); }\n"
                "{ position (" + str(1 + d*std::sin(theta)) + " 0.5 "
              + str(0.5 + d*std::cos(theta)) + "); U (0 0 0); }",
                "model none;", "", subSteps
            )
        )
    );
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);
    const double E0 = totalEnergy(cloud);
    double drift = 0;
    while (c.runTime.loop())
    {
        c.fluid.solve();
        cloud.evolve();
        drift = std::max(drift, std::abs(totalEnergy(cloud) - E0));
    }
    speed = Foam::mag(cloud.first()->U());
    std::cout << "    " << subSteps << " sub-steps of 2e-3 s: E0 " << E0
        << " J, largest |E - E0| " << drift << " J, final speed " << speed
        << " m/s\n";
    return drift;
}

} // End anonymous namespace


// Energy without drag: two induced dipoles at 2.5 R, 75 degrees from the
// field (the radial force repels beyond the magic angle, the tangential
// part turns the pair), released at rest, no contact law, no drag. Over
// 0.2 s they separate past the cut-off (rc = 8 R): the shifted potential
// turns into kinetic energy, E0 = U(2.5 R) = 1.3e-7 J. Kinetic plus the
// shifted dipole energy (the force's potential, dipoleForce.H) is
// conserved up to the trapezoidal rule's error, second order in h: halving
// h divides the largest |E - E0| by 4 (tolerance 3 to 5.5), and it is
// below 1e-3 E0 at h = 1e-4 s. The pair did convert its energy: the
// final speed is sqrt(E0/m) to 1 % (the shifted potential is zero beyond
// rc).
TEST(dipoleCloud, energyIsConservedAtTheIntegratorsOrder)
{
    double v1 = 0, v2 = 0;
    const double coarse = energyDrift(10, v1);
    const double fine = energyDrift(20, v2);
    const double mu2 = moment().squaredNorm();
    const double E0 =
        emp::dipoleEnergy
        (
            Eigen::Vector3d(std::sin(75*M_PI/180), 0, std::cos(75*M_PI/180)),
            2.5*R, moment(), moment(),
            {emp::magneticCoupling(1), cutoff*2*R}
        );
    ASSERT_GT(E0, 0);
    ASSERT_GT(mu2, 0);
    const double ratio = coarse/fine;
    std::cout << "    drift ratio h/(h/2) " << ratio << '\n';
    EXPECT_GT(ratio, 3);
    EXPECT_LT(ratio, 5.5);
    EXPECT_LT(fine, 1e-3*E0);
    const double m = rho*4.0/3.0*M_PI*R*R*R;
    EXPECT_NEAR(v2, std::sqrt(E0/m), 0.01*std::sqrt(E0/m));
}


// Momentum of a cloud: 27 induced dipoles on a 3 x 3 x 3 lattice of
// spacing 2.6 R jittered by up to 0.2 R (every pair within the cut-off),
// linear spring-dashpot contact (e 0.7), no drag: they attract into chains and collide. The pair
// forces are antisymmetric bit for bit (dipoleForce.H, contact laws), so
// the total momentum (zero at the start) changes only by round-off: below
// 1e-12 of the sum of |m v| after 200 sub-steps, while that sum grows
// from zero (the cloud does move) and some pairs come into contact.
TEST(dipoleCloud, cloudConservesMomentum)
{
    std::ostringstream particles;
    unsigned seed = 12345;
    auto jitter = [&seed]()
    {
        seed = seed*1103515245u + 12345u;
        return 0.2*R*((seed >> 8)%2001/1000.0 - 1);
    };
    for (int i = 0; i < 27; ++i)
    {
        particles << "{ position ("
            << str(1 + 2.6*R*(i % 3 - 1) + jitter()) << ' '
            << str(0.5 + 2.6*R*((i/3) % 3 - 1) + jitter()) << ' '
            << str(0.5 + 2.6*R*(i/9 - 1) + jitter()) << "); U (0 0 0); }\n";
    }
    testCase tc
    (
        "dipoleMomentum",
        caseFiles
        (
            "0.02", "1e-3",
            dipoleCloud
            (
                particles.str(), "model springDashpot; kn 100; e 0.7;", "", 10
            )
        )
    );
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);
    Foam::vector P(Foam::Zero);
    double scale = 0;
    while (c.runTime.loop())
    {
        c.fluid.solve();
        cloud.evolve();
    }
    double closest = GREAT;
    std::vector<Foam::point> x;
    for (const Foam::emParticle& p : cloud)
    {
        P += p.mass()*p.U();
        scale += p.mass()*Foam::mag(p.U());
        for (const Foam::point& y : x)
        {
            closest = std::min(closest, double(Foam::mag(y - p.r())));
        }
        x.push_back(p.r());
    }
    std::cout << "    27 dipoles: |P| " << Foam::mag(P) << ", sum |m v| "
        << scale << " kg m/s, closest pair " << closest/(2*R) << " x 2R\n";
    ASSERT_EQ(cloud.size(), 27);
    EXPECT_GT(scale, 1e-9);
    EXPECT_LT(Foam::mag(P), 1e-12*scale);
    EXPECT_LT(closest, 2*R);
}


// Two materials: particles head to tail along B = 0.03 T (z), centres
// d = 2.5 R apart, particle 0 of its own contrast beta 0.2 ('beta' in its
// entry), particle 1 of the law's 0.5 (the cloud-wide default). Their
// moments m_i = 4 pi beta_i R^3 B/mu0 differ, and the force on 1 is the
// shifted closed form -3 mu0 m0 m1/(2 pi d^4) (1 - (d/rc)^4) along z
// (attraction, dipoleForce.H). Released at rest without drag or contact,
// over one step of 1e-4 s each gains F dt/m, equal and opposite, to
// 1e-3 (in the step they move 1e-7 of d: the force changes by 1e-4 of
// itself). Both with the law's beta the force would be 2.5 times this,
// both with 0.2 0.4 times. The particles keep the contrasts they were
// given.
TEST(dipoleCloud, pairOfTwoContrastsMatchesTheClosedForm)
{
    const double d = 2.5*R, beta0 = 0.2;
    testCase tc
    (
        "dipoleTwoContrasts",
        caseFiles
        (
            "1e-4", "1e-4",
            dipoleCloud
            (
                "{ position (1 0.5 0.5); U (0 0 0); beta " + str(beta0)
              + "; }\n{ position (1 0.5 " + str(0.5 + d) + "); U (0 0 0); }",
                "model none;", "", 10
            )
        )
    );
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);
    while (c.runTime.loop())
    {
        c.fluid.solve();
        cloud.evolve();
    }
    const double k = emp::magneticCoupling(1);
    const Eigen::Vector3d B(0, 0, Bz);
    const double m0 = emp::inducedMoment(beta0, R, B, k).z();
    const double m1 = emp::inducedMoment(beta, R, B, k).z();
    const double rc = cutoff*2*R;
    const double F =
        -3*k*m0*m1/(2*M_PI*std::pow(d, 4))*(1 - std::pow(d/rc, 4));
    const double mass = rho*4.0/3.0*M_PI*R*R*R;
    ASSERT_EQ(cloud.size(), 2);
    double Uz[2] = {0, 0}, betas[2] = {0, 0};
    for (const Foam::emParticle& p : cloud)
    {
        Uz[p.id()] = p.U().z();
        betas[p.id()] = p.beta();
    }
    const double expected = F*1e-4/mass;
    std::cout << "    two contrasts: U_z " << Uz[0] << ", " << Uz[1]
        << " m/s, closed form -/+ " << expected << " m/s\n";
    ASSERT_LT(expected, 0);
    EXPECT_NEAR(Uz[1], expected, 1e-3*std::abs(expected));
    EXPECT_NEAR(Uz[0], -expected, 1e-3*std::abs(expected));
    EXPECT_EQ(betas[0], beta0);
    EXPECT_EQ(betas[1], beta);
}


// Two particles released nearly side by side (centres 2.2 R apart, the
// line of centres 80 degrees from the field B = 0.03 T along z), in a
// viscous fluid at rest (Stokes drag, mu 10 Pa s), spring-dashpot contact:
// the radial force first repels them (beyond the magic angle), the
// tangential part turns the pair towards the field, and they come into
// contact head to tail (overdamped, along the dipole field's lines
// r ~ sin(theta) sqrt(cos(theta))). At the end the line of centres is
// within 3 degrees of the field (cos > 0.9986) and the centres are in
// contact (2R to 2 %). Exactly side by side is an unstable equilibrium
// (no tangential force): the 10 degrees offset starts the turn.
TEST(dipoleCloud, sideBySideTurnsHeadToTail)
{
    const double theta = 80*M_PI/180, d = 2.2*R;
    testCase tc
    (
        "dipoleSideBySide",
        caseFiles
        (
            "8", "0.01",
            dipoleCloud
            (
                "{ position (1 0.5 0.5); U (0 0 0); }\n"
                "{ position (" + str(1 + d*std::sin(theta)) + " 0.5 "
              + str(0.5 + d*std::cos(theta)) + "); U (0 0 0); }",
                "model springDashpot; kn 100; e 0.5;",
                "drag { law Stokes; }", 10
            )
        )
    );
    foamCase c(tc.dir());
    Foam::emParticleCloud cloud(c.fluid);
    double farthest = 0;
    Foam::vector r(Foam::Zero);
    while (c.runTime.loop())
    {
        c.fluid.solve();
        cloud.evolve();
        Foam::point x[2];
        for (const Foam::emParticle& p : cloud)
        {
            x[p.id()] = p.r();
        }
        r = x[1] - x[0];
        farthest = std::max(farthest, double(Foam::mag(r)));
    }
    const double cosTheta = std::abs(r.z())/Foam::mag(r);
    std::cout << "    side by side -> |cos| " << cosTheta << ", distance "
        << Foam::mag(r)/(2*R) << " x 2R, farthest " << farthest/(2*R)
        << " x 2R\n";
    EXPECT_GT(cosTheta, 0.9986);
    EXPECT_NEAR(Foam::mag(r), 2*R, 0.02*2*R);
    // They did move apart first (the repulsion beyond the magic angle)
    EXPECT_GT(farthest, 1.2*d);
}


// ************************************************************************* //
