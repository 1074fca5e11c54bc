#include "ocplab/problems/astro/orbital_elements.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <catch2/catch.hpp>
#include <ceres/jet.h>

#include "ocplab/core/angles.h"

namespace ocplab::problems::astro {
namespace {

// |a - b| modulo 2 pi.
double AngleError(double a, double b) {
  return std::abs(std::remainder(a - b, 2.0 * std::numbers::pi));
}

ClassicalElements Elements(double a, double e, double i_deg, double raan_deg, double argp_deg,
                           double nu_deg) {
  return {a, e, i_deg * kDegree, raan_deg * kDegree, argp_deg * kDegree, nu_deg * kDegree};
}

TEST_CASE("orbital_elements: Vallado Example 2-5 (RV2COE)", "[astro]") {
  // Vallado (2013), 4th ed., Example 2-5. The book prints p = 11067.790 km,
  // a = 36127.343 km, e = 0.832853, i = 87.870 deg, RAAN = 227.898 deg, argp = 53.38 deg,
  // nu = 92.335 deg, carrying its own intermediate rounding (we get p = 11067.798 km); the
  // tolerances are 0.01 km, 1e-6, 0.002 deg and 0.01 deg for the 2-decimal argp.
  const CartesianState<double> state{
      .position_km = Vector3<double>(6524.834, 6862.875, 6448.296),
      .velocity_km_s = Vector3<double>(4.901327, 5.533756, -1.976341)};
  const ClassicalElements el = ElementsFromState(state);
  const double p = el.semi_major_axis_km * (1.0 - el.eccentricity * el.eccentricity);
  CHECK(p == Approx(11067.790).margin(0.01));
  CHECK(el.semi_major_axis_km == Approx(36127.343).margin(0.01));
  CHECK(el.eccentricity == Approx(0.832853).margin(1e-6));
  CHECK(el.inclination_rad / kDegree == Approx(87.870).margin(0.002));
  CHECK(el.raan_rad / kDegree == Approx(227.898).margin(0.002));
  CHECK(el.argument_of_periapsis_rad / kDegree == Approx(53.38).margin(0.01));
  CHECK(el.true_anomaly_rad / kDegree == Approx(92.335).margin(0.002));
}

TEST_CASE("orbital_elements: Vallado Example 2-6 (COE2RV)", "[astro]") {
  // Vallado (2013), 4th ed., Example 2-6: p = 11067.790 km, e = 0.83285, i = 87.87 deg,
  // RAAN = 227.89 deg, argp = 53.38 deg, nu = 92.335 deg give r = (6525.368, 6861.532,
  // 6449.119) km and v = (4.902279, 5.533140, -1.975710) km/s; we must round to those.
  const double e = 0.83285;
  const ClassicalElements el =
      Elements(11067.790 / (1.0 - e * e), e, 87.87, 227.89, 53.38, 92.335);
  const CartesianState<double> state = StateFromElements(el);
  const Vector3<double> r(6525.368, 6861.532, 6449.119);
  const Vector3<double> v(4.902279, 5.533140, -1.975710);
  for (int k = 0; k < 3; ++k) {
    CHECK(state.position_km[k] == Approx(r[k]).margin(5e-4));
    CHECK(state.velocity_km_s[k] == Approx(v[k]).margin(5e-7));
  }
}

TEST_CASE("orbital_elements: round trips on regular orbits", "[astro]") {
  const std::vector<ClassicalElements> orbits = {
      Elements(20000.0, 0.5, 63.4, 100.0, 270.0, 200.0),   // e = 0.5, inclined
      Elements(8000.0, 0.2, 50.0, 30.0, 40.0, 30.0),       // Mok et al. Table 1 chief
      Elements(7500.0, 0.051, 30.1, 50.1, 30.1, 30.1),     // Mok et al. Table 3 deputy
      Elements(26560.0, 0.74, 116.6, 300.0, 5.0, 359.0),   // retrograde, Molniya-like e
      Elements(-20000.0, 1.5, 30.0, 10.0, 20.0, 40.0),     // hyperbolic
  };
  for (const ClassicalElements& el : orbits) {
    INFO("a = " << el.semi_major_axis_km << ", e = " << el.eccentricity);
    const ClassicalElements back = ElementsFromState(StateFromElements(el));
    CHECK(back.semi_major_axis_km == Approx(el.semi_major_axis_km).epsilon(1e-10));
    CHECK(back.eccentricity == Approx(el.eccentricity).epsilon(1e-10));
    CHECK(AngleError(back.inclination_rad, el.inclination_rad) < 1e-10);
    CHECK(AngleError(back.raan_rad, el.raan_rad) < 1e-10);
    CHECK(AngleError(back.argument_of_periapsis_rad, el.argument_of_periapsis_rad) < 1e-10);
    CHECK(AngleError(back.true_anomaly_rad, el.true_anomaly_rad) < 1e-10);
  }
}

TEST_CASE("orbital_elements: singular and near-singular orbits round trip", "[astro]") {
  struct Case {
    const char* name;
    ClassicalElements elements;
  };
  const std::vector<Case> cases = {
      {"circular inclined (argp = 0, nu = u)", Elements(6778.137, 0.0, 51.6, 30.0, 0.0, 45.0)},
      {"elliptic equatorial (argp = longitude of periapsis)",
       Elements(10000.0, 0.1, 0.0, 0.0, 120.0, 10.0)},
      {"elliptic retrograde equatorial", Elements(10000.0, 0.1, 180.0, 0.0, 60.0, 300.0)},
      {"circular equatorial (nu = true longitude)", Elements(42164.0, 0.0, 0.0, 0.0, 0.0, 75.0)},
      {"near circular, near equatorial (regular branch)",
       Elements(7000.0, 1e-6, 1e-6 / kDegree, 80.0, 10.0, 20.0)},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const CartesianState<double> state = StateFromElements(c.elements);
    const ClassicalElements back = ElementsFromState(state);
    const CartesianState<double> again = StateFromElements(back);
    CHECK((again.position_km - state.position_km).norm() / state.position_km.norm() < 1e-12);
    CHECK((again.velocity_km_s - state.velocity_km_s).norm() / state.velocity_km_s.norm() <
          1e-12);
    CHECK(back.semi_major_axis_km == Approx(c.elements.semi_major_axis_km).epsilon(1e-10));
    CHECK(back.eccentricity == Approx(c.elements.eccentricity).margin(1e-12));
    CHECK(AngleError(back.inclination_rad, c.elements.inclination_rad) < 1e-10);
    // The angle that carries the position along the orbit is conserved in every branch.
    CHECK(AngleError(back.raan_rad + back.argument_of_periapsis_rad + back.true_anomaly_rad,
                     c.elements.raan_rad + c.elements.argument_of_periapsis_rad +
                         c.elements.true_anomaly_rad) < 1e-10);
  }
  // The conventions themselves.
  const ClassicalElements circular = ElementsFromState(StateFromElements(cases[0].elements));
  CHECK(circular.argument_of_periapsis_rad == 0.0);
  CHECK(AngleError(circular.true_anomaly_rad, 45.0 * kDegree) < 1e-12);
  const ClassicalElements equatorial = ElementsFromState(StateFromElements(cases[1].elements));
  CHECK(equatorial.raan_rad == 0.0);
  CHECK(AngleError(equatorial.argument_of_periapsis_rad, 120.0 * kDegree) < 1e-10);
  const ClassicalElements geo = ElementsFromState(StateFromElements(cases[3].elements));
  CHECK(geo.raan_rad == 0.0);
  CHECK(geo.argument_of_periapsis_rad == 0.0);
  CHECK(AngleError(geo.true_anomaly_rad, 75.0 * kDegree) < 1e-12);
}

TEST_CASE("orbital_elements: energy and semi-major axis from the state", "[astro]") {
  const CartesianState<double> state =
      StateFromElements(Elements(20000.0, 0.5, 63.4, 100.0, 270.0, 200.0));
  CHECK(SpecificOrbitalEnergy(state) == Approx(-kMuEarth / 40000.0).epsilon(1e-13));
  CHECK(SemiMajorAxis(state) == Approx(20000.0).epsilon(1e-13));
  // vis-viva at this point: v^2 = mu (2/r - 1/a).
  const double r = state.position_km.norm();
  CHECK(state.velocity_km_s.squaredNorm() ==
        Approx(kMuEarth * (2.0 / r - 1.0 / 20000.0)).epsilon(1e-13));
}

TEST_CASE("orbital_elements: energy derivatives with ceres::Jet", "[astro]") {
  // d eps / d r = mu r / r^3, d eps / d v = v; d a / d eps = mu / (2 eps^2).
  using Jet = ceres::Jet<double, 6>;
  const CartesianState<double> state =
      StateFromElements(Elements(8000.0, 0.2, 50.0, 30.0, 40.0, 30.0));
  CartesianState<Jet> jet;
  for (int k = 0; k < 3; ++k) {
    jet.position_km[k] = Jet(state.position_km[k], k);
    jet.velocity_km_s[k] = Jet(state.velocity_km_s[k], 3 + k);
  }
  const Jet energy = SpecificOrbitalEnergy(jet);
  const Jet a = SemiMajorAxis(jet);
  const double r3 = std::pow(state.position_km.norm(), 3);
  for (int k = 0; k < 3; ++k) {
    CHECK(energy.v[k] == Approx(kMuEarth * state.position_km[k] / r3).epsilon(1e-14));
    CHECK(energy.v[3 + k] == Approx(state.velocity_km_s[k]).epsilon(1e-14));
    CHECK(a.v[3 + k] == Approx(kMuEarth / (2.0 * energy.a * energy.a) * energy.v[3 + k])
                            .epsilon(1e-13));
  }
}

TEST_CASE("orbital_elements: invalid inputs throw", "[astro]") {
  CHECK_THROWS_WITH(StateFromElements(Elements(7000.0, -0.1, 10, 0, 0, 0)),
                    Catch::Contains("eccentricity") && Catch::Contains("-0.1"));
  CHECK_THROWS_AS(StateFromElements(Elements(7000.0, 1.0, 10, 0, 0, 0)),
                  std::invalid_argument);
  CHECK_THROWS_WITH(StateFromElements(Elements(-7000.0, 0.3, 10, 0, 0, 0)),
                    Catch::Contains("semi_major_axis_km"));
  CHECK_THROWS_WITH(StateFromElements(Elements(7000.0, 0.3, 190, 0, 0, 0)),
                    Catch::Contains("inclination_rad") && Catch::Contains("[0, pi]"));
  CHECK_THROWS_WITH(StateFromElements(Elements(-20000.0, 1.5, 10, 0, 0, 150)),
                    Catch::Contains("true_anomaly_rad"));

  const Vector3<double> r(7000.0, 0.0, 0.0);
  CHECK_THROWS_AS(ElementsFromState({.position_km = r, .velocity_km_s = {1.0, 0.0, 0.0}}),
                  std::domain_error);
  const double v_escape = std::sqrt(2.0 * kMuEarth / 7000.0);
  CHECK_THROWS_WITH(
      ElementsFromState({.position_km = r, .velocity_km_s = {0.0, v_escape, 0.0}}),
      Catch::Contains("parabolic"));
  CHECK_THROWS_AS(ElementsFromState({}), std::domain_error);
}

}  // namespace
}  // namespace ocplab::problems::astro
