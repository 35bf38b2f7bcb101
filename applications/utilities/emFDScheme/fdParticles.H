/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    The particles of the standalone finite-difference scheme: spheres in
    the box of the node grid, periodic in every direction, every force from
    the kernels of src/emParticles/kernels (doc/physics.md Sec. 1-5):

        F_i = F_drag + Q (E + v x B) + F_mag + sum_j F_ij    Eqs. (5.1), (5.10)

        drag         beta (<v_f>_i - v_i), beta of dragLaw.H, Eq. (6.5),
                     <v_f>_i the mean fluid velocity over the nodes of the
                     particle (nodeGrid.H: the interior nodes inside it, or
                     the nearest one, footnote 8)
        Lorentz      lorentzForce.H, Eq. (2.1), E and B of
                     externalFields.H (uniform E; B uniform plus a
                     constant gradient)
        magnetization  magnetizationForce.H, Eq. (3.15)
        pairs        pairForces.H (contact, friction), summed over the
                     pairs of neighbourSearch.H, minimum image

    A staggered iterate (fdScheme.H) calls linearize() at the previous
    iterate of the new state (Picard: B, beta, <v_f>, the v-independent
    Lorentz part, magnetization and pair forces frozen there), then
    advance(), the phi-scheme of particleUpdate.H with its exact 3x3
    solve, then reverseDrag(): the body force per volume

        f = -F_drag,i/|Omega_f,i|,   |Omega_f,i| = (nodes of i) h1 h2 h3,
                                                              Eq. (6.6)

    on the same nodes: the fluid receives exactly minus the drag the
    particles feel (see fdScheme.H for when within a step). F_drag,i is
    evaluated at the new velocity, beta (<v_f>_i - v_i(t + dt)), as in the
    particle update.

    Periodic re-insertion (paper Sec. 8): wrap() moves a particle that left
    the box to the opposite face, keeping its velocity.

Reference
    T. I. Zohdi, Embedded electromagnetically sensitive particle motion in
    functionalized fluids, Comp. Part. Mech. 1 (2014) 27-45.

\*---------------------------------------------------------------------------*/

#ifndef emp_fd_fdParticles_H
#define emp_fd_fdParticles_H

#include "fdFluid.H"
#include "fdSettings.H"

#include "dragLaw.H"
#include "externalFields.H"
#include "neighbourSearch.H"
#include "pairForces.H"
#include "particleUpdate.H"

#include <memory>
#include <vector>

namespace emp
{
namespace fd
{

//- Positions and velocities of all particles
struct ParticleStates
{
    VectorField r;
    VectorField v;
};


//- Initial particles: centres, radii, velocities
struct ParticleInit
{
    VectorField r;
    std::vector<double> R;
    VectorField v;
};


//- Seeded random, non-overlapping placement of the settings' particles
//  (randomPacking.H), each with the initial particle velocity
ParticleInit randomParticles(const FDSettings& s);


/*---------------------------------------------------------------------------*\
                         Class FDParticles Declaration
\*---------------------------------------------------------------------------*/

class FDParticles
{
    const NodeGrid& grid_;

    //- The periodic box of the particles
    Box box_;

    //- Radius, mass and charge of each particle
    std::vector<double> R_;
    std::vector<double> m_;
    std::vector<double> Q_;

    //- Fluid density and viscosity, of the drag law
    double rhoF_;
    double mu_;
    DragLaw dragLaw_;

    //- Applied fields and the magnetization constant
    UniformField E_;
    LinearGradientField B_;
    double gamma_;

    //- Pair physics; its friction dt is set per evaluation
    PairForceCoeffs pair_;

    //- Neighbour lists, none without pair forces
    std::unique_ptr<NeighbourSearch> search_;

    //- The nodes of each particle at the last linearize()
    std::vector<std::vector<int>> nodes_;

    //- Scratch: pair force on each particle
    VectorField Fpair_;


    // Private member functions

        //- x moved into the box by whole periods
        Eigen::Vector3d wrapped(const Eigen::Vector3d& x) const;

        //- Sum of the pair forces at state s for step dt into Fpair_
        void pairForces(const ParticleStates& s, const double dt);


public:

    //- Settings, the grid (kept by reference), the radii
    FDParticles
    (
        const FDSettings& s,
        const NodeGrid& grid,
        const std::vector<double>& R
    );

    int size() const
    {
        return static_cast<int>(R_.size());
    }

    //- The nodes of particle i at the last linearize()
    const std::vector<int>& nodes(const int i) const
    {
        return nodes_[i];
    }

    //- The new-time force of each particle frozen at state s, fluid vf,
    //  step dt (see Description)
    void linearize
    (
        const VectorField& vf,
        const ParticleStates& s,
        const double dt,
        std::vector<LinearizedForce>& F1
    );

    //- The phi-scheme step from the old state with old forces F0 and the
    //  linearized new forces F1, Eqs. (5.11)-(5.13)
    void advance
    (
        const ParticleStates& old,
        const VectorField& F0,
        const std::vector<LinearizedForce>& F1,
        const double dt,
        const double phi,
        ParticleStates& next
    ) const;

    //- The reverse drag per volume, Eq. (6.6), of particles of velocities
    //  v with the forces F1 of the last linearize(), into f (all nodes)
    void reverseDrag
    (
        const std::vector<LinearizedForce>& F1,
        const VectorField& v,
        VectorField& f
    ) const;

    //- Periodic re-insertion of every particle that left the box
    void wrap(ParticleStates& s) const;

    //- Total momentum sum m v
    Eigen::Vector3d momentum(const VectorField& v) const;
};

} // End namespace fd
} // End namespace emp

#endif

// ************************************************************************* //
