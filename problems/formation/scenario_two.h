// Scenario 2 of Mok, Choi, Cho, Bang (2010), KSAS, Sec. 5.2 (air drag):
//
//   Table 3, chief / deputy: RAAN 50 / 50.1 deg, argp 30 / 30.1 deg, a 7500 / 7500 km,
//   i 30 / 30.1 deg, e 0.05 / 0.051, f 30 / 30.1 deg (equal energies at the start);
//   both satellites: 500 kg, Isp 300 s, A = 4 m^2, Cd = 2.2,
//   a_drag = -1/2 Cd (A/m) rho |v| v (drag.h, non-rotating atmosphere, constant mass);
//   three impulse pairs (impulse_problem.h), one every 40000 s; 0.1 kg of fuel in each
//   satellite at the start.
//
// The paper does not name its density model; the default is Vallado's exponential table
// (exponential_atmosphere.h; the orbit flies at about 740-1500 km, outside Kennewell's
// 180-500 km), any altitude -> density function may be given. The paper does not state the
// end of the simulation; it is one interval after the last impulse (160000 s).
//
// Weights: the paper fixes alpha = 0.6, beta = 0.4 (WeightRule::kFixed). The fuel-balancing
// rule (WeightRule::kFuelBalancing) sets them from the fuel left before each impulse,
//
//   alpha = F_d / (F_c + F_d),   beta = F_c / (F_c + F_d),
//
// the satellite with less fuel getting the larger weight. To first order in |dv| / v
// |dv_c| / |dv_d| = beta / alpha = F_c / F_d (impulse_problem.h), so each satellite spends in
// proportion to the fuel it has left and the fractions left stay equal: both run dry at the
// same impulse. With equal fuel the rule is the unweighted problem (eq. 11); the paper's
// 0.6 / 0.4 is the rule with the chief holding 40 % of the fuel.
// Fuel of an impulse: dm = m (1 - exp(-|dv| / (Isp g0))) with m the current wet mass.
#pragma once

#include <functional>
#include <vector>

#include "ocplab/problems/astro/cartesian_state.h"
#include "ocplab/problems/astro/drag.h"
#include "ocplab/problems/astro/orbital_elements.h"
#include "ocplab/problems/formation/impulse_problem.h"

namespace ocplab::problems::formation {

enum class WeightRule {
  kFixed,          ///< alpha and beta as given
  kFuelBalancing,  ///< alpha = F_d / (F_c + F_d), beta = F_c / (F_c + F_d)
};

struct ScenarioTwoOptions {
  astro::ClassicalElements chief = TableThreeChief();
  astro::ClassicalElements deputy = TableThreeDeputy();
  astro::DragProperties vehicle{.drag_coefficient = 2.2, .area_m2 = 4.0};
  double mass_kg = 500.0;  ///< wet mass at the start, both satellites
  double isp_s = 300.0;
  /// Density [kg/m^3] of the altitude [km]; empty: Vallado's exponential model.
  std::function<double(double)> density_kg_m3;
  double impulse_interval_s = 40000.0;
  int impulses = 3;
  double end_time_s = 160000.0;  ///< >= impulses x interval
  double chief_fuel_kg = 0.1, deputy_fuel_kg = 0.1;
  WeightRule rule = WeightRule::kFixed;
  double alpha = 0.6, beta = 0.4;  ///< used by WeightRule::kFixed
  double sample_step_s = 200.0;

  /// Throws InvalidInput naming the field.
  void Validate() const;
  static astro::ClassicalElements TableThreeChief();
  static astro::ClassicalElements TableThreeDeputy();
};

/// One impulse pair of the run.
struct ScenarioTwoImpulse {
  double t_s = 0.0;
  double alpha = 0.0, beta = 0.0;
  ImpulseSolution solution;
  double chief_fuel_kg = 0.0, deputy_fuel_kg = 0.0;  ///< spent by this impulse
  double energy_gap_before = 0.0;  ///< eps_d - eps_c [km^2/s^2]
  double chief_a_after_km = 0.0, deputy_a_after_km = 0.0;
};

/// One sample, with control and without (the same satellites never thrusting).
struct ScenarioTwoSample {
  double t_s = 0.0;
  double chief_a_km = 0.0, deputy_a_km = 0.0;
  double chief_a_uncontrolled_km = 0.0, deputy_a_uncontrolled_km = 0.0;
  astro::Vector3<double> relative_km = astro::Vector3<double>::Zero();
  astro::Vector3<double> relative_uncontrolled_km = astro::Vector3<double>::Zero();
  /// The same satellites without drag and without control: the periodic relative orbit that
  /// drag makes drift away from (drift = relative - relative_drag_free).
  astro::Vector3<double> relative_drag_free_km = astro::Vector3<double>::Zero();
  double chief_fuel_left_percent = 100.0, deputy_fuel_left_percent = 100.0;
};

struct ScenarioTwoResult {
  std::vector<ScenarioTwoImpulse> impulses;
  std::vector<ScenarioTwoSample> samples;  ///< every sample_step_s, the impulse times twice
  double chief_fuel_used_kg = 0.0, deputy_fuel_used_kg = 0.0;
};

/// Runs the scenario. Validates the options; throws InvalidInput when a satellite would need
/// more fuel than it has left.
ScenarioTwoResult SimulateScenarioTwo(const ScenarioTwoOptions& options = {});

}  // namespace ocplab::problems::formation
