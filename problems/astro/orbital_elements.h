// Classical orbital elements <-> inertial Cartesian state, after Vallado (2013),
// Fundamentals of Astrodynamics and Applications, 4th ed., Algorithms 9 (RV2COE) and 10
// (COE2RV):
//
//   h = r x v,  n = z x h,  e = ((v^2 - mu/r) r - (r.v) v) / mu,  p = h^2/mu,
//   eps = v^2/2 - mu/r,  a = -mu / (2 eps),
//   r_pqw = p/(1 + e cos nu) [cos nu, sin nu, 0],  v_pqw = sqrt(mu/p) [-sin nu, e + cos nu, 0],
//   r = R3(-RAAN) R1(-i) R3(-argp) r_pqw  (same for v).
//
// Angles are computed with atan2 of a sine and a cosine, not acos plus quadrant checks, so
// they keep full precision near 0 and pi: the angle from unit direction p to w about h is
// atan2(h.(p x w)/|h|, p.w). Angles are returned in [0, 2 pi), i in [0, pi].
// Singular cases (Vallado's conventions; tolerance kElementSingularityTolerance on e and on
// sin i): where an angle is undefined it is set to 0 and its content moves to the next one:
//   circular inclined    argp = 0,  true anomaly = argument of latitude u (from the node)
//   elliptic equatorial  RAAN = 0,  argp = true longitude of periapsis (from x, about h)
//   circular equatorial  RAAN = argp = 0,  true anomaly = true longitude (from x, about h)
// StateFromElements reads elements with the same conventions, so round trips hold in all
// cases. Parabolic (e = 1) and rectilinear (h = 0) orbits have no classical elements here.
#pragma once

#include "ocplab/core/dual_numbers.h"
#include "ocplab/problems/astro/cartesian_state.h"
#include "ocplab/problems/astro/constants.h"
#include "ocplab/problems/astro/vector3.h"

namespace ocplab::problems::astro {

/// Eccentricity and sin(inclination) below which the orbit is treated as circular or
/// equatorial [-].
inline constexpr double kElementSingularityTolerance = 1e-10;

/// Classical (Keplerian) elements. Angles in radians.
struct ClassicalElements {
  double semi_major_axis_km = 0.0;         ///< a [km], negative for hyperbolic orbits
  double eccentricity = 0.0;               ///< e [-], 0 <= e, e != 1
  double inclination_rad = 0.0;            ///< i in [0, pi]
  double raan_rad = 0.0;                   ///< right ascension of the ascending node
  double argument_of_periapsis_rad = 0.0;  ///< argp (see the singular cases above)
  double true_anomaly_rad = 0.0;           ///< nu (see the singular cases above)
};

/// Elements of an inertial state (r [km], v [km/s]); mu [km^3/s^2]. Throws
/// std::domain_error for r = 0, rectilinear (|r x v| <= 1e-12 |r| |v|) or parabolic
/// (|1 - e| < kElementSingularityTolerance) orbits.
ClassicalElements ElementsFromState(const CartesianState<double>& state,
                                    double mu_km3_s2 = kMuEarth);

/// Inertial state (r [km], v [km/s]) of elements; mu [km^3/s^2]. Throws
/// std::invalid_argument naming the field, value and valid range for e < 0, e = 1,
/// a (1 - e^2) <= 0, i outside [0, pi], or a hyperbolic true anomaly beyond the asymptote.
CartesianState<double> StateFromElements(const ClassicalElements& elements,
                                         double mu_km3_s2 = kMuEarth);

/// Specific orbital energy eps = v^2/2 - mu/r [km^2/s^2]; T is double or a (nested)
/// ceres::Jet.
template <typename T>
T SpecificOrbitalEnergy(const CartesianState<T>& state, double mu_km3_s2 = kMuEarth) {
  return 0.5 * SquaredNorm(state.velocity_km_s) - mu_km3_s2 / Norm(state.position_km);
}

/// Semi-major axis a = -mu / (2 eps) [km] (negative for hyperbolic orbits, unbounded as
/// eps -> 0); T is double or a (nested) ceres::Jet.
template <typename T>
T SemiMajorAxis(const CartesianState<T>& state, double mu_km3_s2 = kMuEarth) {
  return -0.5 * mu_km3_s2 / SpecificOrbitalEnergy(state, mu_km3_s2);
}

}  // namespace ocplab::problems::astro
