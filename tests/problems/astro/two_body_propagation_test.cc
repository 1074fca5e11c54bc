#include "ocplab/problems/astro/two_body_propagation.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "ocplab/core/angles.h"
#include "ocplab/problems/astro/exponential_atmosphere.h"
#include "ocplab/problems/astro/kennewell_atmosphere.h"
#include "ocplab/problems/astro/orbital_elements.h"

namespace ocplab::problems::astro {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double Period(double a_km) { return kTwoPi * std::sqrt(a_km * a_km * a_km / kMuEarth); }

TEST_CASE("two_body_propagation: energy and angular momentum over 10 orbits", "[astro]") {
  // Mok et al. (2010) Table 1 chief (a = 8000 km, e = 0.2) and an e = 0.5 orbit; measured
  // relative energy drift 4.9e-12 and 6.9e-12 with the default 1e-12 tolerances.
  for (const ClassicalElements& el :
       {ClassicalElements{8000.0, 0.2, 50.0 * kDegree, 30.0 * kDegree, 40.0 * kDegree,
                          30.0 * kDegree},
        ClassicalElements{20000.0, 0.5, 63.4 * kDegree, 100.0 * kDegree, 270.0 * kDegree, 0.0}}) {
    INFO("e = " << el.eccentricity);
    const CartesianState<double> initial = StateFromElements(el);
    const CartesianState<double> final_state =
        Propagate(initial, 10.0 * Period(el.semi_major_axis_km), PropagationOptions{});
    const double e0 = SpecificOrbitalEnergy(initial);
    CHECK(std::abs(SpecificOrbitalEnergy(final_state) / e0 - 1.0) < 1e-10);
    const Vector3<double> h0 = initial.position_km.cross(initial.velocity_km_s);
    const Vector3<double> h1 = final_state.position_km.cross(final_state.velocity_km_s);
    CHECK((h1 - h0).norm() / h0.norm() < 1e-10);
  }
}

TEST_CASE("two_body_propagation: circular orbit returns after one period", "[astro]") {
  const double a = kEarthRadiusKm + 400.0;
  const CartesianState<double> initial =
      StateFromElements({a, 0.0, 97.0 * kDegree, 10.0 * kDegree, 0.0, 0.0});
  const double period = Period(a);
  const std::vector<CartesianState<double>> states =
      PropagateToTimes(initial, {0.0, 0.5 * period, period}, PropagationOptions{});
  REQUIRE(states.size() == 3);
  CHECK((states[0].position_km - initial.position_km).norm() == 0.0);
  // Half a period: diametrically opposite, velocity reversed. One period: back to the
  // start (measured 4.5e-8 km and 5.1e-11 km/s with the default 1e-12 tolerances).
  CHECK((states[1].position_km + initial.position_km).norm() < 2e-7);
  CHECK((states[1].velocity_km_s + initial.velocity_km_s).norm() < 2e-10);
  CHECK((states[2].position_km - initial.position_km).norm() < 2e-7);
  CHECK((states[2].velocity_km_s - initial.velocity_km_s).norm() < 2e-10);
  // Same answer from the single-time entry point.
  const CartesianState<double> once = Propagate(initial, period, PropagationOptions{});
  CHECK((once.position_km - states[2].position_km).norm() < 1e-9);
}

TEST_CASE("two_body_propagation: J2 node regression matches the secular rate", "[astro]") {
  // Classical first-order secular rate dRAAN/dt = -3/2 n J2 (R/p)^2 cos i. Compared over
  // 15 orbits at the same argument of latitude, so short-period terms largely cancel;
  // measured relative difference 2.0e-3 (first order in J2, as expected).
  const double a = 7000.0;
  const double inclination = 50.0 * kDegree;
  const CartesianState<double> initial =
      StateFromElements({a, 0.0, inclination, 0.0, 0.0, 0.0});
  PropagationOptions options;
  options.include_j2 = true;
  const double duration = 15.0 * Period(a);
  const ClassicalElements final_el = ElementsFromState(Propagate(initial, duration, options));
  const double n = std::sqrt(kMuEarth / (a * a * a));
  const double rate = -1.5 * n * kJ2 * std::pow(kEarthRadiusKm / a, 2) * std::cos(inclination);
  const double drift = std::remainder(final_el.raan_rad, kTwoPi);
  CHECK(drift == Approx(rate * duration).epsilon(4e-3));
  CHECK(final_el.inclination_rad == Approx(inclination).epsilon(1e-3));
  // Without J2 the node stays put.
  const ClassicalElements kepler_el =
      ElementsFromState(Propagate(initial, duration, PropagationOptions{}));
  CHECK(std::abs(std::remainder(kepler_el.raan_rad, kTwoPi)) < 1e-12);
}

TEST_CASE("two_body_propagation: drag decay matches the circular-orbit rate", "[astro]") {
  // Park et al. (2008) satellite at 400 km, solar max (Kennewell). For a circular orbit,
  // da/dt = -(Cd A/m) rho sqrt(mu a) (their eq. 10 with v^2 = mu/a), so one revolution
  // loses 2 pi (Cd A/m) rho a^2 (x 1e3 for m^2/kg * kg/m^3 * km^2 -> km) = 0.11867 km.
  // Measured: 0.118793 km, +1.0e-3, the density rise as the orbit sinks 0.12 km.
  const KennewellAtmosphere atmosphere(SolarActivity::kMax);
  PropagationOptions options;
  options.drag = DragModel{.vehicle = {.drag_coefficient = 3.4, .area_m2 = 13.6},
                           .mass_kg = 800.0,
                           .density_kg_m3 = [&](double h) { return atmosphere.Density(h); }};
  const double a = kEarthRadiusKm + 400.0;
  const CartesianState<double> initial = StateFromElements({a, 0.0, 97.0 * kDegree, 0.0, 0.0, 0.0});
  const double period = Period(a);
  const double loss = a - SemiMajorAxis(Propagate(initial, period, options));
  const double expected = kTwoPi * 1e3 * (3.4 * 13.6 / 800.0) * atmosphere.Density(400.0) * a * a;
  CHECK(loss == Approx(expected).epsilon(2e-3));
  CHECK(expected == Approx(0.11867).epsilon(1e-4));
}

TEST_CASE("two_body_propagation: exponential drag on the formation orbit", "[astro]") {
  // Mok et al. (2010) scenario 2 chief over 40000 s: energy falls, at a rate bounded by the
  // drag at perigee (747 km) and apogee (1497 km) altitudes.
  const ExponentialAtmosphere atmosphere;
  const DragProperties vehicle{.drag_coefficient = 2.2, .area_m2 = 4.0};
  PropagationOptions options;
  options.drag = DragModel{.vehicle = vehicle,
                           .mass_kg = 500.0,
                           .density_kg_m3 = [&](double h) { return atmosphere.Density(h); }};
  const CartesianState<double> initial = StateFromElements(
      {7500.0, 0.05, 30.0 * kDegree, 50.0 * kDegree, 30.0 * kDegree, 30.0 * kDegree});
  const double duration = 40000.0;
  const double energy_loss =
      SpecificOrbitalEnergy(initial) - SpecificOrbitalEnergy(Propagate(initial, duration, options));
  // Power per unit mass |a_drag| v at perigee and apogee.
  const auto power = [&](double r) {
    const double v = std::sqrt(kMuEarth * (2.0 / r - 1.0 / 7500.0));
    return DragAccelerationMagnitude(vehicle, 500.0, atmosphere.Density(r - kEarthRadiusKm), v) *
           v;
  };
  CHECK(energy_loss > power(7500.0 * 1.05) * duration);
  CHECK(energy_loss < power(7500.0 * 0.95) * duration);
}

TEST_CASE("two_body_propagation: invalid options throw", "[astro]") {
  const CartesianState<double> initial = StateFromElements({7000.0, 0.0, 0.0, 0.0, 0.0, 0.0});
  PropagationOptions options;
  options.absolute_tolerance = 0.0;
  CHECK_THROWS_WITH(Propagate(initial, 10.0, options),
                    Catch::Contains("absolute_tolerance") && Catch::Contains("(0, inf)"));
  options = PropagationOptions{};
  options.drag = DragModel{};
  CHECK_THROWS_WITH(Propagate(initial, 10.0, options), Catch::Contains("density_kg_m3"));
  options.drag->density_kg_m3 = [](double) { return 0.0; };
  options.drag->mass_kg = -1.0;
  CHECK_THROWS_WITH(Propagate(initial, 10.0, options), Catch::Contains("drag.mass_kg"));
  CHECK_THROWS_AS(Propagate(initial, -1.0, PropagationOptions{}), std::invalid_argument);
  CHECK_THROWS_WITH(PropagateToTimes(initial, {5.0, 2.0}, PropagationOptions{}),
                    Catch::Contains("non-decreasing"));
  // A density model's own range check propagates out of the integrator.
  const KennewellAtmosphere kennewell(SolarActivity::kMean);
  options.drag->mass_kg = 500.0;
  options.drag->density_kg_m3 = [&](double h) { return kennewell.DensityChecked(h); };
  CHECK_THROWS_AS(Propagate(initial, 10.0, options), std::out_of_range);
}

}  // namespace
}  // namespace ocplab::problems::astro
