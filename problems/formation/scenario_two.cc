#include "ocplab/problems/formation/scenario_two.h"

#include <cmath>

#include "ocplab/core/angles.h"
#include "ocplab/core/error.h"
#include "ocplab/problems/astro/exponential_atmosphere.h"
#include "ocplab/problems/astro/lvlh.h"
#include "ocplab/problems/astro/two_body_propagation.h"

namespace ocplab::problems::formation {
namespace {

astro::ClassicalElements Elements(double raan, double argp, double a, double i, double e,
                                  double f) {
  return {.semi_major_axis_km = a,
          .eccentricity = e,
          .inclination_rad = i * kDegree,
          .raan_rad = raan * kDegree,
          .argument_of_periapsis_rad = argp * kDegree,
          .true_anomaly_rad = f * kDegree};
}

}  // namespace

astro::ClassicalElements ScenarioTwoOptions::TableThreeChief() {
  return Elements(50.0, 30.0, 7500.0, 30.0, 0.05, 30.0);
}

astro::ClassicalElements ScenarioTwoOptions::TableThreeDeputy() {
  return Elements(50.1, 30.1, 7500.0, 30.1, 0.051, 30.1);
}

void ScenarioTwoOptions::Validate() const {
  if (!(mass_kg > 0.0)) throw InvalidInput("mass_kg", FormatNumber(mass_kg), "> 0");
  if (!(isp_s > 0.0)) throw InvalidInput("isp_s", FormatNumber(isp_s), "> 0");
  if (!(impulse_interval_s > 0.0 && std::isfinite(impulse_interval_s))) {
    throw InvalidInput("impulse_interval_s", FormatNumber(impulse_interval_s), "> 0");
  }
  if (impulses < 0) throw InvalidInput("impulses", std::to_string(impulses), ">= 0");
  if (!(end_time_s >= impulses * impulse_interval_s && std::isfinite(end_time_s))) {
    throw InvalidInput("end_time_s", FormatNumber(end_time_s), ">= impulses x interval");
  }
  if (!(chief_fuel_kg > 0.0 && chief_fuel_kg < mass_kg)) {
    throw InvalidInput("chief_fuel_kg", FormatNumber(chief_fuel_kg), "in (0, mass_kg)");
  }
  if (!(deputy_fuel_kg > 0.0 && deputy_fuel_kg < mass_kg)) {
    throw InvalidInput("deputy_fuel_kg", FormatNumber(deputy_fuel_kg), "in (0, mass_kg)");
  }
  if (rule == WeightRule::kFixed) {
    ImpulseProblem weights;
    weights.alpha = alpha;
    weights.beta = beta;
    weights.chief.position_km = weights.deputy.position_km = {1.0, 0.0, 0.0};
    weights.chief.velocity_km_s = weights.deputy.velocity_km_s = {0.0, 1.0, 0.0};
    weights.Validate();
  }
  if (!(sample_step_s > 0.0)) throw InvalidInput("sample_step_s", FormatNumber(sample_step_s), "> 0");
}

ScenarioTwoResult SimulateScenarioTwo(const ScenarioTwoOptions& options) {
  options.Validate();
  astro::PropagationOptions propagation;
  const astro::ExponentialAtmosphere atmosphere;
  propagation.drag = astro::DragModel{
      .vehicle = options.vehicle,
      .mass_kg = options.mass_kg,
      .density_kg_m3 = options.density_kg_m3
                           ? options.density_kg_m3
                           : std::function<double(double)>(
                                 [atmosphere](double h_km) { return atmosphere.Density(h_km); })};

  astro::CartesianState<double> chief = astro::StateFromElements(options.chief);
  astro::CartesianState<double> deputy = astro::StateFromElements(options.deputy);
  astro::CartesianState<double> chief_free = chief, deputy_free = deputy;
  astro::CartesianState<double> chief_kepler = chief, deputy_kepler = deputy;
  const astro::PropagationOptions two_body;
  double chief_fuel = options.chief_fuel_kg, deputy_fuel = options.deputy_fuel_kg;
  double chief_mass = options.mass_kg, deputy_mass = options.mass_kg;

  ScenarioTwoResult result;
  std::vector<double> boundaries = {0.0};
  for (int k = 1; k <= options.impulses; ++k) boundaries.push_back(k * options.impulse_interval_s);
  if (options.end_time_s > boundaries.back()) boundaries.push_back(options.end_time_s);

  for (size_t segment = 0; segment + 1 < boundaries.size(); ++segment) {
    const double t0 = boundaries[segment], t1 = boundaries[segment + 1];
    const int steps = std::max(1, static_cast<int>(std::ceil((t1 - t0) / options.sample_step_s)));
    std::vector<double> times;
    for (int k = 0; k <= steps; ++k) times.push_back((t1 - t0) * k / steps);
    const auto c = astro::PropagateToTimes(chief, times, propagation);
    const auto d = astro::PropagateToTimes(deputy, times, propagation);
    const auto cf = astro::PropagateToTimes(chief_free, times, propagation);
    const auto df = astro::PropagateToTimes(deputy_free, times, propagation);
    const auto ck = astro::PropagateToTimes(chief_kepler, times, two_body);
    const auto dk = astro::PropagateToTimes(deputy_kepler, times, two_body);
    for (size_t k = 0; k < times.size(); ++k) {
      ScenarioTwoSample sample;
      sample.t_s = t0 + times[k];
      sample.chief_a_km = astro::SemiMajorAxis(c[k]);
      sample.deputy_a_km = astro::SemiMajorAxis(d[k]);
      sample.chief_a_uncontrolled_km = astro::SemiMajorAxis(cf[k]);
      sample.deputy_a_uncontrolled_km = astro::SemiMajorAxis(df[k]);
      sample.relative_km = astro::RelativeStateInLvlh(c[k], d[k]).position_km;
      sample.relative_uncontrolled_km = astro::RelativeStateInLvlh(cf[k], df[k]).position_km;
      sample.relative_drag_free_km = astro::RelativeStateInLvlh(ck[k], dk[k]).position_km;
      sample.chief_fuel_left_percent = 100.0 * chief_fuel / options.chief_fuel_kg;
      sample.deputy_fuel_left_percent = 100.0 * deputy_fuel / options.deputy_fuel_kg;
      result.samples.push_back(sample);
    }
    chief = c.back();
    deputy = d.back();
    chief_free = cf.back();
    deputy_free = df.back();
    chief_kepler = ck.back();
    deputy_kepler = dk.back();
    if (static_cast<int>(segment) >= options.impulses) continue;

    ImpulseProblem problem{.chief = chief, .deputy = deputy};
    if (options.rule == WeightRule::kFixed) {
      problem.alpha = options.alpha;
      problem.beta = options.beta;
    } else {
      problem.alpha = deputy_fuel / (chief_fuel + deputy_fuel);
      problem.beta = chief_fuel / (chief_fuel + deputy_fuel);
    }
    ScenarioTwoImpulse impulse;
    impulse.t_s = t1;
    impulse.alpha = problem.alpha;
    impulse.beta = problem.beta;
    impulse.energy_gap_before = problem.EnergyGap();
    impulse.solution = SolveImpulseAnalytically(problem);
    impulse.chief_fuel_kg =
        PropellantForImpulse(chief_mass, astro::Norm(impulse.solution.chief_dv_km_s), options.isp_s);
    impulse.deputy_fuel_kg = PropellantForImpulse(
        deputy_mass, astro::Norm(impulse.solution.deputy_dv_km_s), options.isp_s);
    if (impulse.chief_fuel_kg > chief_fuel || impulse.deputy_fuel_kg > deputy_fuel) {
      throw InvalidInput("fuel", FormatNumber(std::min(chief_fuel, deputy_fuel)),
                         "enough fuel left for the impulse at t = " + FormatNumber(t1) + " s");
    }
    chief_fuel -= impulse.chief_fuel_kg;
    deputy_fuel -= impulse.deputy_fuel_kg;
    chief_mass -= impulse.chief_fuel_kg;
    deputy_mass -= impulse.deputy_fuel_kg;
    result.chief_fuel_used_kg += impulse.chief_fuel_kg;
    result.deputy_fuel_used_kg += impulse.deputy_fuel_kg;
    const ImpulsedStates after = ApplyImpulses(problem, impulse.solution);
    chief = after.chief;
    deputy = after.deputy;
    impulse.chief_a_after_km = astro::SemiMajorAxis(chief);
    impulse.deputy_a_after_km = astro::SemiMajorAxis(deputy);
    result.impulses.push_back(impulse);
  }
  return result;
}

}  // namespace ocplab::problems::formation
