/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    The runtime-selected pair laws (pairLaw.H) composed by pairLawSum
    (pairInteraction.H): bit for bit the kernel's previous composition
    emp::pairForce (pairForces.H) for the same coefficients, the
    spring-dashpot law bit for bit its kernel (springDashpotContact.H), and
    the errors of selecting an unknown contact model or a law that is not
    a contact law as one.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "testCase.H"
#include "emParticleCloud.H"
#include "pairInteraction.H"
#include "contactLaw.H"
#include "springDashpotContact.H"
#include "IStringStream.H"
#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace emptest;

namespace
{

//- A dictionary from its text, e.g. "Kp 50; pp 2;"
Foam::dictionary dict(const std::string& text)
{
    return Foam::dictionary(Foam::IStringStream(text)());
}


//- A contact law selected by the dictionary's 'model' from the contact
//  laws' table (contactLaw.H), as pairInteraction selects it.
//  Returned as an autoPtr<pairLaw>: PtrList<pairLaw>::append of an
//  autoPtr<contactLaw> would take the raw pointer (autoPtr's cast to T*)
//  and leave the temporary autoPtr to delete the law.
Foam::autoPtr<Foam::pairLaw> contact(const std::string& text)
{
    return Foam::autoPtr<Foam::pairLaw>(Foam::contactLaw::New(dict(text)));
}


//- One pair configuration: particle 0 is i, particle 1 is j
struct pairConfig
{
    Eigen::Vector3d rij;
    std::vector<Eigen::Vector3d> v;
    std::vector<double> R, m, Q, c;
};


//- Which distance class config k falls in
enum class gap { overlapping, touching, within, beyond, inside };

const char* gapName(const gap g)
{
    switch (g)
    {
        case gap::overlapping: return "overlapping";
        case gap::touching: return "touching";
        case gap::within: return "apart within the cut-off";
        case gap::beyond: return "beyond the cut-off";
        default: return "one inside the other";
    }
}


//- Random pair configurations, radii in [0.5, 1] (equal for every other
//  one), cycling over the distance classes: overlapping
//  (|R_i - R_j| < d < R_i + R_j), touching (d = R_i + R_j exactly, along an
//  axis), apart within the near-field cut-off (R_i + R_j < d < cutoff),
//  beyond it (cutoff <= d < 2 cutoff, every other one exactly at it,
//  along an axis), and one inside the other (d <= |R_i - R_j|, no contact
//  circle; d = 0 for equal radii). Velocities over four decades, so
//  friction both sticks and slips; masses, charges and species signs
//  random.
std::vector<pairConfig> configurations
(
    const int n,
    const double cutoff,
    const unsigned seed
)
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-1, 1), u01(0, 1);
    std::uniform_real_distribution<double> radius(0.5, 1);

    std::vector<pairConfig> configs;
    for (int k = 0; k < n; ++k)
    {
        pairConfig p;
        const double Ri = radius(gen);
        const double Rj = k % 2 ? Ri : radius(gen);
        p.R = std::vector<double>{Ri, Rj};
        p.m = std::vector<double>{0.5 + 1.5*u01(gen), 0.5 + 1.5*u01(gen)};
        p.Q = std::vector<double>{u(gen), u(gen)};
        const double ci = u(gen) < 0 ? -1 : 1, cj = u(gen) < 0 ? -1 : 1;
        p.c = std::vector<double>{ci, cj};
        const double speed = std::pow(10.0, -2 + 4*u01(gen));
        for (int i = 0; i < 2; ++i)
        {
            p.v.push_back(speed*Eigen::Vector3d(u(gen), u(gen), u(gen)));
        }

        Eigen::Vector3d dir(u(gen), u(gen), u(gen));
        dir.normalize();
        const double s = Ri + Rj, e = std::abs(Ri - Rj);
        switch (gap(k % 5))
        {
            case gap::overlapping:
                p.rij = (e + (s - e)*(0.01 + 0.98*u01(gen)))*dir;
                break;
            case gap::touching:
            {
                Eigen::Vector3d axis = Eigen::Vector3d::Zero();
                axis(k % 3) = u(gen) < 0 ? -1 : 1;
                p.rij = s*axis;
                break;
            }
            case gap::within:
                p.rij = (s + (cutoff - s)*(0.01 + 0.98*u01(gen)))*dir;
                break;
            case gap::beyond:
            {
                Eigen::Vector3d axis = Eigen::Vector3d::Zero();
                axis(k % 3) = 1;
                p.rij = k % 10 == 3 ? Eigen::Vector3d(cutoff*axis)
                  : Eigen::Vector3d(cutoff*(1 + u01(gen))*dir);
                break;
            }
            case gap::inside:
                p.rij = e*u01(gen)*dir;
                break;
        }
        configs.push_back(p);
    }
    return configs;
}


