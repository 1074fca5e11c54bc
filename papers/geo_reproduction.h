// `ocplab reproduce geo-station-keeping`: Kim, Kim, Park, Lee, Park, Choi (2006), "Station
// keeping of the COMS satellite by analytic methods", JASS 23(4), one year of E/W and N/S
// station keeping from Table 1 at 128.2 E and 116.0 E (problems/geo/station_keeping_planner.h),
// with the paper's node rule and the MCT, TBCT and MFT targeting strategies (MFT solved as a
// multi-phase optimal-control problem, problems/geo/ns_targeting_multiphase.h, and checked
// cycle by cycle against the two-variable NLP), the windowed variant mft-window (burn time
// free in half a day, direction from the right ascension, two parts), each planned year checked by
// Cowell propagation
// (problems/geo/cowell_propagation.h) cycle by cycle, and the yearly N/S cost over the
// 18.6-year lunar cycle from the same mean-element model.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ocplab/papers/paper_registry.h"
#include "ocplab/problems/geo/mft_target_nlp.h"
#include "ocplab/problems/geo/station_keeping_planner.h"

namespace ocplab::papers {

/// The MFT solver of the planner: `solver` (a solver-registry name) on the MFT NLP; nullopt
/// when the solve does not converge. Throws InvalidInput for an unknown solver name.
problems::geo::MftSolver MakeMftSolver(const std::string& solver);

/// Per-cycle agreement of the MFT solved as the multi-phase problem with the two-variable NLP.
struct MftAgreement {
  int problems = 0;             ///< MFT problems solved both ways.
  double max_difference = 0.0;  ///< max |i_t(multi-phase) - i_t(NLP)| / R.
  int failures = 0;             ///< Multi-phase solves that failed.
};

/// The MFT solver of the planner through the multi-phase problem (MftMultiPhase, trapezoidal
/// on the drift samples' mesh, Ipopt at tolerance 1e-10); with `agreement`, every problem is
/// also solved as the two-variable NLP (MakeMftSolver("ipopt")) and the difference recorded.
problems::geo::MftSolver MakeMultiPhaseMftSolver(std::shared_ptr<MftAgreement> agreement = {});

/// The planner's mft-window solver: NsBurnWindow by the trapezoidal method (8 intervals in
/// the wait, 4 between the parts, 112 after), Ipopt; nullopt when the solve fails.
problems::geo::NsBurnSolver MakeNsBurnSolver();

/// Model-versus-numerical difference of one planned year, E/W cycle by cycle.
struct GeoModelCheck {
  std::vector<double> cycle_start_days;
  std::vector<double> max_longitude_difference_deg;  ///< per cycle
  std::vector<double> max_latitude_difference_deg;   ///< per cycle
  double max_longitude_deg = 0.0;  ///< over the year
  double max_latitude_deg = 0.0;
};

/// Re-propagates every E/W cycle of `result` from its mean state with the Cowell model and
/// the planned burns, sampled every sample_hours, and compares the geographic longitude
/// (L + 2 e sin(lambda - varpi)) and latitude of the mean orbit with the numerical ones.
GeoModelCheck CheckAgainstCowell(const problems::geo::StationKeepingResult& result,
                                 const problems::geo::StationKeepingOptions& options,
                                 double sample_hours = 1.0);

/// The registry entry.
bench::PaperReproduction ReproduceGeoStationKeeping(const bench::PaperRunOptions& options);

}  // namespace ocplab::papers
