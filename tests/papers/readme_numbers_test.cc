// The numbers the README quotes, recomputed: a few per paper and the validation table, each
// compared at the precision the README prints it, so that the README and the code cannot
// drift apart silently.  The README is read from the source tree; its whitespace is
// collapsed, so a quoted sentence may wrap anywhere.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "ocplab/papers/leo_reproduction.h"
#include "ocplab/problems/formation/scenario_one.h"
#include "ocplab/problems/geo/station_keeping_planner.h"
#include "ocplab/solve/solve.h"
#include "ocplab/transcriptions/registry.h"
#include "tests/support/cli_run.h"
#include "tests/support/registered_problems.h"

namespace ocplab::test {
namespace {

/// README.md with every run of whitespace made one space.
const std::string& Readme() {
  static const std::string text = [] {
    std::ifstream in(std::string(OCPLAB_SOURCE_DIR) + "/README.md");
    std::stringstream raw;
    raw << in.rdbuf();
    return std::regex_replace(raw.str(), std::regex("\\s+"), " ");
  }();
  return text;
}

/// The first capture of `pattern` in the README; fails the test when it is not there.
std::string Quoted(const std::string& pattern) {
  std::smatch match;
  const bool found = std::regex_search(Readme(), match, std::regex(pattern));
  INFO("README pattern: " << pattern);
  REQUIRE(found);
  return match[1].str();
}

/// `ours` equals the README's `text` to the precision it is printed with: half a unit in
/// the last digit of the mantissa.
void CheckPrinted(double ours, const std::string& text) {
  std::string mantissa = text.substr(0, text.find_first_of("eE"));
  const size_t point = mantissa.find('.');
  const int decimals =
      point == std::string::npos ? 0 : static_cast<int>(mantissa.size() - point - 1);
  const double exponent = text.find_first_of("eE") == std::string::npos
                              ? 0.0
                              : std::stod(text.substr(text.find_first_of("eE") + 1));
  const double half_unit = 0.5 * std::pow(10.0, exponent - decimals);
  INFO("README " << text << ", computed " << ours);
  CHECK(std::abs(ours - std::stod(text)) <= half_unit * (1.0 + 1e-9));
}

TEST_CASE("README: the validation table is what `ocplab validate` measures") {
  // The table's problems: every reference problem but the launch and formation-impulse (the
  // README says why).
  const CliRun run = Cli({"validate", "--json", "--quiet", "--problems",
                          "bryson-denham,brachistochrone,lq-scalar,orbit-raising,goddard,"
                          "bryson-denham-3-phase,two-impulse-transfer"});
  const nlohmann::json rows = nlohmann::json::parse(run.out).at("validation");
  REQUIRE(rows.size() == 7);
  for (const auto& row : rows) {
    const std::string name = row["problem"];
    INFO(name);
    const std::string line = "\\| " + name + " \\| ([-0-9.]+) \\|";
    CheckPrinted(row["objective"].get<double>(), Quoted(line));
    CheckPrinted(
        row["verification"]["max_relative_state_error"].get<double>(),
        Quoted("\\| " + name + " \\| [-0-9.]+ \\| [-0-9.]+ \\| [-0-9.e]+ \\| ([0-9.e-]+) \\|"));
    const std::string verdict =
        Quoted("\\| " + name + " \\| [-0-9.]+ \\| [-0-9.]+ \\| [-0-9.e]+ \\| [0-9.e-]+ \\| (\\w+)");
    CHECK(verdict == (row["verdict"]["verified"].get<bool>() ? "verified" : "unverified"));
  }
}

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
