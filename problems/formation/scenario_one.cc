#include "ocplab/problems/formation/scenario_one.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "ocplab/core/angles.h"
#include "ocplab/core/error.h"
#include "ocplab/problems/astro/lvlh.h"
#include "ocplab/problems/astro/two_body_propagation.h"
#include "ocplab/problems/formation/energy_matching.h"

namespace ocplab::problems::formation {
namespace {

double NormalisedEnergy(const astro::CartesianState<double>& chief,
                        const astro::CartesianState<double>& deputy) {
  return astro::SpecificOrbitalEnergy(deputy) * astro::SemiMajorAxis(chief) / astro::kMuEarth;
}

struct Pair {
  astro::CartesianState<double> chief, deputy;
};

std::vector<Pair> PropagatePair(const Pair& initial, const std::vector<double>& times) {
  const astro::PropagationOptions two_body;
  const auto chief = astro::PropagateToTimes(initial.chief, times, two_body);
  const auto deputy = astro::PropagateToTimes(initial.deputy, times, two_body);
  std::vector<Pair> pairs;
  for (size_t k = 0; k < times.size(); ++k) pairs.push_back({chief[k], deputy[k]});
  return pairs;
}

}  // namespace

astro::ClassicalElements ScenarioOneOptions::TableOneChief() {
  return {.semi_major_axis_km = 8000.0,
          .eccentricity = 0.20,
          .inclination_rad = 50.0 * kDegree,
          .raan_rad = 30.0 * kDegree,
          .argument_of_periapsis_rad = 40.0 * kDegree,
          .true_anomaly_rad = 30.0 * kDegree};
}

void ScenarioOneOptions::Validate() const {
  if (!(chief.semi_major_axis_km > 0.0) || !(chief.eccentricity >= 0.0 && chief.eccentricity < 1.0)) {
    throw InvalidInput("chief elements", FormatNumber(chief.semi_major_axis_km),
                       "an elliptic orbit (a > 0, 0 <= e < 1)");
  }
  if (!(impulse_after_orbits > 0.0 && std::isfinite(impulse_after_orbits))) {
    throw InvalidInput("impulse_after_orbits", FormatNumber(impulse_after_orbits), "> 0");
  }
  if (!(total_orbits > impulse_after_orbits && std::isfinite(total_orbits))) {
    throw InvalidInput("total_orbits", FormatNumber(total_orbits), "> impulse_after_orbits");
  }
  if (!(mass_kg > 0.0)) throw InvalidInput("mass_kg", FormatNumber(mass_kg), "> 0");
  if (!(isp_s > 0.0)) throw InvalidInput("isp_s", FormatNumber(isp_s), "> 0");
  if (samples_per_orbit < 8) {
    throw InvalidInput("samples_per_orbit", std::to_string(samples_per_orbit), ">= 8");
  }
}

ScenarioOneSetup SetUpScenarioOne(const ScenarioOneOptions& options) {
  options.Validate();
  ScenarioOneSetup setup;
  setup.options = options;
  const double a = options.chief.semi_major_axis_km;
  const double mean_motion = std::sqrt(astro::kMuEarth / (a * a * a));
  setup.period_s = 2.0 * std::numbers::pi / mean_motion;
  setup.chief_initial = astro::StateFromElements(options.chief);
  const astro::LvlhFrame<double> frame = astro::MakeLvlhFrame(setup.chief_initial);
  setup.rate_rad_s =
      options.rate == NominalRate::kMeanMotion ? mean_motion : frame.angular_rate_rad_s;
  astro::CartesianState<double> relative;
  relative.position_km = {0.0, 0.0, options.z0_over_a * a};
  relative.velocity_km_s = {options.xdot0_over_n_a * setup.rate_rad_s * a, 0.0, 0.0};
  relative.velocity_km_s.y() = EnergyMatchedAlongTrackRate(setup.chief_initial, relative);
  setup.along_track_rate_km_s = relative.velocity_km_s.y();
  setup.nominal_relative = relative;
  relative.position_km += options.position_error_km;
  setup.deputy_initial = astro::DeputyStateFromLvlh(setup.chief_initial, relative);
  setup.impulse_time_s = options.impulse_after_orbits * setup.period_s;
  const astro::PropagationOptions two_body;
  setup.chief_before = astro::Propagate(setup.chief_initial, setup.impulse_time_s, two_body);
  setup.deputy_before = astro::Propagate(setup.deputy_initial, setup.impulse_time_s, two_body);
  return setup;
}

ImpulseProblem ScenarioOneProblem(const ScenarioOneSetup& setup, double alpha, double beta) {
  return {.chief = setup.chief_before, .deputy = setup.deputy_before, .alpha = alpha, .beta = beta};
}

ScenarioOneImpulse ScenarioOneImpulseFor(const ScenarioOneSetup& setup, double alpha,
                                         double beta) {
  const ImpulseProblem problem = ScenarioOneProblem(setup, alpha, beta);
  ScenarioOneImpulse impulse;
  impulse.alpha = alpha;
  impulse.beta = beta;
  impulse.solution = SolveImpulseAnalytically(problem);
  const double m = setup.options.mass_kg, isp = setup.options.isp_s;
  impulse.chief_fuel_kg = PropellantForImpulse(m, astro::Norm(impulse.solution.chief_dv_km_s), isp);
  impulse.deputy_fuel_kg = PropellantForImpulse(m, astro::Norm(impulse.solution.deputy_dv_km_s), isp);
  const ImpulsedStates after = ApplyImpulses(problem, impulse.solution);
  impulse.chief_energy_after = astro::SpecificOrbitalEnergy(after.chief);
  impulse.deputy_energy_after = astro::SpecificOrbitalEnergy(after.deputy);
  return impulse;
}

ScenarioOneTrajectory SimulateScenarioOne(const ScenarioOneSetup& setup,
                                          const ScenarioOneImpulse& impulse) {
  const ScenarioOneOptions& options = setup.options;
  const int before = static_cast<int>(std::ceil(options.impulse_after_orbits * options.samples_per_orbit));
  const int after = static_cast<int>(
      std::ceil((options.total_orbits - options.impulse_after_orbits) * options.samples_per_orbit));
  const double end_s = options.total_orbits * setup.period_s;
  std::vector<double> times_before, times_after;
  for (int k = 0; k <= before; ++k) times_before.push_back(setup.impulse_time_s * k / before);
  for (int k = 0; k <= after; ++k) {
    times_after.push_back((end_s - setup.impulse_time_s) * k / after);
  }
  const ImpulsedStates kicked =
      ApplyImpulses(ScenarioOneProblem(setup, impulse.alpha, impulse.beta), impulse.solution);
  const std::vector<Pair> first = PropagatePair({setup.chief_initial, setup.deputy_initial}, times_before);
  const std::vector<Pair> controlled = PropagatePair({kicked.chief, kicked.deputy}, times_after);
  const std::vector<Pair> uncontrolled =
      PropagatePair({setup.chief_before, setup.deputy_before}, times_after);

  ScenarioOneTrajectory trajectory;
  for (size_t k = 0; k + 1 < first.size(); ++k) {
    ScenarioOneSample sample;
    sample.t_s = times_before[k];
    sample.relative_km = astro::RelativeStateInLvlh(first[k].chief, first[k].deputy).position_km;
    sample.relative_uncontrolled_km = sample.relative_km;
    sample.normalised_deputy_energy = NormalisedEnergy(first[k].chief, first[k].deputy);
    sample.normalised_deputy_energy_uncontrolled = sample.normalised_deputy_energy;
    trajectory.samples.push_back(sample);
  }
  const astro::Vector3<double> start =
      astro::RelativeStateInLvlh(kicked.chief, kicked.deputy).position_km;
  for (size_t k = 0; k < controlled.size(); ++k) {
    ScenarioOneSample sample;
    sample.t_s = setup.impulse_time_s + times_after[k];
    sample.relative_km =
        astro::RelativeStateInLvlh(controlled[k].chief, controlled[k].deputy).position_km;
    sample.relative_uncontrolled_km =
        astro::RelativeStateInLvlh(uncontrolled[k].chief, uncontrolled[k].deputy).position_km;
    sample.normalised_deputy_energy = NormalisedEnergy(controlled[k].chief, controlled[k].deputy);
    sample.normalised_deputy_energy_uncontrolled =
        NormalisedEnergy(uncontrolled[k].chief, uncontrolled[k].deputy);
    trajectory.max_distance_km = std::max(trajectory.max_distance_km, astro::Norm(sample.relative_km));
    trajectory.max_distance_uncontrolled_km =
        std::max(trajectory.max_distance_uncontrolled_km, astro::Norm(sample.relative_uncontrolled_km));
    trajectory.samples.push_back(sample);
  }
  // Return to the impulse point after whole common periods (and chief periods without control).
  const double common_a = astro::SemiMajorAxis(kicked.chief);
  trajectory.common_period_s = 2.0 * std::numbers::pi * std::sqrt(common_a * common_a * common_a / astro::kMuEarth);
  std::vector<double> returns, returns_uncontrolled;
  for (int k = 1; setup.impulse_time_s + k * trajectory.common_period_s <= end_s * (1 + 1e-12); ++k) {
    returns.push_back(k * trajectory.common_period_s);
    returns_uncontrolled.push_back(k * setup.period_s);
  }
  const std::vector<Pair> back = PropagatePair({kicked.chief, kicked.deputy}, returns);
  const std::vector<Pair> back_uncontrolled =
      PropagatePair({setup.chief_before, setup.deputy_before}, returns_uncontrolled);
  const astro::Vector3<double> start_uncontrolled =
      astro::RelativeStateInLvlh(setup.chief_before, setup.deputy_before).position_km;
  for (size_t k = 0; k < back.size(); ++k) {
    trajectory.return_error_km = std::max(
        trajectory.return_error_km,
        astro::Norm(astro::Vector3<double>(
            astro::RelativeStateInLvlh(back[k].chief, back[k].deputy).position_km - start)));
    trajectory.return_error_uncontrolled_km = std::max(
        trajectory.return_error_uncontrolled_km,
        astro::Norm(astro::Vector3<double>(
            astro::RelativeStateInLvlh(back_uncontrolled[k].chief, back_uncontrolled[k].deputy)
                .position_km -
            start_uncontrolled)));
  }
  return trajectory;
}

}  // namespace ocplab::problems::formation
