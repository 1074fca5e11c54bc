// One-year E/W and N/S station-keeping planner on the mean-element model (Kim et al. 2006,
// sec. 3 and Fig. 1), with the N/S targeting strategies of the spec:
//
// Schedule: N/S planned at t = k T_ns from the epoch, E/W at t = lead + k T_ew (lead = 2 days),
// so that each N/S burn comes two days before an E/W pair (paper, sec. 3.2).
// E/W, every T_ew = 7 days at t_k: predict the free mean longitude L(t) and eccentricity
// vector e(t) over [t_k, t_k + T_ew]; estimate the acceleration A = 2 (L(T) - L_k - D_k T)/T^2
// and choose the drift change dD so that L(T) = L_s + A T^2/16, which centres the cycle's
// parabola on the station longitude L_s (excursion +-|A| T^2/16); the drift change acts from
// the middle of the burn pair, and the half revolution between the burns, during which the
// first burn's eccentricity part also changes the drift, is accounted for. Sun-pointing perigee
// (Soop 1994, sec. 4.3): the eccentricity target at mid-cycle is e_t = r_c u_s(t_mid)
// (r_c = 0.0002356, eq. 4; u_s the Sun's right-ascension direction), de = e_t - e(t_mid),
// by default not limited: the paper does no initialisation, its first pair jumps from Table 1's
// e to the sun-pointing circle (sec. 3.1, Fig. 3 "at 5 o'clock"); an optional limit per cycle
// spreads that initial correction over several pairs.
// Two-part burn (eq. 3 along-track): dV1 at right ascension Lambda1 = arg(de) and dV2 half a
// revolution later, with dV1 + dV2 = S = (n/2) da (da from dD) and dV1 - dV2 = E =
// (n a/2)|de|, so one pair corrects drift and eccentricity at cost max(|S|, |E|).
//
// N/S, every T_ns = 14 days, two days before an E/W burn: predict the free inclination-vector
// drift delta(t) over [t_b, t_b + T_ns] from i0 = i(t_b); target i_t by strategy (c = 0,
// R = latitude margin 0.04 deg):
//   node-rule  i_t = |i0| (cos 270 deg, sin 270 deg): the node moved to 270 deg so that the
//              inclination then decreases (the paper's rule, after Agrawal 1986);
//   mct        i_t = c - R D/|D|, D = delta(T_ns) (Maximum Compensation Target);
//   tbct       i_t = c - D/2 (Track-Back Chord Target);
//   mft        the MftTargetNlp solution (Minimum Fuel Target), solved by the caller's
//              solver (problems do not see solvers/);
//   mft-window the burn planned at the N/S epoch as the multi-phase NsBurnWindow problem
//              (ns_targeting_multiphase.h): its time free within ns_window_days, its
//              direction the right ascension at that time, in ns_burn_parts parts, solved by
//              the caller's ns_burn_solver and executed as returned (no re-planning).
// The burn is dV_w = n a (i_t - i0).(cos Lambda, sin Lambda) at the first pass after the
// planning epoch of Lambda = arg(i_t - i0) or Lambda + pi (eq. 3), re-planned at that pass.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ocplab/problems/astro/astronomical_time.h"
#include "ocplab/problems/geo/cowell_propagation.h"
#include "ocplab/problems/geo/geo_elements.h"
#include "ocplab/problems/geo/geo_mean_model.h"
#include "ocplab/problems/geo/mft_target_nlp.h"
#include "ocplab/problems/geo/ns_targeting_multiphase.h"

