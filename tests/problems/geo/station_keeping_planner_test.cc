#include "ocplab/problems/geo/station_keeping_planner.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "ocplab/core/angles.h"
#include "ocplab/core/error.h"

namespace ocplab::problems::geo {
namespace {

TEST_CASE("Table 1 initial state") {
  const GeoElements x = Table1Elements(128.2);
  CHECK(Eccentricity(x) == Approx(0.0001142).epsilon(1e-12));
  CHECK(Inclination(x) / kDegree == Approx(0.037512).epsilon(1e-9));
  CHECK(std::atan2(x.w_s, x.w_c) / kDegree == Approx(118.423).epsilon(1e-9));
  CHECK(x.mean_longitude_rad / kDegree == Approx(128.2).epsilon(1e-12));
  // 2008-12-01 00:00 UTC.
  CHECK(Table1JulianDate() == Approx(2454801.5).margin(1e-9));
}

TEST_CASE("E/W control at 116.0 E costs more than at 128.2 E (paper, sec. 3.1)") {
  StationKeepingOptions east, west;
  east.ns_strategy = west.ns_strategy = NsStrategy::kTbct;
  west.station_longitude_deg = 116.0;
  west.initial = Table1Elements(116.0);
  const StationKeepingResult e = PlanStationKeeping(east);
  const StationKeepingResult w = PlanStationKeeping(west);
  CHECK(w.ew_dv_m_s > e.ew_dv_m_s);
  // The tesseral part alone is (n/2) |da/dt| x 365 days: 1.92 m/s at 144 m/day, 2.07 m/s at
  // 155 m/day (eq. 6); the eccentricity control adds the first pair's jump of e from Table 1
  // to the sun-pointing circle (0.48 m/s on day 2) and the small steady corrections.
  CHECK(e.ew_dv_m_s > 1.92);
  CHECK(e.ew_dv_m_s < 1.92 + 0.5);
  CHECK(w.ew_dv_m_s > 2.07);
  CHECK(w.ew_dv_m_s < 2.07 + 0.5);
  // N/S does not depend on the longitude (eq. 3 decouples it; the paper's 52.71 at both).
  CHECK(w.ns_dv_m_s == Approx(e.ns_dv_m_s).epsilon(1e-3));
  // N/S burns come two days before E/W pairs, every 14 days: 27 in [0, 365).
  int ns = 0;
  for (const Maneuver& m : e.maneuvers) ns += m.kind == "ns";
  CHECK(ns == 27);
}

TEST_CASE("The eccentricity part of the E/W pairs does not depend on the longitude") {
  // Why no SRP area-to-mass ratio explains the paper's 0.36 m/s between the longitudes: per
  // pair, the drift part S = dV1 + dV2 follows the tesseral acceleration and the eccentricity
  // part E = dV1 - dV2 follows the Sun. With A/m = 0.0237 m^2/kg (r_n = 3.7e-4, what the
  // paper's 3.50 m/s at 128.2 E needs if S and E were burnt separately) the yearly sum of |E|
  // is the same at both longitudes and the sums of |S| differ by eq. 6's (n/2) (155.3 - 143.5)
  // m/day x 365 d = 0.157 m/s, not 0.36.
  double drift[2] = {0.0, 0.0}, eccentricity[2] = {0.0, 0.0};
  const double longitudes[2] = {128.2, 116.0};
  for (int k = 0; k < 2; ++k) {
    StationKeepingOptions o;
    o.station_longitude_deg = longitudes[k];
    o.initial = Table1Elements(longitudes[k]);
    o.model.area_to_mass_m2_kg = 0.0237;
    const StationKeepingResult r = PlanStationKeeping(o);
    for (size_t j = 0; j + 1 < r.maneuvers.size(); ++j) {
      if (r.maneuvers[j].kind != "ew-1" || r.maneuvers[j].time_days >= o.duration_days) continue;
      const double v1 = r.maneuvers[j].impulse.along_track_km_s * 1e3;
      const double v2 = r.maneuvers[j + 1].impulse.along_track_km_s * 1e3;
      drift[k] += std::abs(v1 + v2);
      eccentricity[k] += std::abs(v1 - v2);
    }
  }
  CHECK(eccentricity[1] == Approx(eccentricity[0]).epsilon(0.01));
  CHECK(eccentricity[0] > 1.5);
  CHECK(drift[1] - drift[0] == Approx(0.157).margin(0.03));
}

TEST_CASE("Planner input checks") {
  StationKeepingOptions options;
  options.station_longitude_deg = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(PlanStationKeeping(options), InvalidInput);
  options = StationKeepingOptions();
  options.ns_lead_days = 7.0;
  CHECK_THROWS_AS(PlanStationKeeping(options), InvalidInput);
  options = StationKeepingOptions();
  options.latitude_margin_deg = 0.06;
  CHECK_THROWS_AS(PlanStationKeeping(options), InvalidInput);
  CHECK(NsStrategyFromString("tbct") == NsStrategy::kTbct);
}

}  // namespace
}  // namespace ocplab::problems::geo
