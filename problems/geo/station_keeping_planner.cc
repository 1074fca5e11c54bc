#include "ocplab/problems/geo/station_keeping_planner.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "ocplab/core/angles.h"
#include "ocplab/core/error.h"
#include "ocplab/problems/astro/sun_moon_ephemeris.h"

namespace ocplab::problems::geo {
namespace {

constexpr double kDay = astro::kSecondsPerDay;

void CheckRange(const char* field, double value, double low, double high) {
  if (!(value >= low && value <= high)) {
    throw InvalidInput(field, FormatNumber(value),
                       "[" + FormatNumber(low) + ", " + FormatNumber(high) + "]");
  }
}

Eigen::Vector2d InclinationVector(const GeoElements& x) { return {x.w_c, x.w_s}; }

// Rate of the mean right ascension [rad/day].
double RightAscensionRate(const GeoElements& x) {
  return (kEarthRotationRate + LongitudeDriftRate(x.semi_major_axis_km)) * kDay;
}

// Days from jd until the mean right ascension next equals target modulo `period` (2 pi or pi).
double DaysToRightAscension(const GeoElements& x, double jd, double target, double period) {
  double gap = std::fmod(target - MeanRightAscension(x, jd), period);
  if (gap < 0.0) gap += period;
  return gap / RightAscensionRate(x);
}

Eigen::Vector2d SunDirection(double jd) {
  const astro::Vector3<double> sun = astro::SunPosition(jd);
  return Eigen::Vector2d(sun.x(), sun.y()).normalized();
}

// Free mean evolution from x at time t over `days`, one sample per step (first = x).
std::vector<GeoElements> Predict(const GeoElements& x, double jd, double days, double step,
                                 const GeoForceModel& model) {
  const int steps = static_cast<int>(std::ceil(days / step - 1e-9));
  std::vector<GeoElements> out{x};
  GeoElements y = x;
  for (int k = 1; k <= steps; ++k) {
    const double h = std::min(step, days - (k - 1) * step);
    y = PropagateMean(y, jd + (k - 1) * step, h, model, step);
    out.push_back(y);
  }
  return out;
}

// The simulated satellite: mean elements at time t, with samples every step.
class Simulation {
 public:
  Simulation(const StationKeepingOptions& options, StationKeepingResult& result)
      : options_(options), result_(result), x_(options.initial) {
    result_.samples.push_back({0.0, x_});
  }

  const GeoElements& x() const { return x_; }
  double t() const { return t_; }
  double jd() const { return options_.epoch_julian_date + t_; }

  void AdvanceTo(double t_to) {
    while (t_ < t_to - 1e-12) {
      const double next_grid = (std::floor(t_ / options_.step_days + 1e-9) + 1.0) *
                               options_.step_days;
      const double t_next = std::min(next_grid, t_to);
      x_ = PropagateMean(x_, jd(), t_next - t_, options_.model, options_.step_days);
      t_ = t_next;
      result_.samples.push_back({t_, x_});
    }
  }

  void Burn(const std::string& kind, const Impulse& impulse) {
    const double ra = MeanRightAscension(x_, jd());
    x_ = ApplyImpulse(x_, ra, impulse);
    const double dv = std::sqrt(impulse.radial_km_s * impulse.radial_km_s +
                                impulse.along_track_km_s * impulse.along_track_km_s +
                                impulse.normal_km_s * impulse.normal_km_s) *
                      1e3;
    result_.maneuvers.push_back({t_, kind, impulse, ra, dv});
    result_.samples.push_back({t_, x_});
  }