namespace ocplab::problems::geo {

/// N/S targeting strategy.
enum class NsStrategy { kNodeRule, kMct, kTbct, kMft, kMftWindow };

/// "node-rule", "mct", "tbct", "mft", "mft-window".
std::string ToString(NsStrategy strategy);
/// Inverse of ToString; throws InvalidInput (field "ns_strategy") otherwise.
NsStrategy NsStrategyFromString(const std::string& name);
/// All strategies in display order.
std::vector<NsStrategy> AllNsStrategies();

/// Solves one MFT targeting NLP: the target, or nullopt when the solve failed.
using MftSolver = std::function<std::optional<Eigen::Vector2d>(const MftTargetNlp&)>;
/// Plans one windowed N/S burn (NsBurnWindow): its parts, or nullopt when the solve failed.
using NsBurnSolver = std::function<std::optional<std::vector<NsBurn>>(const NsCycle&)>;

/// Table 1 of the paper: epoch 2008-12-01 00:00 UTC and the osculating elements, with the
/// mean longitude set to the station longitude [deg east].
GeoElements Table1Elements(double station_longitude_deg);
/// Julian date of the Table 1 epoch.
double Table1JulianDate();

/// The planner's inputs.
struct StationKeepingOptions {
  double station_longitude_deg = 128.2;  ///< [deg east], in (-180, 360)
  NsStrategy ns_strategy = NsStrategy::kNodeRule;
  double epoch_julian_date = Table1JulianDate();
  /// Initial mean elements; Table1Elements(station_longitude_deg) for the paper's runs.
  GeoElements initial = Table1Elements(128.2);
  double duration_days = 365.0;          ///< (0, 7000]
  double ew_cycle_days = 7.0;            ///< [1, 60]
  double ns_cycle_days = 14.0;           ///< [1, 120]
  /// N/S burns at k T_ns from the epoch, E/W pairs at lead + k T_ew, [0, ew cycle).
  double ns_lead_days = 2.0;
  double box_deg = 0.05;                 ///< half-width in longitude and latitude
  double longitude_margin_deg = 0.03;    ///< mean longitude kept within, (0, box]
  double latitude_margin_deg = 0.04;     ///< inclination target radius R, (0, box]
  double eccentricity_control_radius = 0.0002356;  ///< r_c (eq. 4), [0, 0.01]
  /// Largest eccentricity correction of one E/W pair, [1e-7, 0.01]; 0.01 = no limit (the
  /// paper). The first burn of a pair shifts the drift for half a day, by about 0.015 deg of
  /// longitude per 1e-4 of |de| (accounted for in the drift target).
  double max_eccentricity_step = 0.01;
  bool east_west = true;                 ///< plan E/W burns (false: N/S only)
  GeoForceModel model;
  double step_days = 0.25;               ///< RK4 step of the mean model, (0, 1]
  MftSolver mft_solver;                  ///< required for NsStrategy::kMft
  NsBurnSolver ns_burn_solver;           ///< required for NsStrategy::kMftWindow
  double ns_window_days = 0.5;           ///< mft-window: the first part within, [0.02, 10]
  int ns_burn_parts = 2;                 ///< mft-window: 1 or 2 parts
  /// Throws InvalidInput naming the first field out of range.
  void Validate() const;
};

/// One impulsive burn.
struct Maneuver {
  double time_days = 0.0;        ///< after the epoch
  std::string kind;              ///< "ew-1", "ew-2" or "ns"
  Impulse impulse;               ///< [km/s]
  double right_ascension_rad = 0.0;
  double dv_m_s = 0.0;           ///< |impulse| [m/s]
};

/// Mean elements at a time [days after the epoch].
struct PlanSample {
  double time_days = 0.0;
  GeoElements elements;
};

/// The year planned.
struct StationKeepingResult {
  std::vector<Maneuver> maneuvers;
  std::vector<PlanSample> samples;        ///< every step_days, and at the burns
  std::vector<PlanSample> ew_cycle_starts;  ///< state at each E/W planning epoch
  double ew_dv_m_s = 0.0;
  double ns_dv_m_s = 0.0;
  double max_mean_longitude_excursion_deg = 0.0;  ///< max |L - L_s|
  /// max (|L - L_s| + 2 e): the daily longitude libration of the mean orbit included.
  double max_longitude_excursion_deg = 0.0;
  double max_inclination_deg = 0.0;               ///< max i (= max latitude)
  double max_eccentricity = 0.0;
  /// MFT (or mft-window) solves that failed (the TBCT target was used instead)
  int mft_failures = 0;
};

/// Plans and simulates the maneuvers over options.duration_days.
StationKeepingResult PlanStationKeeping(const StationKeepingOptions& options);

/// The mean elements at sample_days (non-decreasing, >= t0) from x0 at t0 [days after
/// jd0], applying the impulses (sorted) with Lambda the mean right ascension at their
/// times: the planner's own execution, replayed.
std::vector<GeoElements> ReplayMean(const GeoElements& x0, double jd0, double t0,
                                    const std::vector<double>& sample_days,
                                    const std::vector<TimedImpulse>& impulses,
                                    const GeoForceModel& model, double step_days);

}  // namespace ocplab::problems::geo