//- The force on i of the laws through pairLawSum, the per-particle weight
//  the product of the laws' weights (as pairInteraction::beginStep)
Eigen::Vector3d lawSum
(
    const Foam::PtrList<Foam::pairLaw>& laws,
    const pairConfig& p
)
{
    std::vector<double> w(2, 1.0);
    for (int i = 0; i < 2; ++i)
    {
        for (const Foam::pairLaw& law : laws)
        {
            w[i] *= law.weight(p.R[i], p.m[i], p.Q[i], p.c[i]);
        }
    }
    const std::vector<long> id{0, 1};
    return Foam::pairLawSum{p.v, p.R, p.m, w, id, laws}(0, 1, p.rij);
}


//- Expect pairLawSum and emp::pairForce to agree bit for bit, component by
//  component, on every configuration; returns the number of configurations
//  with a nonzero force
int expectBitForBit
(
    const std::string& what,
    const Foam::PtrList<Foam::pairLaw>& laws,
    const emp::PairForceCoeffs& coeffs,
    const emp::NearFieldBasis basis,
    const std::vector<pairConfig>& configs
)
{
    int nNonzero = 0;
    for (std::size_t k = 0; k < configs.size(); ++k)
    {
        const pairConfig& p = configs[k];
        const double wij =
            emp::nearFieldStrength(basis, p.R[0], p.m[0], p.Q[0], p.c[0])
           *emp::nearFieldStrength(basis, p.R[1], p.m[1], p.Q[1], p.c[1]);
        const Eigen::Vector3d kernel = emp::pairForce
        (
            p.rij, p.v[1] - p.v[0], p.R[0], p.R[1], wij, coeffs
        );
        const Eigen::Vector3d law = lawSum(laws, p);
        for (int a = 0; a < 3; ++a)
        {
            EXPECT_EQ(law(a), kernel(a))
                << what << ", configuration " << k << " ("
                << gapName(gap(k % 5)) << "), component " << a
                << ", rij " << p.rij.transpose() << " Ri " << p.R[0]
                << " Rj " << p.R[1];
        }
        if (kernel != Eigen::Vector3d::Zero())
        {
            ++nNonzero;
        }
    }
    return nNonzero;
}


//- Coefficients of the kernel side, as the dictionaries below give them
const double Kp = 50, pp = 2, Estar = 100;
const double Kf = 20, muS = 0.3, muD = 0.2, h = 1e-2;
const double a1 = 1e-3, beta1 = 2, a2 = 2e-3, beta2 = 4, cutoff = 2.5;

const std::string overlapDict = "Kp 50; pp 2;";
const std::string hertzDict = "Estar 100;";
const std::string frictionDict = "Kf 20; muS 0.3; muD 0.2;";
std::string nearFieldDict(const std::string& basis)
{
    return
        "basis " + basis + "; a1 1e-3; beta1 2; a2 2e-3; beta2 4;"
        " cutoff 2.5;";
}

emp::PairForceCoeffs kernelCoeffs
(
    const emp::ContactModel model,
    const bool withFriction,
    const bool withNearField
)
{
    emp::PairForceCoeffs c;
    c.contactModel = model;
    c.overlap = {Kp, pp};
    c.hertz = {Estar};
    c.withFriction = withFriction;
    c.friction = {Kf, muS, muD, h};
    c.withNearField = withNearField;
    c.nearField = {a1, beta1, a2, beta2, cutoff};
    return c;
}

const int nConfigs = 500;

//- The list of valid names in a selection error: the text after "Valid"
std::string validNames(const std::string& message)
{
    const std::size_t at = message.find("Valid");
    return at == std::string::npos ? "" : message.substr(at);
}

} // End anonymous namespace


