#include "ocplab/problems/astro/canonical_units.h"

#include <stdexcept>

#include <catch2/catch.hpp>

namespace ocplab::problems::astro {
namespace {

TEST_CASE("canonical_units: Earth units match hand-computed values", "[astro]") {
  const CanonicalUnits units(800.0);
  // DU = 6378.137 km, TU = sqrt(DU^3/mu) = 806.8111238 s, VU = 7.905365719 km/s,
  // DU/TU^2 = 9.798285479e-3 km/s^2, force unit = 800 kg * 9.798285479 m/s^2 = 7838.628 N.
  CHECK(units.UnitOf(CanonicalQuantity::kDistance) == 6378.137);
  CHECK(units.UnitOf(CanonicalQuantity::kTime) == Approx(806.8111238).epsilon(1e-9));
  CHECK(units.UnitOf(CanonicalQuantity::kSpeed) == Approx(7.905365719).epsilon(1e-9));
  CHECK(units.UnitOf(CanonicalQuantity::kAcceleration) ==
        Approx(9.798285479e-3).epsilon(1e-9));
  CHECK(units.UnitOf(CanonicalQuantity::kMass) == 800.0);
  CHECK(units.UnitOf(CanonicalQuantity::kForce) == Approx(7838.628383).epsilon(1e-9));
}

TEST_CASE("canonical_units: mu is one and conversions invert", "[astro]") {
  const CanonicalUnits units(800.0);
  const double du = units.UnitOf(CanonicalQuantity::kDistance);
  const double tu = units.UnitOf(CanonicalQuantity::kTime);
  CHECK(kMuEarth * tu * tu / (du * du * du) == Approx(1.0).epsilon(1e-15));

  const double thrust = units.ToCanonical(12.8e-3, CanonicalQuantity::kForce);
  CHECK(thrust == Approx(12.8e-3 / 7838.628383).epsilon(1e-9));
  CHECK(units.FromCanonical(thrust, CanonicalQuantity::kForce) ==
        Approx(12.8e-3).epsilon(1e-15));
  const double radius = units.ToCanonical(6378.137 + 400.0, CanonicalQuantity::kDistance);
  CHECK(radius == Approx(1.0 + 400.0 / 6378.137).epsilon(1e-15));
}

TEST_CASE("canonical_units: invalid units throw", "[astro]") {
  CHECK_THROWS_AS(CanonicalUnits(0.0), std::invalid_argument);
  CHECK_THROWS_WITH(CanonicalUnits(-1.0), Catch::Contains("mass_unit_kg"));
  CHECK_THROWS_WITH(CanonicalUnits(1.0, -2.0), Catch::Contains("distance_unit_km"));
  CHECK_THROWS_WITH(CanonicalUnits(1.0, 1.0, 0.0), Catch::Contains("mu_km3_s2"));
}

}  // namespace
}  // namespace ocplab::problems::astro
