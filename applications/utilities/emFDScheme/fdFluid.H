/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    The paper's fluid discretization, Sec. 7, on the node grid of
    nodeGrid.H. With the pressure given and constant (Sec. 6 Remark 1) and
    a constant viscosity, the momentum balance is

        dv/dt = L(v) = nu lap v - (grad v) v + f/rho_f,   nu = mu/rho_f,
                                                          Eqs. (7.1)-(7.2)

    f the body force per volume (the particles' reverse drag, Eq. 6.6).
    Central differences at interior node x, h_d the spacing, e_d the
    unit vectors:

        (grad v) v = sum_d v_d (v(x + h_d e_d) - v(x - h_d e_d))/(2 h_d)
                                                              Eq. (7.5)
        lap v = sum_d (v(x + h_d e_d) - 2 v(x) + v(x - h_d e_d))/h_d^2
                                          Eqs. (7.6)-(7.8) with A = mu

    The phi-scheme in time, Eqs. (7.3)-(7.4),

        v(t + dt) = v(t) + dt (phi L(t + dt) + (1 - phi) L(t)),

    is solved by the fixed-point iteration of Eqs. (7.10)-(7.11): node by
    node, from the previous iterate (Jacobi order),

        v^K = R + phi dt L(v^(K-1)),   R = v(t) + dt (1 - phi) L(t),

    a contraction for phi dt (4 nu sum_d 1/h_d^2 + |v|/h) < 1 roughly.
    Every iterate conserves momentum up to the boundary fluxes: the sum of
    the central Laplacian over the interior telescopes to the faces.

    Boundary nodes keep their value: sweep() writes interior nodes only.

Reference
    T. I. Zohdi, Embedded electromagnetically sensitive particle motion in
    functionalized fluids, Comp. Part. Mech. 1 (2014) 27-45.

\*---------------------------------------------------------------------------*/

#ifndef emp_fd_fdFluid_H
#define emp_fd_fdFluid_H

#include "nodeGrid.H"

#include <Eigen/Dense>
#include <vector>

namespace emp
{
namespace fd
{

//- A vector per grid node (or per particle)
typedef std::vector<Eigen::Vector3d> VectorField;


/*---------------------------------------------------------------------------*\
                           Class FDFluid Declaration
\*---------------------------------------------------------------------------*/

class FDFluid
{
    const NodeGrid& grid_;

    //- Density
    double rho_;

    //- Kinematic viscosity mu/rho
    double nu_;

    //- With the (grad v) v term
    bool convection_;

    //- 1/h_d^2 and 1/(2 h_d)
    Eigen::Vector3d invH2_;
    Eigen::Vector3d invTwoH_;

public:

    //- Grid (kept by reference), density, dynamic viscosity, convection
    FDFluid
    (
        const NodeGrid& grid,
        const double rho,
        const double mu,
        const bool convection
    );

    const NodeGrid& grid() const
    {
        return grid_;
    }

    double rho() const
    {
        return rho_;
    }

    //- L(v) at interior node n, f the body force per volume, Eq. (7.2)
    Eigen::Vector3d rate
    (
        const VectorField& v,
        const VectorField& f,
        const int n
    ) const;

    //- R = v + c L(v, f) at the interior nodes, c = dt (1 - phi);
    //  boundary entries of R set to those of v
    void remainder
    (
        const VectorField& v,
        const VectorField& f,
        const double c,
        VectorField& R
    ) const;

    //- One fixed-point sweep, Eq. (7.11): vNew = R + c L(vOld, f) at the
    //  interior nodes, c = phi dt; vNew's boundary entries are untouched
    void sweep
    (
        const VectorField& R,
        const VectorField& vOld,
        const VectorField& f,
        const double c,
        VectorField& vNew
    ) const;

    //- Momentum rho_f h1 h2 h3 sum v over the interior nodes
    Eigen::Vector3d momentum(const VectorField& v) const;
};

} // End namespace fd
} // End namespace emp

#endif

// ************************************************************************* //
