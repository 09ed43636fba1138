/*---------------------------------------------------------------------------*\
  trajectoryCollision: hard-sphere collisions for OpenFOAM's lagrangian
  library (v1912). See TrajectoryHardSphere.H.

Description
    Conversions between OpenFOAM's vector and the physics core's Eigen
    vector (hardSphere::Vector), component by component, and of the core's
    box to six scalars (lower, upper) as a box travels between processors.

SourceFiles
    foamEigen.H (inline)

\*---------------------------------------------------------------------------*/

#ifndef trajectoryCollisionFoamEigen_H
#define trajectoryCollisionFoamEigen_H

#include "vector.H"
#include "FixedList.H"
#include "stepResolver.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace trajectoryCollisionDetail
{

inline hardSphere::Vector toEigen(const vector& v)
{
    return hardSphere::Vector(v.x(), v.y(), v.z());
}

inline vector toFoam(const hardSphere::Vector& v)
{
    return vector(v.x(), v.y(), v.z());
}

//- A box as it travels: lower, then upper corner
typedef FixedList<scalar, 6> packedBox;

inline packedBox pack(const hardSphere::Box& b)
{
    packedBox p;
    for (int d = 0; d < 3; ++d)
    {
        p[d] = b.lower[d];
        p[d + 3] = b.upper[d];
    }
    return p;
}

inline hardSphere::Box unpackBox(const packedBox& p)
{
    hardSphere::Box b;
    for (int d = 0; d < 3; ++d)
    {
        b.lower[d] = p[d];
        b.upper[d] = p[d + 3];
    }
    return b;
}

} // End namespace trajectoryCollisionDetail
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