// Overlap contact + friction + near field, as the cloud lists them
// (contact, friction, near field): the laws add their terms in the order
// the kernel's pairForce() does, each term from the same kernel function
// with the same arguments, so the sums agree bit for bit (EXPECT_EQ, no
// tolerance) in and out of contact, sticking and sliding, within and
// beyond the cut-off. The configurations are checked to cover both
// friction branches and the near field alone.
TEST(pairLaw, overlapFrictionNearFieldEqualPairForce)
{
    Foam::PtrList<Foam::pairLaw> laws;
    laws.append(contact("model overlap; " + overlapDict));
    laws.append(Foam::pairLaw::New("friction", dict(frictionDict), "pair law"));
    laws.append
    (
        Foam::pairLaw::New("nearField", dict(nearFieldDict("mass")), "pair law")
    );
    for (Foam::pairLaw& law : laws)
    {
        law.setSubStep(h);
    }
    ASSERT_TRUE(laws[0].contact());
    ASSERT_FALSE(laws[1].contact());
    ASSERT_FALSE(laws[2].contact());

    const std::vector<pairConfig> configs = configurations(nConfigs, cutoff, 1);
    const emp::PairForceCoeffs coeffs =
        kernelCoeffs(emp::ContactModel::overlap, true, true);
    const int nNonzero = expectBitForBit
    (
        "overlap + friction + nearField", laws, coeffs,
        emp::NearFieldBasis::mass, configs
    );

    // Coverage: contact with sticking and with sliding friction, and the
    // near field without contact
    int nStick = 0, nSlip = 0, nNearOnly = 0;
    for (const pairConfig& p : configs)
    {
        const double d = p.rij.norm();
        const double fn =
            emp::overlapContactForce(d, p.R[0], p.R[1], coeffs.overlap);
        const Eigen::Vector3d vt = emp::tangentialVelocity
        (
            p.v[1] - p.v[0], emp::unitNormal(p.rij, d)
        );
        if (fn > 0)
        {
            ++((Kf*h*vt).norm() < muS*fn ? nStick : nSlip);
        }
        else if (d > 0 && d < cutoff)
        {
            ++nNearOnly;
        }
    }
    std::cout << "    " << nNonzero << " of " << configs.size()
        << " nonzero, " << nStick << " sticking, " << nSlip << " sliding, "
        << nNearOnly << " near field only\n";
    EXPECT_GT(nStick, 10);
    EXPECT_GT(nSlip, 10);
    EXPECT_GT(nNearOnly, 10);
}


// Hertz contact + friction: as above, the normal force of Eq. (10.7).
// Friction needs the sub-step: the law's setSubStep(h) is the kernel's
// friction.dt = h.
TEST(pairLaw, hertzFrictionEqualPairForce)
{
    Foam::PtrList<Foam::pairLaw> laws;
    laws.append(contact("model Hertz; " + hertzDict));
    laws.append(Foam::pairLaw::New("friction", dict(frictionDict), "pair law"));
    for (Foam::pairLaw& law : laws)
    {
        law.setSubStep(h);
    }
    const int nNonzero = expectBitForBit
    (
        "Hertz + friction", laws,
        kernelCoeffs(emp::ContactModel::Hertz, true, false),
        emp::NearFieldBasis::mass, configurations(nConfigs, cutoff, 2)
    );
    EXPECT_GT(nNonzero, nConfigs/5);
}


// The overlap law alone: -fn n of Eqs. (5.2)-(5.4), zero apart and when one
// sphere is inside the other (no contact circle)
TEST(pairLaw, overlapAloneEqualsPairForce)
{
    Foam::PtrList<Foam::pairLaw> laws;
    laws.append(contact("model overlap; " + overlapDict));
    const int nNonzero = expectBitForBit
    (
        "overlap", laws,
        kernelCoeffs(emp::ContactModel::overlap, false, false),
        emp::NearFieldBasis::mass, configurations(nConfigs, cutoff, 3)
    );
    EXPECT_GT(nNonzero, nConfigs/10);
}


// The near field alone (contact model none: no contact law in the list), in
// each of the four bases of the pair weight: the weight of a particle is
// the product of the laws' weights, here the near field's s = b c alone,
// so w_i w_j is the kernel's s_i s_j exactly
TEST(pairLaw, nearFieldAloneEqualsPairForce)
{
    const std::pair<const char*, emp::NearFieldBasis> bases[] =
    {
        {"mass", emp::NearFieldBasis::mass},
        {"area", emp::NearFieldBasis::area},
        {"volume", emp::NearFieldBasis::volume},
        {"charge", emp::NearFieldBasis::charge}
    };
    for (const auto& basis : bases)
    {
        Foam::PtrList<Foam::pairLaw> laws;
        laws.append
        (
            Foam::pairLaw::New
            (
                "nearField", dict(nearFieldDict(basis.first)), "pair law"
            )
        );
        const int nNonzero = expectBitForBit
        (
            std::string("nearField, basis ") + basis.first, laws,
            kernelCoeffs(emp::ContactModel::none, false, true),
            basis.second, configurations(nConfigs, cutoff, 4)
        );
        EXPECT_GT(nNonzero, nConfigs/2) << basis.first;
    }
}


