/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    Lorentz force on a point charge and its cyclotron frequency.

        F = Q (E + v x B)                                   Eq. (2.1)
        omega = Q |B| / m                                   Sec. 2

    The force appears in two forms: as a value (lorentzForce, for the FD
    scheme and as the reference), and as the particle update takes it
    (addElectric, addMagnetic: Q E into the explicit part of a
    LinearizedForce, Q v x B as its part linear in v, which the update
    solves exactly, particleUpdate.H). The solver's lorentz force
    (lorentzParticleForce) builds its force with the second; at any v the
    two agree (linearizedForce).

    omega is signed with Q: with B = |B| e3 the velocity turns as
    (v0 cos(omega t), -v0 sin(omega t)), Eq. (2.5). The gyration radius is
    v_perp/|omega|, Eq. (2.6).

Reference
    T. I. Zohdi, Embedded electromagnetically sensitive particle motion in
    functionalized fluids, Comp. Part. Mech. 1 (2014) 27-45.

\*---------------------------------------------------------------------------*/

#ifndef emp_lorentzForce_H
#define emp_lorentzForce_H

#include "particleUpdate.H"

namespace emp
{

//- Lorentz force on charge Q moving with v in the fields E and B, Eq. (2.1)
inline Eigen::Vector3d lorentzForce
(
    const double Q,
    const Eigen::Vector3d& E,
    const Eigen::Vector3d& v,
    const Eigen::Vector3d& B
)
{
    return Q*(E + v.cross(B));
}


//- Add Q E, the part of Eq. (2.1) that does not depend on v, to the
//  explicit part of F
inline void addElectric
(
    LinearizedForce& F,
    const double Q,
    const Eigen::Vector3d& E
)
{
    F.Fexplicit += Q*E;
}


//- Add a part Q v x B of Eq. (2.1) to F: exactly (Q, B) when it is the
//  first such part, else their sum as the single term 1 v x (Q_1 B_1 + Q B)
inline void addMagnetic
(
    LinearizedForce& F,
    const double Q,
    const Eigen::Vector3d& B
)
{
    if (F.Q == 0)
    {
        F.Q = Q;
        F.B = B;
        return;
    }
    F.B = F.Q*F.B + Q*B;
    F.Q = 1;
}


//- Signed cyclotron frequency Q |B|/m of charge Q, mass m in |B| = Bmag
inline double cyclotronFrequency
(
    const double Q,
    const double Bmag,
    const double m
)
{
    return Q*Bmag/m;
}

} // End namespace emp

#endif

// ************************************************************************* //
