/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "fdSettings.H"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace emp
{
namespace fd
{

namespace
{

bool onOff(const InputFile& in, const std::string& key, const bool deflt)
{
    return in.word(key, {"on", "off"}, deflt ? "on" : "off") == "on";
}


void readFluid(const InputFile& in, FDSettings& s)
{
    s.boxLength = in.vector("boxLength", Range::positive());
    const std::vector<double> n =
        in.numbers("cells", 3, Range::closed(2, 4096));
    for (int dir = 0; dir < 3; ++dir)
    {
        if (n[dir] != std::floor(n[dir]))
        {
            in.fail("cells", "expected integers in [2, 4096]");
        }
        s.cells[dir] = static_cast<int>(n[dir]);
    }
    s.rhoFluid = in.scalar("rhoFluid", Range::positive());
    s.mu = in.scalar("mu", Range::positive());
    s.fluidVelocity = in.vector("fluidVelocity");
    s.boundaryVelocity = in.vector("boundaryVelocity");
    s.flowSolved =
        in.word("flow", {"solved", "prescribed"}, "solved") == "solved";
    s.convection = onOff(in, "convection", true);
    s.fluidSweeps = in.integer("fluidSweeps", 1, 1000, 1);
}


void readCharge(const InputFile& in, FDSettings& s)
{
    static const std::pair<const char*, ChargeKind> kinds[] =
    {
        {"charge", ChargeKind::charge},
        {"chargeDensity", ChargeKind::chargeDensity},
        {"specificCharge", ChargeKind::specificCharge}
    };

    int given = 0;
    for (const auto& kind : kinds)
    {
        if (in.found(kind.first))
        {
            ++given;
            s.chargeKind = kind.second;
            s.chargeValue = in.scalar(kind.first, Range::any());
        }
    }
    if (given != 1)
    {
        in.fail
        (
            "charge",
            "give exactly one of charge [C], chargeDensity [C/m^3] and "
            "specificCharge [C/kg] (any real value)"
        );
    }
}


void readPairForces(const InputFile& in, FDSettings& s)
{
    PairForceCoeffs& c = s.pair;
    c.contactModel = contactModel
    (
        in.word("contactModel", {"none", "overlap", "Hertz"}, "none")
    );
    if (c.contactModel == ContactModel::overlap)
    {
        c.overlap.Kp = in.scalar("Kp", Range::positive());
        c.overlap.pp = in.scalar("pp", Range::positive());
    }
    else if (c.contactModel == ContactModel::Hertz)
    {
        c.hertz.Estar = in.scalar("Estar", Range::positive());
    }

    c.withFriction = onOff(in, "friction", false);
    if (c.withFriction)
    {
        if (c.contactModel == ContactModel::none)
        {
            in.fail
            (
                "friction", "friction on needs contactModel overlap or Hertz"
            );
        }
        c.friction.Kf = in.scalar("Kf", Range::nonNegative());
        c.friction.muS = in.scalar("muS", Range::nonNegative());
        c.friction.muD = in.scalar("muD", Range::nonNegative());
        c.friction.dt = 0;
    }
    c.withNearField = false;
}


//- The periodic box must hold the placement (2 (2 R + minGap),
//  randomPacking.H) and the neighbour search (3 (range + skin),
//  neighbourSearch.H) in every direction
void checkPeriodicFit(const InputFile& in, const FDSettings& s)
{
    const double L = s.boxLength.minCoeff();
    const double packing = 2*(2*s.radius + s.minGap);
    const double range = interactionRange(s.radius, s.pair);
    const double search = range > 0 ? 3*(range + s.neighbourSkin) : 0;
    if (std::max(packing, search) > L)
    {
        std::ostringstream msg;
        msg << "too large for the periodic box: its smallest length " << L
            << " must be at least 2 (2 radius + minGap) = " << packing;
        if (range > 0)
        {
            msg << " and 3 (2 radius + neighbourSkin) = " << search;
        }
        in.fail("radius", msg.str());
    }
}


void readParticles(const InputFile& in, FDSettings& s)
{
    s.nParticles = in.integer("nParticles", 0, 10000000);
    s.radius = 0;
    s.rhoParticle = 0;
    s.particleVelocity.setZero();
    s.chargeKind = ChargeKind::charge;
    s.chargeValue = 0;
    s.dragLawType = DragLawType::constant;
    s.Cd = 0;
    s.pair = PairForceCoeffs();
    s.pair.contactModel = ContactModel::none;
    s.pair.withFriction = false;
    s.pair.withNearField = false;
    s.gamma = 0;
    s.seed = 1;
    s.minGap = 0;
    s.neighbourRefresh = 0;
    if (s.nParticles == 0)
    {
        s.neighbourSkin = 0;
        return;
    }

    s.radius = in.scalar("radius", Range::positive());
    s.rhoParticle = in.scalar("rhoParticle", Range::positive());
    s.particleVelocity = in.vector("particleVelocity");
    readCharge(in, s);
    s.gamma = in.scalar("gamma", Range::any(), 0);
    s.dragLawType =
        dragLawType(in.word("dragLaw", {"constant", "Chow", "Stokes"}));
    if (s.dragLawType == DragLawType::constant)
    {
        s.Cd = in.scalar("Cd", Range::nonNegative());
    }
    readPairForces(in, s);
    s.seed = in.integer("seed", 0, 2147483647, 1);
    s.minGap = in.scalar("minGap", Range::nonNegative(), 0);
    s.neighbourSkin =
        in.scalar("neighbourSkin", Range::nonNegative(), 0.5*s.radius);
    s.neighbourRefresh = in.integer("neighbourRefresh", 0, 1000000000, 0);
    checkPeriodicFit(in, s);
}


void readFields(const InputFile& in, FDSettings& s)
{
    s.rveCase = 0;
    if (in.found("case"))
    {
        s.rveCase = in.integer("case", 1, 6);
        if (in.found("E") || in.found("B"))
        {
            in.fail("case", "give either case (1..6) or E and B, not both");
        }
        rveCaseFields(s.rveCase, s.E, s.B);
    }
    else
    {
        if (!in.found("E") && !in.found("B"))
        {
            in.fail("E", "missing: give E and B (3 numbers each) or case 1..6");
        }
        s.E = in.vector("E");
        s.B = in.vector("B");
    }

    s.gradB.setZero();
    if (in.found("gradB"))
    {
        const std::vector<double> g = in.numbers("gradB", 9, Range::any());
        for (int k = 0; k < 9; ++k)
        {
            s.gradB(k/3, k % 3) = g[k];
        }
    }
}


void readTimeStepping(const InputFile& in, FDSettings& s)
{
    s.endTime = in.scalar("endTime", Range::positive());
    s.dt = in.scalar("dt", Range::positive());

    StepControlCoeffs& c = s.control;
    c.dtMax = in.scalar("dtMax", {s.dt, HUGE_VAL, false, true});
    c.dtMin = in.scalar("dtMin", {0, s.dt, true, true}, 1e-12);
    c.tol = in.scalar("tol", Range::positive(), 1e-3);
    c.Kd = in.integer("Kd", 1, 1000, 10);
    c.p = in.scalar("p", Range::positive(), 2);
    c.growthMax = in.scalar("growthMax", {1, HUGE_VAL, false, true}, 2);
    c.shrinkMin = in.scalar("shrinkMin", {0, 1, true, false}, 0.2);

    s.phi = in.scalar("phi", Range::closed(0, 1), 0.5);
    s.weightFluid = in.scalar("weightFluid", Range::nonNegative(), 0.5);
    s.weightParticles =
        in.scalar("weightParticles", Range::nonNegative(), 0.5);
    if (!(s.weightFluid + s.weightParticles > 0))
    {
        in.fail("weightFluid", "weightFluid + weightParticles must be > 0");
    }
    s.writeInterval = in.scalar("writeInterval", Range::nonNegative(), 0);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

DragLaw FDSettings::dragLaw() const
{
    return dragLawType == DragLawType::constant
      ? DragLaw(Cd)
      : DragLaw(dragLawType);
}


double FDSettings::particleMass(const double R) const
{
    return rhoParticle*4.0/3.0*M_PI*R*R*R;
}


double FDSettings::particleCharge(const double R) const
{
    switch (chargeKind)
    {
        case ChargeKind::charge:
            return chargeValue;
        case ChargeKind::chargeDensity:
            return chargeValue*4.0/3.0*M_PI*R*R*R;
        case ChargeKind::specificCharge:
            return chargeValue*particleMass(R);
    }
    return 0;
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void rveCaseFields(const int rveCase, Eigen::Vector3d& E, Eigen::Vector3d& B)
{
    static const double Bz[6] = {0, 0, 1, 10, 100, 1000};
    if (rveCase < 1 || rveCase > 6)
    {
        std::ostringstream msg;
        msg << "rveCaseFields: case " << rveCase << " is not in [1, 6]";
        throw std::invalid_argument(msg.str());
    }
    E = Eigen::Vector3d(0, 0, rveCase == 1 ? 0 : 1);
    B = Eigen::Vector3d(0, 0, Bz[rveCase - 1]);
}


FDSettings readSettings(const InputFile& in)
{
    FDSettings s;
    readFluid(in, s);
    readParticles(in, s);
    if (s.nParticles > 0)
    {
        readFields(in, s);
    }
    else
    {
        s.rveCase = 0;
        s.E.setZero();
        s.B.setZero();
        s.gradB.setZero();
    }
    readTimeStepping(in, s);
    in.checkAllUsed();
    return s;
}


FDSettings readSettings(const std::string& fileName)
{
    return readSettings(InputFile(fileName));
}

} // End namespace fd
} // End namespace emp

// ************************************************************************* //