// The spring-dashpot law through pairLawSum is -f_n n with f_n of
// emp::springDashpotNormalForce for the pair's radii and masses, bit for
// bit, for a damped (e = 0.5) and an elastic (e = 1) contact; zero apart
// and touching, and zero for coincident centres (n = 0). k_n = 10 N/m makes
// the dashpot outweigh the spring in some separating configurations (the
// slightly attractive end of a damped contact).
TEST(pairLaw, springDashpotEqualsItsKernel)
{
    for (const double e : {0.5, 1.0})
    {
        Foam::PtrList<Foam::pairLaw> laws;
        laws.append
        (
            contact("model springDashpot; kn 10; e " + std::to_string(e) + ";")
        );
        ASSERT_TRUE(laws[0].contact());
        const emp::SpringDashpotCoeffs coeffs{10, e};

        const std::vector<pairConfig> configs =
            configurations(nConfigs, cutoff, 5);
        int nRepulsive = 0, nAttractive = 0;
        for (std::size_t k = 0; k < configs.size(); ++k)
        {
            const pairConfig& p = configs[k];
            const Eigen::Vector3d vij = p.v[1] - p.v[0];
            const double d = p.rij.norm();
            const Eigen::Vector3d n = emp::unitNormal(p.rij, d);
            const double fn = emp::springDashpotNormalForce
            (
                p.rij, vij, d, n, p.R[0], p.R[1], p.m[0], p.m[1], coeffs
            );
            const Eigen::Vector3d kernel = -fn*n;
            const Eigen::Vector3d law = lawSum(laws, p);
            for (int a = 0; a < 3; ++a)
            {
                EXPECT_EQ(law(a), kernel(a))
                    << "e " << e << ", configuration " << k << " ("
                    << gapName(gap(k % 5)) << "), component " << a;
            }
            if (fn > 0)
            {
                ++nRepulsive;
            }
            else if (fn < 0)
            {
                ++nAttractive;
            }
        }
        // Contact both pushing and (separating fast, e < 1) pulling
        EXPECT_GT(nRepulsive, 10) << e;
        if (e < 1)
        {
            EXPECT_GT(nAttractive, 0) << e;
        }
    }
}


// An unknown contact model is an error that names it and lists the valid
// contact laws, and only those (contact laws have a table of their own,
// contactLaw.H: friction and nearField are not offered)
TEST(pairLaw, unknownContactModelListsTheContactLaws)
{
    Foam::FatalIOError.throwExceptions();
    std::string message;
    try
    {
        contact("model bouncy; kn 1e4; e 0.5;");
    }
    catch (const Foam::error& err)
    {
        message = err.message();
    }
    EXPECT_NE(message.find("contact model"), std::string::npos) << message;
    EXPECT_NE(message.find("bouncy"), std::string::npos) << message;
    const std::string valid = validNames(message);
    for (const char* name : {"overlap", "Hertz", "springDashpot"})
    {
        EXPECT_NE(valid.find(name), std::string::npos)
            << name << " in: " << message;
    }
    for (const char* name : {"friction", "nearField"})
    {
        EXPECT_EQ(valid.find(name), std::string::npos)
            << name << " in: " << message;
    }
}


// A law that sets no normal force (friction, nearField) named as the
// contact model of a cloud's pairInteractions is refused: it is not a
// contact law, and the message lists the contact laws only. The contact
// dictionary holds every key of both laws, so that a missing key cannot be
// what stops the cloud.
TEST(pairLaw, nonContactLawAsContactModelIsAnError)
{
    Foam::FatalIOError.throwExceptions();
    for (const std::string model : {"friction", "nearField"})
    {
        testCase tc
        (
            "pairLawContact_" + model,
            {
                {"constant/emCloudProperties", {"dictionary",
                    cloudProperties
                    (
                        "dynamic",
                        "{ position (1 0.5 0.5); U (0 0 0); }"
                    )
                  + "integration { phi 0.5; tolerance 1e-12;"
                    " maxIterations 50; }\n"
                    "forces {}\n"
                    "pairInteractions { contact { model " + model + "; "
                  + frictionDict + " " + nearFieldDict("mass") + " } }\n"}}
            }
        );
        foamCase c(tc.dir());
        const std::string message = cloudError(c);
        EXPECT_NE(message.find("contact model"), std::string::npos)
            << message;
        EXPECT_NE(message.find(model), std::string::npos) << message;
        const std::string valid = validNames(message);
        for (const char* name : {"overlap", "Hertz", "springDashpot"})
        {
            EXPECT_NE(valid.find(name), std::string::npos)
                << name << " in: " << message;
        }
        for (const char* name : {"friction", "nearField"})
        {
            EXPECT_EQ(valid.find(name), std::string::npos)
                << name << " in: " << message;
        }
    }
}


// ************************************************************************* //
