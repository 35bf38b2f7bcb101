/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "fdFluid.H"

namespace emp
{
namespace fd
{

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

FDFluid::FDFluid
(
    const NodeGrid& grid,
    const double rho,
    const double mu,
    const bool convection
)
:
    grid_(grid),
    rho_(rho),
    nu_(mu/rho),
    convection_(convection),
    invH2_(grid.spacing().array().square().inverse()),
    invTwoH_((2.0*grid.spacing()).cwiseInverse())
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Eigen::Vector3d FDFluid::rate
(
    const VectorField& v,
    const VectorField& f,
    const int n
) const
{
    const Eigen::Vector3d& vn = v[n];
    Eigen::Vector3d lap(Eigen::Vector3d::Zero());
    Eigen::Vector3d conv(Eigen::Vector3d::Zero());
    for (int dir = 0; dir < 3; ++dir)
    {
        const int s = grid_.stride(dir);
        const Eigen::Vector3d& up = v[n + s];
        const Eigen::Vector3d& down = v[n - s];
        lap += ((up - vn) - (vn - down))*invH2_[dir];               // (7.6)
        if (convection_)
        {
            conv += (vn[dir]*invTwoH_[dir])*(up - down);            // (7.5)
        }
    }
    return nu_*lap - conv + f[n]/rho_;                              // (7.2)
}


void FDFluid::remainder
(
    const VectorField& v,
    const VectorField& f,
    const double c,
    VectorField& R
) const
{
    R = v;
    for (const int n : grid_.interior())
    {
        R[n] += c*rate(v, f, n);
    }
}


void FDFluid::sweep
(
    const VectorField& R,
    const VectorField& vOld,
    const VectorField& f,
    const double c,
    VectorField& vNew
) const
{
    for (const int n : grid_.interior())
    {
        vNew[n] = R[n] + c*rate(vOld, f, n);                        // (7.11)
    }
}


Eigen::Vector3d FDFluid::momentum(const VectorField& v) const
{
    Eigen::Vector3d sum(Eigen::Vector3d::Zero());
    for (const int n : grid_.interior())
    {
        sum += v[n];
    }
    return rho_*grid_.nodeVolume()*sum;
}

} // End namespace fd
} // End namespace emp

// ************************************************************************* //
