#include "ocplab/problems/astro/kennewell_atmosphere.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <catch2/catch.hpp>
#include <ceres/jet.h>

namespace ocplab::problems::astro {
namespace {

TEST_CASE("kennewell_atmosphere: calibrated levels reproduce Park et al. Table 5", "[astro]") {
  // Park et al. (2008), Table 5: density at 400 km printed to 4 significant digits. The
  // model value must round to the printed one: |rho - printed| <= 0.5e-15 kg/m^3.
  struct Case {
    const char* name;
    double printed_kg_m3;
    double temperature_k;
  };
  for (const Case& c : {Case{"max", 7.112e-12, 1248.0}, Case{"mean", 3.653e-12, 1085.0},
                        Case{"min", 1.388e-12, 912.0}}) {
    INFO("level " << c.name);
    const KennewellAtmosphere atmosphere(SolarInputsFromName(c.name));
    CHECK(atmosphere.exospheric_temperature_k() == Approx(c.temperature_k).epsilon(1e-14));
    CHECK(std::abs(atmosphere.DensityChecked(400.0) - c.printed_kg_m3) <= 0.5e-15);
  }
  // Measured relative residuals against the printed values (header comment).
  CHECK(KennewellAtmosphere(SolarActivity::kMax).Density(400.0) / 7.112e-12 - 1.0 ==
        Approx(5.0004e-5).epsilon(1e-3));
  CHECK(KennewellAtmosphere(SolarActivity::kMean).Density(400.0) / 3.653e-12 - 1.0 ==
        Approx(-1.5811e-6).epsilon(1e-3));
  CHECK(KennewellAtmosphere(SolarActivity::kMin).Density(400.0) / 1.388e-12 - 1.0 ==
        Approx(-1.3154e-5).epsilon(1e-3));
}

TEST_CASE("kennewell_atmosphere: density matches a hand computation", "[astro]") {
  // F10.7 = 150, Ap = 10: T = 900 + 2.5*80 + 1.5*10 = 1115 K; at h = 300 km,
  // m = 27 - 0.012*100 = 25.8, H = 1115/25.8 = 43.217054 km,
  // rho = 6e-10 exp(-125/43.217054) = 3.32665695e-11 kg/m^3.
  const KennewellAtmosphere atmosphere({.f107_sfu = 150.0, .ap = 10.0});
  CHECK(atmosphere.exospheric_temperature_k() == 1115.0);
  CHECK(atmosphere.ScaleHeightKm(300.0) == Approx(43.217054).epsilon(1e-7));
  CHECK(atmosphere.DensityChecked(300.0) == Approx(3.32665695e-11).epsilon(1e-8));
  CHECK(atmosphere.DensityChecked(180.0) > atmosphere.DensityChecked(500.0));
}

TEST_CASE("kennewell_atmosphere: invalid inputs throw with field and range", "[astro]") {
  CHECK_THROWS_AS(KennewellAtmosphere({.f107_sfu = 49.9, .ap = 10.0}), std::invalid_argument);
  CHECK_THROWS_WITH(KennewellAtmosphere({.f107_sfu = 401.0, .ap = 10.0}),
                    Catch::Contains("f107_sfu") && Catch::Contains("401") &&
                        Catch::Contains("[50, 400]"));
  CHECK_THROWS_WITH(KennewellAtmosphere({.f107_sfu = 100.0, .ap = -1.0}),
                    Catch::Contains("ap = -1") && Catch::Contains("[0, 400]"));
  CHECK_THROWS_AS(
      KennewellAtmosphere({.f107_sfu = std::numeric_limits<double>::quiet_NaN(), .ap = 0.0}),
      std::invalid_argument);
  CHECK_NOTHROW(KennewellAtmosphere({.f107_sfu = 50.0, .ap = 400.0}));

  const KennewellAtmosphere atmosphere(SolarActivity::kMean);
  CHECK_THROWS_AS(atmosphere.DensityChecked(179.9), std::out_of_range);
  CHECK_THROWS_WITH(atmosphere.DensityChecked(500.5),
                    Catch::Contains("500.5") && Catch::Contains("[180, 500]"));
  CHECK_NOTHROW(atmosphere.DensityChecked(180.0));
  CHECK_NOTHROW(atmosphere.DensityChecked(500.0));
}

TEST_CASE("kennewell_atmosphere: solar activity names", "[astro]") {
  CHECK(SolarActivityFromName("max") == SolarActivity::kMax);
  CHECK(SolarActivityFromName("mean") == SolarActivity::kMean);
  CHECK(SolarActivityFromName("min") == SolarActivity::kMin);
  CHECK(ToString(SolarActivity::kMean) == "mean");
  CHECK(SolarInputsFromName("max").f107_sfu == 200.2);
  CHECK(SolarInputsFromName("min").ap == 15.0);
  CHECK_THROWS_AS(SolarActivityFromName("Max"), std::invalid_argument);
  CHECK_THROWS_WITH(SolarInputsFromName("average"),
                    Catch::Contains("average") && Catch::Contains("max, mean, min"));
}

TEST_CASE("kennewell_atmosphere: Jet derivatives match finite differences", "[astro]") {
  const KennewellAtmosphere atmosphere(SolarActivity::kMax);
  const double h = 420.0;
  const double step = 1e-2;
  const double fd = (atmosphere.Density(h + step) - atmosphere.Density(h - step)) / (2 * step);

  using Jet = ceres::Jet<double, 1>;
  const Jet rho = atmosphere.Density(Jet(h, 0));
  CHECK(rho.a == atmosphere.Density(h));
  CHECK(rho.v[0] == Approx(fd).epsilon(1e-7));
  // Closed form: d rho/dh = -rho (m(h) - 0.012 (h - 175)) / T.
  const double m = 27.0 - 0.012 * (h - 200.0);
  CHECK(rho.v[0] ==
        Approx(-rho.a * (m - 0.012 * (h - 175.0)) / atmosphere.exospheric_temperature_k())
            .epsilon(1e-13));

  // Nested Jet: second derivative against a central difference of the first.
  using Jet2 = ceres::Jet<Jet, 1>;
  const Jet2 rho2 = atmosphere.Density(Jet2(Jet(h, 0), 0));
  const auto first = [&](double x) { return atmosphere.Density(Jet(x, 0)).v[0]; };
  const double fd2 = (first(h + step) - first(h - step)) / (2 * step);
  CHECK(rho2.v[0].v[0] == Approx(fd2).epsilon(1e-7));
  CHECK(rho2.v[0].a == Approx(rho.v[0]).epsilon(1e-15));
}

}  // namespace
}  // namespace ocplab::problems::astro
