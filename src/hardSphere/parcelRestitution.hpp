// hardSphere: the pair restitution of parcels of particles (coarse-grained
// hard spheres), doc/theory.md, "Parcels".
#pragma once

#include <algorithm>
#include <cmath>

namespace hardSphere {

//- The pair restitution of two parcels of particles (coarse spheres).
//  A parcel k of n_k particles (radius r_k, mass m_k each) collides with the
//  others as one sphere of radius R_k and mass M_k = n_k m_k. With the same
//  velocity statistics for particles and parcels (a homogeneous gas), the
//  collisions of the particles of parcels i with those of parcels j
//  dissipate per unit volume in proportion to
//      (1 - e^2) (r_i + r_j)^2 n_i n_j mu(m_i, m_j) N_i N_j,
//  those of the two coarse spheres to
//      (1 - e_ij^2) (R_i + R_j)^2 mu(M_i, M_j) N_i N_j
//  (collision rate: cross-section and number densities N; energy lost per
//  collision: reduced mass mu). Equal for every pair of kinds of parcel when
//      1 - e_ij^2 = s_ij (1 - e^2),
//      s_ij = (r_i + r_j)^2 n_i n_j mu(m_i, m_j) / ((R_i + R_j)^2 mu(M_i, M_j)),
//  floored at e_ij = 0 (s_ij (1 - e^2) > 1: the coarse spheres cannot
//  dissipate enough). Equal parcels of n particles of the equivalent volume
//  (R = r n^(1/3)): s = n^(1/3), the rule of Haff's cooling rate (1 - e^2)/d
//  at equal solid fraction. Two single particles: e itself (exactly).
inline double pairRestitution
(
    double e,
    double r1, double R1, double M1, double n1,     //!< r, R, M, n of parcel 1
    double r2, double R2, double M2, double n2      //!< and of parcel 2
)
{
    if (n1 == 1 && n2 == 1 && r1 == R1 && r2 == R2)
    {
        return e;
    }
    const double m1 = M1/n1, m2 = M2/n2;            // the particles' masses
    const double muParticles = m1*m2/(m1 + m2);
    const double muParcels = M1*M2/(M1 + M2);
    const double s =
        (r1 + r2)*(r1 + r2)*n1*n2*muParticles/((R1 + R2)*(R1 + R2)*muParcels);
    return std::sqrt(std::max(0.0, 1 - s*(1 - e*e)));
}

} // namespace hardSphere
