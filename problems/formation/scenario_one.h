// Scenario 1 of Mok, Choi, Cho, Bang (2010), KSAS, Sec. 5.1 (no disturbance):
//
//   chief (Table 1): RAAN 30 deg, argp 40 deg, a 8000 km, i 50 deg, e 0.20, f 30 deg;
//   deputy nominal (21): x0 = y0 = 0, z0 = 0.001 a, xdot0 = 0.0002 n a, zdot0 = 0,
//     ydot0 from energy matching (energy_matching.h);
//   initial error (22): dx0 = -0.05 km, dy0 = 0.02 km, dz0 = 0.01 km, no velocity error,
//     so the energies differ and the relative orbit drifts;
//   one impulse pair (impulse_problem.h) after one chief orbit, 6 orbits in all, two-body
//   motion (two_body_propagation.h), 500 kg each, Isp 300 s; Table 2 gives the fuel of the
//   impulse for five weight pairs.
//
// n in (21): the paper defines n = sqrt(mu / a^3) (text after eq. 2), which gives
// ydot0 = -0.12583 m/s; its printed -0.1817 m/s is what (21) gives with n replaced by the
// chief's angular rate thetadot_c at f = 30 deg (1.2912e-3 rad/s against 8.8234e-4 rad/s).
// Both are offered (NominalRate); Table 2 hardly depends on it (the energy gap comes from the
// position error). The normalised deputy energy of Fig. 3 is eps_d / (mu / a_c) with a_c
// the chief's semi-major axis at the time (the chief thrusts too), -0.5 once matched.
#pragma once

#include <vector>

#include "ocplab/problems/astro/cartesian_state.h"
#include "ocplab/problems/astro/orbital_elements.h"
#include "ocplab/problems/formation/impulse_problem.h"

namespace ocplab::problems::formation {

/// The rate n of xdot0 = 0.0002 n a in eq. (21).
enum class NominalRate {
  kMeanMotion,         ///< n = sqrt(mu / a^3), the paper's definition
  kChiefAngularRate,   ///< thetadot_c at the initial time, reproduces the printed ydot0
};

struct ScenarioOneOptions {
  astro::ClassicalElements chief = TableOneChief();
  double z0_over_a = 0.001;
  double xdot0_over_n_a = 0.0002;
  NominalRate rate = NominalRate::kMeanMotion;
  astro::Vector3<double> position_error_km{-0.05, 0.02, 0.01};
  double impulse_after_orbits = 1.0;  ///< > 0
  double total_orbits = 6.0;          ///< > impulse_after_orbits
  double mass_kg = 500.0;
  double isp_s = 300.0;
  int samples_per_orbit = 200;  ///< >= 8

  /// Throws InvalidInput naming the field.
  void Validate() const;
  /// Table 1 of the paper.
  static astro::ClassicalElements TableOneChief();
};

/// The initial states and the states just before the impulse (weights not yet chosen).
struct ScenarioOneSetup {
  ScenarioOneOptions options;
  double period_s = 0.0;                   ///< chief period 2 pi sqrt(a^3 / mu)
  double rate_rad_s = 0.0;                 ///< n used in (21)
  double along_track_rate_km_s = 0.0;      ///< ydot0 of (21)
  astro::CartesianState<double> nominal_relative;  ///< (21) in LVLH
  astro::CartesianState<double> chief_initial, deputy_initial;  ///< inertial, with error (22)
  double impulse_time_s = 0.0;
  astro::CartesianState<double> chief_before, deputy_before;  ///< at the impulse
};

/// The impulse for one weight pair and its fuel.
struct ScenarioOneImpulse {
  double alpha = 0.5, beta = 0.5;
  ImpulseSolution solution;
  double chief_fuel_kg = 0.0, deputy_fuel_kg = 0.0;
  double chief_energy_after = 0.0, deputy_energy_after = 0.0;  ///< [km^2/s^2]
};

/// One sample of the simulation: relative state in LVLH, with and without the impulse.
struct ScenarioOneSample {
  double t_s = 0.0;
  astro::Vector3<double> relative_km = astro::Vector3<double>::Zero();  ///< with control
  astro::Vector3<double> relative_uncontrolled_km = astro::Vector3<double>::Zero();
  double normalised_deputy_energy = 0.0;  ///< eps_d a_c / mu, with control
  double normalised_deputy_energy_uncontrolled = 0.0;
};

struct ScenarioOneTrajectory {
  std::vector<ScenarioOneSample> samples;
  double common_period_s = 0.0;  ///< period after the impulse (both satellites)
  /// max over k >= 1 of |rho(t_i + k T+) - rho(t_i)| [km] after the impulse at t_i: zero for
  /// a bounded (periodic) relative orbit; the same without control with the chief's period.
  double return_error_km = 0.0;
  double return_error_uncontrolled_km = 0.0;
  /// max |rho| after the impulse [km], with and without control.
  double max_distance_km = 0.0;
  double max_distance_uncontrolled_km = 0.0;
};

/// Builds the initial states and propagates them to the impulse. Validates the options.
ScenarioOneSetup SetUpScenarioOne(const ScenarioOneOptions& options = {});

/// The problem at the impulse for weights (alpha, beta).
ImpulseProblem ScenarioOneProblem(const ScenarioOneSetup& setup, double alpha, double beta);

/// Solves the impulse analytically for (alpha, beta) and computes its fuel.
ScenarioOneImpulse ScenarioOneImpulseFor(const ScenarioOneSetup& setup, double alpha, double beta);

/// Propagates the whole scenario with and without the impulse.
ScenarioOneTrajectory SimulateScenarioOne(const ScenarioOneSetup& setup,
                                          const ScenarioOneImpulse& impulse);

}  // namespace ocplab::problems::formation
