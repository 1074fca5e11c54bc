// Earth gravity: point mass plus the J2 zonal term, in inertial Cartesian coordinates
// r = (x, y, z) [km], r = |r|, with z along the Earth's spin axis:
//
//   a_pm = -mu r / r^3
//   a_J2 = -(3/2) J2 mu R^2 / r^5 [ x (1 - 5 z^2/r^2), y (1 - 5 z^2/r^2), z (3 - 5 z^2/r^2) ]
//
// a_J2 is the gradient of the J2 potential  U_J2 = -(mu J2 R^2 / (2 r^3)) (3 z^2/r^2 - 1)
// (Vallado 2013, 4th ed., Ch. 8, zonal harmonics). The LEO paper (Park et al. 2008) neglects
// J2 (text before its eq. 14); it is offered for verification propagation.
#pragma once

#include <cmath>

#include "ocplab/core/dual_numbers.h"
#include "ocplab/problems/astro/constants.h"
#include "ocplab/problems/astro/vector3.h"

namespace ocplab::problems::astro {

/// Point-mass gravitational acceleration [km/s^2] at position_km [km]; mu [km^3/s^2].
/// T is double or a (nested) ceres::Jet.
template <typename T>
Vector3<T> PointMassAcceleration(const Vector3<T>& position_km, double mu_km3_s2 = kMuEarth) {
  using std::sqrt;
  const T r2 = SquaredNorm(position_km);
  return position_km * (-mu_km3_s2 / (r2 * sqrt(r2)));
}

/// J2 perturbing acceleration [km/s^2] at position_km [km]; mu [km^3/s^2], radius [km].
/// T is double or a (nested) ceres::Jet.
template <typename T>
Vector3<T> J2Acceleration(const Vector3<T>& position_km, double mu_km3_s2 = kMuEarth,
                          double j2 = kJ2, double radius_km = kEarthRadiusKm) {
  using std::sqrt;
  const T r2 = SquaredNorm(position_km);
  const T five_z2_over_r2 = 5.0 * position_km.z() * position_km.z() / r2;
  const T factor = -1.5 * j2 * mu_km3_s2 * radius_km * radius_km / (r2 * r2 * sqrt(r2));
  const T horizontal = factor * (1.0 - five_z2_over_r2);
  return Vector3<T>(horizontal * position_km.x(), horizontal * position_km.y(),
                    factor * (3.0 - five_z2_over_r2) * position_km.z());
}

}  // namespace ocplab::problems::astro
