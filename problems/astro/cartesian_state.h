// Cartesian state of a point mass: position r [km] and velocity v = dr/dt [km/s], both
// resolved in the frame named by the user of the struct (the Earth-centred inertial frame
// for absolute states, the chief's LVLH frame for relative states, see lvlh.h).
#pragma once

#include "ocplab/problems/astro/vector3.h"

namespace ocplab::problems::astro {

/// Position [km] and velocity [km/s] of one body; zero by default. T is double or
/// ceres::Jet (possibly nested). Zero is T{}: Vector3<T>::Zero() builds T(0), which a
/// nested Jet does not accept (core/dual_numbers.h).
template <typename T>
struct CartesianState {
  Vector3<T> position_km = Vector3<T>::Constant(T{});
  Vector3<T> velocity_km_s = Vector3<T>::Constant(T{});
};

}  // namespace ocplab::problems::astro
