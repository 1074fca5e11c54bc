// Scenario 1 of Mok et al. (2010), KSAS (problems/formation/scenario_one.h): Table 2 within
// 1 % of the paper, the energy-matched ydot0 of eq. (21), energies equal after the impulse
// and the relative orbit bounded afterwards.
#include "ocplab/problems/formation/scenario_one.h"

#include <catch2/catch.hpp>

#include <cmath>

#include "ocplab/core/error.h"

#include "ocplab/problems/astro/lvlh.h"
#include "ocplab/problems/astro/orbital_elements.h"

namespace ocplab::problems::formation {
namespace {

TEST_CASE("scenario_one: Table 2 within 1 % of the paper", "[formation]") {
  // Mok, Choi, Cho, Bang (2010), KSAS, Table 2: alpha, beta, dm_c, dm_d, dm_sum [g].
  const double table[5][5] = {{0.1, 0.9, 18.4308, 2.0478, 20.4786},
                              {0.4, 0.6, 12.3679, 8.2450, 20.6128},
                              {0.5, 0.5, 10.3066, 10.3062, 20.6128},
                              {0.6, 0.4, 8.2453, 12.3675, 20.6129},
                              {0.9, 0.1, 2.0614, 18.5517, 20.6130}};
  const ScenarioOneSetup setup = SetUpScenarioOne();
  for (const auto& row : table) {
    const ScenarioOneImpulse impulse = ScenarioOneImpulseFor(setup, row[0], row[1]);
    const double chief_g = 1e3 * impulse.chief_fuel_kg, deputy_g = 1e3 * impulse.deputy_fuel_kg;
    INFO("alpha " << row[0] << ": " << chief_g << " " << deputy_g);
    CHECK(chief_g == Approx(row[2]).epsilon(0.01));
    CHECK(deputy_g == Approx(row[3]).epsilon(0.01));
    CHECK(chief_g + deputy_g == Approx(row[4]).epsilon(0.01));
    // The rows other than 0.1/0.9 (whose sum is 0.65 % below the others in the paper) agree
    // to 0.1 %.
    if (row[0] != 0.1) CHECK(chief_g + deputy_g == Approx(row[4]).epsilon(0.001));
    CHECK(std::abs(impulse.deputy_energy_after - impulse.chief_energy_after) <=
          1e-12 * std::abs(impulse.chief_energy_after));
  }
}

TEST_CASE("scenario_one: ydot0 matches the energies, the paper's value needs thetadot_c", "[formation]") {
  const ScenarioOneSetup setup = SetUpScenarioOne();
  const problems::astro::CartesianState<double> nominal =
      problems::astro::DeputyStateFromLvlh(setup.chief_initial, setup.nominal_relative);
  const double chief_energy = problems::astro::SpecificOrbitalEnergy(setup.chief_initial);
  CHECK(std::abs(problems::astro::SpecificOrbitalEnergy(nominal) - chief_energy) <= 1e-12 * std::abs(chief_energy));
  // Hand check: ydot0 ~ -(rdot xdot + xdot^2/2 + mu z^2 / (2 r^3)) / (thetadot r) = -0.1258 m/s.
  CHECK(1e3 * setup.along_track_rate_km_s == Approx(-0.12583).margin(5e-5));
  ScenarioOneOptions options;
  options.rate = NominalRate::kChiefAngularRate;
  // Eq. (21) prints ydot0 = -0.1817 m/s.
  CHECK(1e3 * SetUpScenarioOne(options).along_track_rate_km_s == Approx(-0.1817).margin(5e-5));
}

TEST_CASE("scenario_one: the relative orbit is bounded after the impulse", "[formation]") {
  const ScenarioOneSetup setup = SetUpScenarioOne();
  const ScenarioOneTrajectory trajectory =
      SimulateScenarioOne(setup, ScenarioOneImpulseFor(setup, 0.5, 0.5));
  // Periodic after the impulse: back to the same relative position after each common period
  // (1 mm), while without the impulse the deputy drifts kilometres per orbit.
  CHECK(trajectory.return_error_km <= 1e-6);
  CHECK(trajectory.return_error_uncontrolled_km >= 10.0);
  CHECK(trajectory.max_distance_km <= 15.0);
  CHECK(trajectory.max_distance_uncontrolled_km >= 20.0);
  // Fig. 3: the normalised deputy energy is -0.5 after the impulse.
  CHECK(trajectory.samples.back().normalised_deputy_energy == Approx(-0.5).epsilon(1e-11));
  CHECK(std::abs(trajectory.samples.front().normalised_deputy_energy + 0.5) >= 1e-5);
}

TEST_CASE("scenario_one: bad options throw InvalidInput", "[formation]") {
  ScenarioOneOptions options;
  options.total_orbits = 0.5;
  CHECK_THROWS_AS(SetUpScenarioOne(options), InvalidInput);
  options = {};
  options.samples_per_orbit = 2;
  CHECK_THROWS_AS(SetUpScenarioOne(options), InvalidInput);
}

}  // namespace
}  // namespace ocplab::problems::formation
