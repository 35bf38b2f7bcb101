/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Fluid drag on a sphere of radius R, Eq. (6.5):

        F = 1/2 rho_f C_D |u - v| (u - v) A,    A = pi R^2,
        Re = 2 R rho_f |u - v| / mu,

    u the fluid velocity at the particle, v the particle velocity. The force
    is written F = beta (u - v) so that a time integrator can treat it
    implicitly. With |u - v| = Re mu/(2 R rho_f),

        beta = 1/2 rho_f C_D |u - v| A = pi/4 mu R (C_D Re),

    and C_D Re is finite at Re = 0 for the laws with C_D ~ 24/Re: beta tends
    to Stokes' 6 pi mu R as the slip vanishes, with no division by zero.
    mu must be positive.

    Laws, selected by name (dragLawType):
        constant  C_D given.
        Stokes    C_D = 24/Re.
        Chow      (Sec. 6, Remark 2)
                      0   < Re <= 1     24/Re
                      1   < Re <= 400   24/Re^0.646
                      400 < Re <= 3e5   0.5
                      3e5 < Re <= 2e6   0.000366 Re^0.4275
                      2e6 < Re          0.18
                  As tabulated it is continuous at Re = 1 only. At Re = 400
                  it jumps from 0.50036 to 0.5 (-0.07 %), at 3e5 from 0.5 to
                  0.08034 (the drag crisis, -84 %), at 2e6 from 0.18079 to
                  0.18 (-0.44 %). The table is used as it stands.

Usage
    \verbatim
    const emp::DragLawType type = emp::dragLawType(name);
    const emp::DragLaw law
    (
        type == emp::DragLawType::constant
      ? emp::DragLaw(Cd)
      : emp::DragLaw(type)
    );
    const double beta = emp::dragCoefficientBeta(law, R, rhoF, mu, slip);
    \endverbatim

Reference
    T. I. Zohdi, Embedded electromagnetically sensitive particle motion in
    functionalized fluids, Comp. Part. Mech. 1 (2014) 27-45.

\*---------------------------------------------------------------------------*/

#ifndef emp_dragLaw_H
#define emp_dragLaw_H

#include <Eigen/Dense>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace emp
{

enum class DragLawType
{
    constant,
    Chow,
    Stokes
};


//- The drag law of the given name; throws std::invalid_argument listing
//  the valid names for an unknown one
inline DragLawType dragLawType(const std::string& name)
{
    static const std::pair<const char*, DragLawType> laws[] =
    {
        {"constant", DragLawType::constant},
        {"Chow", DragLawType::Chow},
        {"Stokes", DragLawType::Stokes}
    };

    std::string valid;
    for (const auto& law : laws)
    {
        if (name == law.first)
        {
            return law.second;
        }
        valid += std::string(" ") + law.first;
    }

    throw std::invalid_argument
    (
        "Unknown drag law '" + name + "'; valid drag laws:" + valid
    );
}


/*---------------------------------------------------------------------------*\
                           Class DragLaw Declaration
\*---------------------------------------------------------------------------*/

class DragLaw
{
    //- Which law
    DragLawType type_;

    //- Drag coefficient of the constant law
    double Cd_;

    //- C_D Re of the Chow law, Sec. 6 Remark 2
    static double chowCdRe(const double Re)
    {
        if (Re <= 1)
        {
            return 24.0;
        }
        if (Re <= 400)
        {
            return 24.0*std::pow(Re, 1.0 - 0.646);
        }
        if (Re <= 3e5)
        {
            return 0.5*Re;
        }
        if (Re <= 2e6)
        {
            return 0.000366*std::pow(Re, 1.0 + 0.4275);
        }
        return 0.18*Re;
    }

public:

    //- Construct the constant law with C_D = Cd >= 0
    explicit DragLaw(const double Cd)
    :
        type_(DragLawType::constant),
        Cd_(Cd)
    {
        if (!(Cd >= 0 && std::isfinite(Cd)))
        {
            std::ostringstream msg;
            msg << "Constant drag law: Cd = " << Cd
                << " is not a finite value >= 0";
            throw std::invalid_argument(msg.str());
        }
    }

    //- Construct a Reynolds-number law (Chow or Stokes)
    explicit DragLaw(const DragLawType type)
    :
        type_(type),
        Cd_(0)
    {
        if (type == DragLawType::constant)
        {
            throw std::invalid_argument
            (
                "Constant drag law: construct it from its Cd"
            );
        }
    }

    DragLawType type() const
    {
        return type_;
    }

    //- C_D Re, finite at Re = 0
    double CdRe(const double Re) const
    {
        if (type_ == DragLawType::constant)
        {
            return Cd_*Re;
        }
        if (type_ == DragLawType::Stokes)
        {
            return 24.0;
        }
        return chowCdRe(Re);
    }

    //- Drag coefficient C_D (infinite at Re = 0 for Chow and Stokes)
    double Cd(const double Re) const
    {
        return type_ == DragLawType::constant ? Cd_ : CdRe(Re)/Re;
    }
};


//- Particle Reynolds number 2 R rho_f |u - v| / mu, slip = |u - v|
inline double reynoldsNumber
(
    const double R,
    const double rhoF,
    const double slip,
    const double mu
)
{
    return 2.0*R*rhoF*slip/mu;
}


//- beta = 1/2 rho_f C_D |u - v| pi R^2 = pi/4 mu R (C_D Re), Eq. (6.5)
inline double dragCoefficientBeta
(
    const DragLaw& law,
    const double R,
    const double rhoF,
    const double mu,
    const double slip
)
{
    return 0.25*M_PI*mu*R*law.CdRe(reynoldsNumber(R, rhoF, slip, mu));
}


//- Drag force beta (u - v) on a particle of velocity v in fluid velocity u,
//  Eq. (6.5)
inline Eigen::Vector3d dragForce
(
    const double beta,
    const Eigen::Vector3d& u,
    const Eigen::Vector3d& v
)
{
    return beta*(u - v);
}

} // End namespace emp

#endif

// ************************************************************************* //
