// Canonical (normalised) units for Earth-orbit problems, as defined in Vallado, Fundamentals
// of Astrodynamics and Applications (3rd ed. 2007, the edition Park et al. cite for them):
//
//   DU = R_E (6378.137 km),  TU = sqrt(DU^3 / mu)  (806.81 s: the time a satellite on a
//   circular orbit of radius 1 DU takes to sweep 1 rad),  VU = DU/TU (7.9054 km/s),
//   acceleration unit DU/TU^2,  MU = a chosen mass (m0 in the LEO paper),
//   force unit FU = MU DU/TU^2.
//
// In these units mu = 1. This is the normalisation of Park et al. (2008), JASS, Sec. 4
// (text before eq. 19), who scale by the Earth radius and this TU; the mass unit m0 = 800 kg
// is our choice there (the spec's "scale mass by m0").
#pragma once

#include "ocplab/core/dual_numbers.h"
#include "ocplab/problems/astro/constants.h"

namespace ocplab::problems::astro {

/// A physical quantity with a canonical unit. Dimensional values are in km, s, km/s,
/// km/s^2, kg and N respectively.
enum class CanonicalQuantity { kDistance, kTime, kSpeed, kAcceleration, kMass, kForce };

/// Immutable set of canonical units DU, TU, VU, MU derived from a distance unit, a
/// gravitational parameter and a mass unit.
class CanonicalUnits {
 public:
  /// distance_unit_km > 0 [km], mu_km3_s2 > 0 [km^3/s^2], mass_unit_kg > 0 [kg].
  /// Throws std::invalid_argument naming the field, value and valid range otherwise.
  explicit CanonicalUnits(double mass_unit_kg, double distance_unit_km = kEarthRadiusKm,
                          double mu_km3_s2 = kMuEarth);

  /// Size of one canonical unit of `quantity`, in km, s, km/s, km/s^2, kg or N.
  double UnitOf(CanonicalQuantity quantity) const;

  /// Dimensional value (km, s, km/s, km/s^2, kg or N) to canonical units; T is double
  /// or a (nested) ceres::Jet.
  template <typename T>
  T ToCanonical(const T& value, CanonicalQuantity quantity) const {
    return value / UnitOf(quantity);
  }

  /// Canonical value to dimensional units (km, s, km/s, km/s^2, kg or N).
  template <typename T>
  T FromCanonical(const T& value, CanonicalQuantity quantity) const {
    return value * UnitOf(quantity);
  }

 private:
  double distance_km_;
  double time_s_;
  double mass_kg_;
};

}  // namespace ocplab::problems::astro
