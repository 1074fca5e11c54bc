// Aerodynamic drag on a satellite in a non-rotating atmosphere (the model of both source
// papers: Park et al. 2008, JASS, eq. 2, D = 1/2 Cd rho A v^2; Mok et al. 2010, KSAS,
// Sec. 5.2, a_drag = -1/2 Cd (A/m) rho |v| v, v the inertial velocity):
//
//   |a_drag| = 1/2 Cd (A/m) rho v^2,     a_drag = -1/2 Cd (A/m) rho |v| v.
//
// Units: Cd [-], A [m^2], m [kg], rho [kg/m^3], v [km/s]. Then (A/m) rho v^2 is in
// (1/m) km^2/s^2 = 1e3 km/s^2, so the functions below multiply by 1e3 and return km/s^2.
#pragma once

#include "ocplab/core/dual_numbers.h"
#include "ocplab/problems/astro/vector3.h"

namespace ocplab::problems::astro {

/// Aerodynamic properties of a vehicle.
struct DragProperties {
  double drag_coefficient = 2.2;  ///< Cd [-]
  double area_m2 = 1.0;           ///< reference (cross-section) area A [m^2]
};

/// Drag deceleration magnitude 1/2 Cd (A/m) rho v^2 [km/s^2] for mass_kg [kg], density
/// [kg/m^3] and speed relative to the atmosphere [km/s]. T is double or a (nested)
/// ceres::Jet; Mass is T or double.
template <typename T, typename Mass>
T DragAccelerationMagnitude(const DragProperties& vehicle, const Mass& mass_kg,
                            const T& density_kg_m3, const T& speed_km_s) {
  return 0.5e3 * vehicle.drag_coefficient * vehicle.area_m2 * density_kg_m3 * speed_km_s *
         speed_km_s / mass_kg;
}

/// Drag acceleration vector -1/2 Cd (A/m) rho |v| v [km/s^2] for velocity relative to the
/// atmosphere [km/s]. T is double or a (nested) ceres::Jet; Mass is T or double.
template <typename T, typename Mass>
Vector3<T> DragAcceleration(const DragProperties& vehicle, const Mass& mass_kg,
                            const T& density_kg_m3, const Vector3<T>& velocity_km_s) {
  const T factor = -0.5e3 * vehicle.drag_coefficient * vehicle.area_m2 * density_kg_m3 *
                   Norm(velocity_km_s) / mass_kg;
  return velocity_km_s * factor;
}

}  // namespace ocplab::problems::astro
