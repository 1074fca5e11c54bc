#include "ocplab/papers/geo_reproduction.h"

#include <catch2/catch.hpp>
#include <memory>
#include <numbers>

#include "ocplab/core/error.h"

namespace ocplab::papers {
namespace {

namespace geo = problems::geo;

TEST_CASE("A free-drift month: mean-element model against Cowell propagation") {
  // Same force content in both models: eq. 5 in the mean model, J22 and the degree-3 tesseral
  // terms in the numerical one (they agree to 2 %, cowell_propagation_test), Sun, Moon, SRP;
  // and the J22-only field in both. The mean model drops the short-period terms
  // (longitude about 0.002 deg) and the luni-solar terms on e, and the initial osculating
  // state carries only the semi-diurnal a term: the residual is a bounded half-monthly
  // oscillation of about 0.013 deg in longitude (the same after 14 and 28 days of free drift
  // from Table 1, 0.35 deg east), 0.002 deg in latitude.
  const auto check_over = [](double days, geo::TesseralModel tesseral) {
    geo::StationKeepingOptions options;
    options.duration_days = days;
    options.model.tesseral = tesseral;
    geo::StationKeepingResult free;
    free.ew_cycle_starts.push_back({0.0, options.initial});
    return CheckAgainstCowell(free, options, 2.0);
  };
  for (geo::TesseralModel tesseral : {geo::TesseralModel::kPaperSeries, geo::TesseralModel::kJ22}) {
    const GeoModelCheck half = check_over(14.0, tesseral);
    const GeoModelCheck month = check_over(28.0, tesseral);
    INFO(geo::ToString(tesseral) << ": longitude " << month.max_longitude_deg << " (14 days "
                                 << half.max_longitude_deg << ") latitude "
                                 << month.max_latitude_deg);
    CHECK(month.max_latitude_deg < 0.002);
    if (tesseral == geo::TesseralModel::kJ22) {
      CHECK(month.max_longitude_deg < 0.015);
      CHECK(month.max_longitude_deg < 1.2 * half.max_longitude_deg);
    } else {
      // Eq. 5's rounded coefficients differ from EGM-96's J22 + degree 3 by up to 1.5e-7
      // rad/day^2 at 128.2 E (cowell_propagation_test): a quadratic divergence of at most
      // (1/2) 1.5e-7 (28 d)^2 = 0.0034 deg over the month (measured 0.0131 -> 0.0162 deg).
      const double divergence_deg = 0.5 * 1.5e-7 * 28.0 * 28.0 * 180.0 / std::numbers::pi;
      CHECK(month.max_longitude_deg < half.max_longitude_deg + divergence_deg);
      CHECK(half.max_longitude_deg < 0.015);
    }
  }
}

TEST_CASE("Every N/S strategy keeps the box over the year and MFT uses the least N/S dV") {
  double mft_dv = 0.0, least_other = 1e9;
  for (geo::NsStrategy strategy : geo::AllNsStrategies()) {
    geo::StationKeepingOptions options;
    options.ns_strategy = strategy;
    options.mft_solver = MakeMftSolver("ipopt");
    options.ns_burn_solver = MakeNsBurnSolver();
    const geo::StationKeepingResult r = geo::PlanStationKeeping(options);
    INFO(geo::ToString(strategy));
    // Box +-0.05 deg (Table 1); latitude within the 0.04 deg margin circle up to the
    // predicted drift's residual, longitude with the daily eccentricity libration included.
    CHECK(r.max_inclination_deg < 0.0415);
    CHECK(r.max_longitude_excursion_deg < 0.05);
    CHECK(r.max_eccentricity < 2.5e-4);
    CHECK(r.mft_failures == 0);
    // The paper's 52.71 m/s (node rule) and the 2005 study's 51.5-52.6 m/s, within 3 %.
    CHECK(r.ns_dv_m_s == Approx(52.7).epsilon(0.03));
    if (strategy == geo::NsStrategy::kMftWindow) {
      // Each burn planned at its epoch (time free within half a day, direction from the right
      // ascension, two parts) with the circle from the burn to the next cycle's latest burn:
      // measured 51.513 m/s with max i 0.0400 deg, where MFT leaves the waits before its
      // burns unconstrained (51.433 m/s, max i 0.0410).
      CHECK(r.max_inclination_deg < 0.04 + 1e-5);
      int parts = 0;
      for (const geo::Maneuver& m : r.maneuvers) parts += m.kind == "ns";
      CHECK(parts % 2 == 0);  // every burn in two parts
    }
    if (strategy == geo::NsStrategy::kMft) {
      mft_dv = r.ns_dv_m_s;
    } else {
      least_other = std::min(least_other, r.ns_dv_m_s);
    }
  }
  CHECK(mft_dv < least_other);
}

TEST_CASE("MFT as a multi-phase problem equals the two-variable NLP in every cycle") {
  // Each MFT problem of the year at 128.2 E solved as MftMultiPhase (trapezoidal on the drift
  // samples) and as MftTargetNlp, both by Ipopt at 1e-10: the targets agree to 1e-8 of R
  // (measured 2.1e-11 over the 54 problems).
  const auto agreement = std::make_shared<MftAgreement>();
  geo::StationKeepingOptions options;
  options.ns_strategy = geo::NsStrategy::kMft;
  options.mft_solver = MakeMultiPhaseMftSolver(agreement);
  const geo::StationKeepingResult multiphase = geo::PlanStationKeeping(options);
  CHECK(agreement->problems >= 50);
  CHECK(agreement->failures == 0);
  CHECK(agreement->max_difference < 1e-8);
  // The 2005 study's MFT: 51.5428 m/s (JASS 22(4)); ours 51.433 (-0.21 %).
  CHECK(multiphase.ns_dv_m_s == Approx(51.5428).epsilon(0.005));
}

TEST_CASE("Unknown MFT solver and strategy names are rejected") {
  CHECK_THROWS_AS(MakeMftSolver("simplex"), InvalidInput);
  CHECK_THROWS_AS(geo::NsStrategyFromString("chord"), InvalidInput);
  geo::StationKeepingOptions options;
  options.ns_strategy = geo::NsStrategy::kMft;
  CHECK_THROWS_AS(geo::PlanStationKeeping(options), InvalidInput);  // no MFT solver
  options.ns_strategy = geo::NsStrategy::kMftWindow;
  CHECK_THROWS_AS(geo::PlanStationKeeping(options), InvalidInput);  // no burn solver
}

}  // namespace
}  // namespace ocplab::papers
