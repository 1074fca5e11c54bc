#include "ocplab/problems/astro/canonical_units.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ocplab::problems::astro {
namespace {

double RequirePositive(const char* field, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("CanonicalUnits: ") + field + " = " +
                                std::to_string(value) + " is invalid; valid range (0, inf)");
  }
  return value;
}

}  // namespace

CanonicalUnits::CanonicalUnits(double mass_unit_kg, double distance_unit_km,
                               double mu_km3_s2)
    : distance_km_(RequirePositive("distance_unit_km", distance_unit_km)),
      time_s_(std::sqrt(distance_km_ * distance_km_ * distance_km_ /
                        RequirePositive("mu_km3_s2", mu_km3_s2))),
      mass_kg_(RequirePositive("mass_unit_kg", mass_unit_kg)) {}

double CanonicalUnits::UnitOf(CanonicalQuantity quantity) const {
  const double acceleration_km_s2 = distance_km_ / (time_s_ * time_s_);
  switch (quantity) {
    case CanonicalQuantity::kDistance:
      return distance_km_;
    case CanonicalQuantity::kTime:
      return time_s_;
    case CanonicalQuantity::kSpeed:
      return distance_km_ / time_s_;
    case CanonicalQuantity::kAcceleration:
      return acceleration_km_s2;
    case CanonicalQuantity::kMass:
      return mass_kg_;
    case CanonicalQuantity::kForce:
      return mass_kg_ * acceleration_km_s2 * 1e3;  // kg km/s^2 -> N
  }
  throw std::logic_error("CanonicalUnits::UnitOf: unknown CanonicalQuantity");
}

}  // namespace ocplab::problems::astro
