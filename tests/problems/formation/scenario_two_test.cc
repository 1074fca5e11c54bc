// Scenario 2 of Mok et al. (2010), KSAS (problems/formation/scenario_two.h): air drag, three
// impulses; the chief spends less than the deputy for alpha > beta, the semi-major axes are
// equal just after each impulse, the fuel-balancing rule keeps the fractions left equal.
#include "ocplab/problems/formation/scenario_two.h"

#include <catch2/catch.hpp>

#include <cmath>

#include "ocplab/core/error.h"

namespace ocplab::problems::formation {
namespace {

TEST_CASE("scenario_two: paper's weights, chief spends less, a matched", "[formation]") {
  ScenarioTwoOptions options;  // alpha 0.6, beta 0.4 (Sec. 5.2)
  options.sample_step_s = 4000.0;
  const ScenarioTwoResult result = SimulateScenarioTwo(options);
  REQUIRE(result.impulses.size() == 3);
  for (const auto& impulse : result.impulses) {
    CHECK(impulse.chief_fuel_kg < impulse.deputy_fuel_kg);
    // First order: dm_c / dm_d = beta / alpha.
    CHECK(impulse.chief_fuel_kg / impulse.deputy_fuel_kg == Approx(0.4 / 0.6).epsilon(1e-3));
    CHECK(std::abs(impulse.deputy_a_after_km - impulse.chief_a_after_km) <= 1e-9);
    CHECK(impulse.energy_gap_before != 0.0);
  }
  CHECK(result.chief_fuel_used_kg < result.deputy_fuel_used_kg);
  // Drag makes the relative orbit drift from the drag-free one; the impulses reduce it.
  const ScenarioTwoSample& last = result.samples.back();
  const double drift = std::abs(last.relative_km.y() - last.relative_drag_free_km.y());
  const double drift_free = std::abs(last.relative_uncontrolled_km.y() - last.relative_drag_free_km.y());
  CHECK(drift < 0.5 * drift_free);
  CHECK(last.t_s == 160000.0);
}

TEST_CASE("scenario_two: the fuel-balancing rule keeps the fractions left equal", "[formation]") {
  ScenarioTwoOptions options;
  options.rule = WeightRule::kFuelBalancing;
  options.chief_fuel_kg = 0.08;
  options.deputy_fuel_kg = 0.12;
  options.impulses = 2;
  options.end_time_s = 80000.0;
  options.sample_step_s = 8000.0;
  const ScenarioTwoResult result = SimulateScenarioTwo(options);
  REQUIRE(result.impulses.size() == 2);
  CHECK(result.impulses[0].alpha == Approx(0.6).epsilon(1e-15));
  CHECK(result.impulses[0].beta == Approx(0.4).epsilon(1e-15));
  const double chief_used = result.chief_fuel_used_kg / options.chief_fuel_kg;
  const double deputy_used = result.deputy_fuel_used_kg / options.deputy_fuel_kg;
  CHECK(chief_used == Approx(deputy_used).epsilon(1e-3));
  CHECK(result.samples.back().chief_fuel_left_percent < 100.0);
}

TEST_CASE("scenario_two: bad options throw InvalidInput", "[formation]") {
  ScenarioTwoOptions options;
  options.alpha = -1.0;
  CHECK_THROWS_AS(SimulateScenarioTwo(options), InvalidInput);
  options = {};
  options.end_time_s = 1000.0;
  CHECK_THROWS_AS(SimulateScenarioTwo(options), InvalidInput);
}

}  // namespace
}  // namespace ocplab::problems::formation
