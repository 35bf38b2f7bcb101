/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.

Description
    Conversions between OpenFOAM's vector/tensor and the Eigen types of the
    physics kernels (src/emParticles/kernels).

\*---------------------------------------------------------------------------*/

#ifndef eigenVector_H
#define eigenVector_H

#include "vector.H"
#include "tensor.H"
#include <Eigen/Dense>

namespace Foam
{

inline Eigen::Vector3d toEigen(const vector& v)
{
    return Eigen::Vector3d(v.x(), v.y(), v.z());
}

inline vector toFoam(const Eigen::Vector3d& v)
{
    return vector(v(0), v(1), v(2));
}

//- Eigen matrix M_ij = T_ij
inline Eigen::Matrix3d toEigen(const tensor& T)
{
    Eigen::Matrix3d M;
    M << T.xx(), T.xy(), T.xz(),
         T.yx(), T.yy(), T.yz(),
         T.zx(), T.zy(), T.zz();
    return M;
}

} // End namespace Foam

#endif

// ************************************************************************* //
