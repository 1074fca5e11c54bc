// Energy matching of a deputy relative state, Mok et al. (2010), KSAS, eqs. (5)-(8) and the
// text after eq. (21): given x, y, z, xdot, zdot in the chief's LVLH frame (lvlh.h), the
// along-track rate ydot that gives the deputy the chief's specific energy eps_c solves
//
//   (1/2) [(xdot - thetadot_c y + rdot_c)^2 + (ydot + thetadot_c (x + r_c))^2 + zdot^2]
//     - mu / sqrt((r_c + x)^2 + y^2 + z^2) = eps_c                                     (8)
//
//   ydot = -thetadot_c (x + r_c) + sqrt(2 (eps_c + mu / r_d) - v_x^2 - v_z^2),
//
// the root with the deputy moving the chief's way (the other root reverses its along-track
// velocity). Requires 2 (eps_c + mu/r_d) >= v_x^2 + v_z^2.
#pragma once

#include <cmath>

#include "ocplab/core/error.h"
#include "ocplab/problems/astro/cartesian_state.h"
#include "ocplab/problems/astro/constants.h"
#include "ocplab/problems/astro/lvlh.h"
#include "ocplab/problems/astro/orbital_elements.h"

namespace ocplab::problems::formation {

/// The energy-matching ydot [km/s] for the chief's inertial state and a relative state
/// (position [km], velocity [km/s]; its y component is ignored). Throws InvalidInput when no
/// ydot matches the energies.
inline double EnergyMatchedAlongTrackRate(const astro::CartesianState<double>& chief,
                                          const astro::CartesianState<double>& relative,
                                          double mu_km3_s2 = astro::kMuEarth) {
  const astro::LvlhFrame<double> frame = astro::MakeLvlhFrame(chief);
  const double chief_energy = astro::SpecificOrbitalEnergy(chief, mu_km3_s2);
  const astro::Vector3<double> velocity = astro::DeputyVelocityInLvlh(frame, relative);
  const double radius = astro::DeputyRadius(frame, relative);
  const double tangential2 = 2.0 * (chief_energy + mu_km3_s2 / radius) -
                             velocity.x() * velocity.x() - velocity.z() * velocity.z();
  if (!(tangential2 >= 0.0)) {
    throw InvalidInput("relative state", FormatNumber(tangential2),
                       "a state whose energy can match the chief's by its along-track rate");
  }
  return -frame.angular_rate_rad_s * (relative.position_km.x() + frame.radius_km) +
         std::sqrt(tangential2);
}

}  // namespace ocplab::problems::formation
