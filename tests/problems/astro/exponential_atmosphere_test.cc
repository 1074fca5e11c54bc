#include "ocplab/problems/astro/exponential_atmosphere.h"

#include <cmath>
#include <stdexcept>

#include <catch2/catch.hpp>
#include <ceres/jet.h>

namespace ocplab::problems::astro {
namespace {

TEST_CASE("exponential_atmosphere: bands are chosen by altitude", "[astro]") {
  CHECK(ExponentialAtmosphere::BandAt(-3.0).base_altitude_km == 0.0);
  CHECK(ExponentialAtmosphere::BandAt(0.0).base_altitude_km == 0.0);
  CHECK(ExponentialAtmosphere::BandAt(24.999).base_altitude_km == 0.0);
  CHECK(ExponentialAtmosphere::BandAt(25.0).base_altitude_km == 25.0);
  CHECK(ExponentialAtmosphere::BandAt(399.999).base_altitude_km == 350.0);
  CHECK(ExponentialAtmosphere::BandAt(750.0).base_altitude_km == 700.0);
  CHECK(ExponentialAtmosphere::BandAt(1000.0).base_altitude_km == 1000.0);
  CHECK(ExponentialAtmosphere::BandAt(1500.0).base_altitude_km == 1000.0);
}

TEST_CASE("exponential_atmosphere: densities match Vallado Table 8-4", "[astro]") {
  const ExponentialAtmosphere atmosphere;
  // Band bases reproduce the nominal densities of the table.
  CHECK(atmosphere.Density(0.0) == 1.225);
  CHECK(atmosphere.Density(400.0) == 3.725e-12);
  CHECK(atmosphere.Density(1000.0) == 3.019e-15);
  // Hand computation: 3.614e-14 exp(-50/88.667) and 3.019e-15 exp(-500/268).
  CHECK(atmosphere.DensityChecked(750.0) == Approx(2.056298533e-14).epsilon(1e-9));
  CHECK(atmosphere.DensityChecked(1500.0) == Approx(4.673176821e-16).epsilon(1e-9));
}

TEST_CASE("exponential_atmosphere: table is continuous at band edges", "[astro]") {
  // Each band evaluated at the next base altitude must give the next nominal density to
  // the table's printed precision (largest mismatch 1.36e-3, at 25 km); this catches a
  // mistyped row.
  double previous_base = 0.0;
  for (double h = 1.0; h <= 1000.0; h += 1.0) {
    const ExponentialAtmosphereBand& band = ExponentialAtmosphere::BandAt(h);
    if (band.base_altitude_km == previous_base) continue;
    const ExponentialAtmosphereBand& below = ExponentialAtmosphere::BandAt(previous_base);
    const double from_below =
        below.nominal_density_kg_m3 *
        std::exp(-(band.base_altitude_km - below.base_altitude_km) / below.scale_height_km);
    INFO("edge at " << band.base_altitude_km << " km");
    CHECK(std::abs(from_below / band.nominal_density_kg_m3 - 1.0) < 1.4e-3);
    previous_base = band.base_altitude_km;
  }
  CHECK(previous_base == 1000.0);
}

TEST_CASE("exponential_atmosphere: Jet derivative is -rho/H within a band", "[astro]") {
  const ExponentialAtmosphere atmosphere;
  using Jet = ceres::Jet<double, 1>;
  for (double h : {120.5, 420.0, 750.0, 1300.0}) {
    INFO("h = " << h);
    const Jet rho = atmosphere.Density(Jet(h, 0));
    const double step = 1e-3;
    const double fd = (atmosphere.Density(h + step) - atmosphere.Density(h - step)) / (2 * step);
    CHECK(rho.v[0] == Approx(fd).epsilon(1e-7));
    CHECK(rho.v[0] == Approx(-rho.a / ExponentialAtmosphere::BandAt(h).scale_height_km)
                          .epsilon(1e-14));
  }
  // Nested Jets pick the band from the innermost value.
  using Jet2 = ceres::Jet<Jet, 1>;
  const Jet2 rho2 = atmosphere.Density(Jet2(Jet(750.0, 0), 0));
  const double scale_height = 88.667;
  CHECK(rho2.v[0].v[0] ==
        Approx(atmosphere.Density(750.0) / (scale_height * scale_height)).epsilon(1e-13));
}

TEST_CASE("exponential_atmosphere: negative altitude throws", "[astro]") {
  const ExponentialAtmosphere atmosphere;
  CHECK_THROWS_AS(atmosphere.DensityChecked(-0.5), std::out_of_range);
  CHECK_THROWS_WITH(atmosphere.DensityChecked(-2.0),
                    Catch::Contains("-2") && Catch::Contains("[0, inf)"));
}

}  // namespace
}  // namespace ocplab::problems::astro
