// The numbers the README quotes, recomputed: a few per paper, each compared at the precision
// the README prints it, so that the README and the code cannot drift apart silently (the
// validation table, which `ocplab validate` measures: tests/app/validate_command_test.cc).
#include <catch2/catch.hpp>
#include <string>

#include "ocplab/papers/leo_reproduction.h"
#include "ocplab/problems/formation/scenario_one.h"
#include "ocplab/problems/geo/station_keeping_planner.h"
#include "ocplab/solve/solve.h"
#include "ocplab/transcriptions/registry.h"
#include "tests/support/readme.h"
#include "tests/support/registered_problems.h"

namespace ocplab::test {
namespace {

TEST_CASE("README: the LEO cycle of 1.03 days by LGR and the T = Drag fuel") {
  const papers::LeoReproductionOptions options;
  const papers::LeoCaseResult lgr =
      papers::SolveLeoCase({450.0, "max", 1.03, "cycle"}, "leo-altitude", options.method, options);
  REQUIRE(lgr.verification.verified);
  CheckPrinted(lgr.Value("fuel_3y_kg"),
               Quoted("1\\.03-day cycle by LGR, LGL and Hermite-Simpson gives ([0-9.]+),"));
  CheckPrinted(lgr.Value("fuel_t_equals_drag_3y_kg"), Quoted("against our ([0-9.]+) kg at 450 km"));
}

TEST_CASE("README: the formation paper's ydot0 under both readings of n") {
  CheckPrinted(1e3 * problems::formation::SetUpScenarioOne().along_track_rate_km_s,
               Quoted("ydot0: (-[0-9.]+) m/s with n = sqrt\\(mu/a\\^3\\)"));
  problems::formation::ScenarioOneOptions chief;
  chief.rate = problems::formation::NominalRate::kChiefAngularRate;
  CheckPrinted(1e3 * problems::formation::SetUpScenarioOne(chief).along_track_rate_km_s,
               Quoted("follows \\((-[0-9.]+)\\) with the chief's angular rate"));
}

TEST_CASE("README: the GEO node rule's N/S cost over the year") {
  const problems::geo::StationKeepingResult year =
      problems::geo::PlanStationKeeping(problems::geo::StationKeepingOptions{});
  CheckPrinted(year.ns_dv_m_s, Quoted("\\| node rule \\| ([0-9.]+) \\(paper 52\\.71"));
}

TEST_CASE("README: the minimum-time attitude recovery, verified", "[long]") {
  SolveOptions options;
  options.intervals = 100;
  options.refinement = MeshRefinementOptions{};
  options.refinement->tolerance = 1e-7;
  const SolveResult recovery = Solve(MakeRegisteredProblem("thruster-attitude-recovery"), options);
  REQUIRE(recovery.verdict().verified);
  CheckPrinted(recovery.trajectory().tf, Quoted("thrusters in \\[0, 1 N\\]\\): tf = ([0-9.]+) s"));
}

}  // namespace
}  // namespace ocplab::test