 private:
  const StationKeepingOptions& options_;
  StationKeepingResult& result_;
  GeoElements x_;
  double t_ = 0.0;
};

void PlanEastWest(const StationKeepingOptions& o, Simulation& sim) {
  const double period = o.ew_cycle_days;
  const GeoElements x = sim.x();
  const double jd = sim.jd();
  const std::vector<GeoElements> free = Predict(x, jd, period, o.step_days, o.model);
  const GeoElements mid = PropagateMean(x, jd, 0.5 * period, o.model, o.step_days);
  const Eigen::Vector2d e_target =
      o.eccentricity_control_radius * SunDirection(jd + 0.5 * period);
  Eigen::Vector2d de = e_target - Eigen::Vector2d(mid.e_c, mid.e_s);
  if (de.norm() > o.max_eccentricity_step) de *= o.max_eccentricity_step / de.norm();
  const double lambda1 = std::atan2(de.y(), de.x());
  const double first = DaysToRightAscension(x, jd, lambda1, 2.0 * std::numbers::pi);
  const double half = std::numbers::pi / RightAscensionRate(x);

  const double station = o.station_longitude_deg * kDegree;
  const double l0 = std::remainder(x.mean_longitude_rad - station, 2.0 * std::numbers::pi);
  const double l_end =
      std::remainder(free.back().mean_longitude_rad - station, 2.0 * std::numbers::pi);
  const double d0 = MeanRates(x, jd, o.model).mean_longitude_rad;
  const double acceleration = 2.0 * (l_end - l0 - d0 * period) / (period * period);
  const double target_end = acceleration * period * period / 16.0;
  const double a = x.semi_major_axis_km;
  const double slope = (LongitudeDriftRate(a + 1e-3) - LongitudeDriftRate(a - 1e-3)) / 2e-3;
  const double n = MeanMotion(a);
  const double difference = 0.5 * n * a * de.norm();  // E = (n a / 2)|de| [km/s]
  // Between the two burns the eccentricity part E/2 of the first one also changes the drift,
  // by slope (2/n) E/2, which moves L by that times the half revolution.
  const double pair_offset = slope * (2.0 / n) * (0.5 * difference) * half * kDay;
  const double applied_at = first + 0.5 * half;
  const double d_drift =
      (target_end - l_end - pair_offset) / (period - applied_at) / kDay;  // [rad/s]
  const double sum = 0.5 * n * (d_drift / slope);  // S = (n/2) da [km/s]

  sim.AdvanceTo(sim.t() + first);
  sim.Burn("ew-1", {0.0, 0.5 * (sum + difference), 0.0});
  sim.AdvanceTo(sim.t() + half);
  sim.Burn("ew-2", {0.0, 0.5 * (sum - difference), 0.0});
}

Eigen::Vector2d NsTarget(const StationKeepingOptions& o, const GeoElements& x, double jd,
                         StationKeepingResult& result) {
  const std::vector<GeoElements> free = Predict(x, jd, o.ns_cycle_days, o.step_days, o.model);
  const Eigen::Vector2d i0 = InclinationVector(x);
  const double radius = std::sin(o.latitude_margin_deg * kDegree);
  const Eigen::Vector2d drift_end = InclinationVector(free.back()) - i0;
  const Eigen::Vector2d tbct = -0.5 * drift_end;
  switch (o.ns_strategy) {
    case NsStrategy::kNodeRule:
      return Eigen::Vector2d(0.0, -i0.norm());
    case NsStrategy::kMct:
      return -radius * drift_end.normalized();
    case NsStrategy::kTbct:
      return tbct;
    case NsStrategy::kMft: {
      MftTarget data{i0, {}, {}, Eigen::Vector2d::Zero(), radius};
      for (size_t j = 1; j < free.size(); ++j) {
        data.times.push_back(std::min(o.ns_cycle_days, j * o.step_days));
        data.drift.push_back(InclinationVector(free[j]) - i0);
      }
      const MftTargetNlp nlp(std::move(data));
      const std::optional<Eigen::Vector2d> target = o.mft_solver(nlp);
      if (target) return *target;
      ++result.mft_failures;
      return tbct;
    }
    case NsStrategy::kMftWindow:  // planned by PlanNorthSouthWindow; this is its fallback
      return tbct;
  }
  return tbct;
}

/// mft-window: the burn parts planned at the epoch and executed as planned; false when the
/// solve failed.
bool PlanNorthSouthWindow(const StationKeepingOptions& o, Simulation& sim) {
  const double horizon = o.ns_cycle_days + o.ns_window_days;
  const std::vector<GeoElements> free = Predict(sim.x(), sim.jd(), horizon, o.step_days, o.model);
  NsCycle cycle;
  cycle.initial = InclinationVector(sim.x());
  for (size_t j = 1; j < free.size(); ++j) {
    cycle.times.push_back(std::min(horizon, j * o.step_days));
    cycle.drift.push_back(InclinationVector(free[j]) - cycle.initial);
  }
  cycle.radius = std::sin(o.latitude_margin_deg * kDegree);
  cycle.right_ascension_rad = MeanRightAscension(sim.x(), sim.jd());
  cycle.right_ascension_rate_rad_day = RightAscensionRate(sim.x());
  cycle.velocity_km_s = MeanMotion(sim.x().semi_major_axis_km) * sim.x().semi_major_axis_km;
  cycle.window_days = o.ns_window_days;
  cycle.parts = o.ns_burn_parts;
  const std::optional<std::vector<NsBurn>> burns = o.ns_burn_solver(cycle);
  if (!burns) return false;
  const double epoch = sim.t();
  for (const NsBurn& burn : *burns) {
    sim.AdvanceTo(epoch + burn.time_days);
    sim.Burn("ns", {0.0, 0.0, 1e-3 * burn.dv_m_s});
  }
  return true;
}

void PlanNorthSouth(const StationKeepingOptions& o, Simulation& sim,
                    StationKeepingResult& result) {
  if (o.ns_strategy == NsStrategy::kMftWindow) {
    if (PlanNorthSouthWindow(o, sim)) return;
    ++result.mft_failures;  // then the TBCT target (NsTarget's default) as for the others
  }
  const Eigen::Vector2d first = NsTarget(o, sim.x(), sim.jd(), result) -
                                InclinationVector(sim.x());
  if (first.norm() < 1e-12) return;  // MFT: the free drift already stays in the circle
  sim.AdvanceTo(sim.t() + DaysToRightAscension(sim.x(), sim.jd(), std::atan2(first.y(), first.x()),
                                               std::numbers::pi));
  const Eigen::Vector2d change = NsTarget(o, sim.x(), sim.jd(), result) -
                                 InclinationVector(sim.x());
  if (change.norm() < 1e-12) return;
  const double ra = MeanRightAscension(sim.x(), sim.jd());
  const double n = MeanMotion(sim.x().semi_major_axis_km);
  const double dv_w = n * sim.x().semi_major_axis_km *
                      change.dot(Eigen::Vector2d(std::cos(ra), std::sin(ra)));
  sim.Burn("ns", {0.0, 0.0, dv_w});
}

}  // namespace

std::string ToString(NsStrategy strategy) {
  switch (strategy) {
    case NsStrategy::kNodeRule: return "node-rule";
    case NsStrategy::kMct: return "mct";
    case NsStrategy::kTbct: return "tbct";
    case NsStrategy::kMft: return "mft";
    case NsStrategy::kMftWindow: return "mft-window";
  }
  return "node-rule";
}

NsStrategy NsStrategyFromString(const std::string& name) {
  for (NsStrategy s : AllNsStrategies()) {
    if (ToString(s) == name) return s;
  }
  throw InvalidInput("ns_strategy", name, "node-rule, mct, tbct, mft, mft-window");
}

std::vector<NsStrategy> AllNsStrategies() {
  return {NsStrategy::kNodeRule, NsStrategy::kMct, NsStrategy::kTbct, NsStrategy::kMft,
          NsStrategy::kMftWindow};
}

double Table1JulianDate() { return astro::JulianDate({2008, 12, 1, 0, 0, 0.0}); }

GeoElements Table1Elements(double station_longitude_deg) {
  GeoElements x = ElementsFromClassical(42164.806, 0.0001142, 0.037512 * kDegree,
                                        118.423 * kDegree, 253.708 * kDegree,
                                        31.8157 * kDegree, Table1JulianDate());
  x.mean_longitude_rad = std::remainder(station_longitude_deg * kDegree, 2.0 * std::numbers::pi);
  return x;
}

void StationKeepingOptions::Validate() const {
  CheckRange("station_longitude_deg", station_longitude_deg, -180.0, 360.0);
  CheckRange("duration_days", duration_days, 1e-9, 7000.0);
  CheckRange("ew_cycle_days", ew_cycle_days, 1.0, 60.0);
  CheckRange("ns_cycle_days", ns_cycle_days, 1.0, 120.0);
  CheckRange("ns_lead_days", ns_lead_days, 0.0, ew_cycle_days - 1e-9);
  CheckRange("box_deg", box_deg, 1e-6, 5.0);
  CheckRange("longitude_margin_deg", longitude_margin_deg, 1e-6, box_deg);
  CheckRange("latitude_margin_deg", latitude_margin_deg, 1e-6, box_deg);
  CheckRange("eccentricity_control_radius", eccentricity_control_radius, 0.0, 0.01);
  CheckRange("max_eccentricity_step", max_eccentricity_step, 1e-7, 0.01);
  CheckRange("step_days", step_days, 1e-4, 1.0);
  CheckRange("initial.semi_major_axis_km", initial.semi_major_axis_km, 40000.0, 45000.0);
  model.Validate();
  if (ns_strategy == NsStrategy::kMft && !mft_solver) {
    throw InvalidInput("mft_solver", "none", "a solver for the MFT targeting NLP");
  }
  CheckRange("ns_window_days", ns_window_days, 0.02, 10.0);
  if (ns_burn_parts != 1 && ns_burn_parts != 2) {
    throw InvalidInput("ns_burn_parts", std::to_string(ns_burn_parts), "1 or 2");
  }
  if (ns_strategy == NsStrategy::kMftWindow && !ns_burn_solver) {
    throw InvalidInput("ns_burn_solver", "none", "a solver for the windowed N/S burn");
  }
}

StationKeepingResult PlanStationKeeping(const StationKeepingOptions& options) {
  options.Validate();
  StationKeepingResult result;
  Simulation sim(options, result);
  // Planning epochs: N/S at k T_ns from the epoch, E/W at lead + k T_ew, so that every N/S
  // burn comes `lead` days before an E/W pair.
  struct Event {
    double time;
    bool east_west;
  };
  std::vector<Event> events;
  if (options.east_west) {
    for (double t = options.ns_lead_days; t < options.duration_days;
         t += options.ew_cycle_days) {
      events.push_back({t, true});
    }
  }
  for (double t = 0.0; t < options.duration_days; t += options.ns_cycle_days) {
    events.push_back({t, false});
  }
  std::stable_sort(events.begin(), events.end(),
                   [](const Event& a, const Event& b) { return a.time < b.time; });
  for (const Event& event : events) {
    if (event.time < sim.t()) continue;  // an earlier burn pair ran past this epoch
    sim.AdvanceTo(event.time);
    if (event.east_west) {
      result.ew_cycle_starts.push_back({sim.t(), sim.x()});
      PlanEastWest(options, sim);
    } else {
      PlanNorthSouth(options, sim, result);
    }
  }
  sim.AdvanceTo(options.duration_days);

  for (const Maneuver& m : result.maneuvers) {
    if (m.time_days >= options.duration_days) continue;
    (m.kind == "ns" ? result.ns_dv_m_s : result.ew_dv_m_s) += m.dv_m_s;
  }
  const double station = options.station_longitude_deg * kDegree;
  for (const PlanSample& s : result.samples) {
    const double dl =
        std::abs(std::remainder(s.elements.mean_longitude_rad - station, 2.0 * std::numbers::pi)) /
        kDegree;
    const double e = Eccentricity(s.elements);
    result.max_mean_longitude_excursion_deg = std::max(result.max_mean_longitude_excursion_deg, dl);
    result.max_longitude_excursion_deg =
        std::max(result.max_longitude_excursion_deg, dl + 2.0 * e / kDegree);
    result.max_inclination_deg =
        std::max(result.max_inclination_deg, Inclination(s.elements) / kDegree);
    result.max_eccentricity = std::max(result.max_eccentricity, e);
  }
  return result;
}

std::vector<GeoElements> ReplayMean(const GeoElements& x0, double jd0, double t0,
                                    const std::vector<double>& sample_days,
                                    const std::vector<TimedImpulse>& impulses,
                                    const GeoForceModel& model, double step_days) {
  std::vector<GeoElements> out;
  GeoElements x = x0;
  double t = t0;
  size_t next = 0;
  for (double sample : sample_days) {
    while (next < impulses.size() && impulses[next].time_days < sample) {
      x = PropagateMean(x, jd0 + t, impulses[next].time_days - t, model, step_days);
      t = impulses[next].time_days;
      x = ApplyImpulse(x, MeanRightAscension(x, jd0 + t), impulses[next].impulse);
      ++next;
    }
    x = PropagateMean(x, jd0 + t, sample - t, model, step_days);
    t = sample;
    out.push_back(x);
  }
  return out;
}

}  // namespace ocplab::problems::geo
