// Tests of the LEO reproduction's case solver (papers/leo_reproduction.h): the same
// climb/coast cycle by three transcriptions gives the same fuel (within 0.5 %), every
// solution is verified by the solve's own verdict, which `ocplab solve` reports alike, and a
// mesh that leaves the verification above the tolerance is refined until it meets it.
#include "ocplab/papers/leo_reproduction.h"

#include <cmath>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "tests/support/cli_run.h"

namespace ocplab::papers {
namespace {

// Half a day at 450 km, solar max: about 8 revolutions, so that the three solves are quick.
const LeoCase kShortCycle{450.0, "max", 0.52, "cycle"};

TEST_CASE("leo reproduction: lgr, lgl and hermite-simpson agree on the fuel of a cycle", "[long]") {
  const LeoReproductionOptions options;
  const LeoCaseResult lgr = SolveLeoCase(kShortCycle, "leo-altitude", options.method, options);
  const LeoCaseResult lgl = SolveLeoCase(kShortCycle, "leo-altitude", {"lgl", 8, 1.0, "climb-coast"}, options);
  const LeoCaseResult hs =
      SolveLeoCase(kShortCycle, "leo-altitude", {"hermite-simpson", 0, 10.0, "circular"}, options);
  for (const LeoCaseResult* r : {&lgr, &lgl, &hs}) {
    INFO(r->transcription << " radius error " << r->verification.radius_relative_error);
    CHECK(r->status == "converged");
    CHECK(r->verification.radius_relative_error < options.verification_tolerance);
    // The cycle uses less fuel than holding T = Drag at the reference altitude.
    CHECK(r->Value("ratio_to_t_equals_drag") < 1.0);
  }
  const double fuel = lgr.Value("fuel_3y_kg");
  CHECK(std::abs(lgl.Value("fuel_3y_kg") / fuel - 1.0) < 0.005);
  CHECK(std::abs(hs.Value("fuel_3y_kg") / fuel - 1.0) < 0.005);
}

TEST_CASE("leo reproduction: the case's radius error is the one `ocplab solve` reports") {
  // The reproduction reads the solve's verification (radius, state 0) and verdict instead of
  // re-propagating on its own: the command line's solve of the same case, with the same Ipopt
  // options, gives the same.
  const LeoReproductionOptions options;
  const LeoCaseResult lgr = SolveLeoCase(kShortCycle, "leo-altitude", options.method, options);
  REQUIRE(lgr.verification.verified);
  std::vector<std::string> arguments = {"solve", "leo-altitude", "--transcription", "lgr",
                                        "--nodes", "6", "--segments",
                                        std::to_string(lgr.segments), "--set",
                                        "period_days=0.52", "--json"};
  for (const auto& option : options.solver_options) {
    arguments.insert(arguments.end(), {"--solver-option", option.ToString()});
  }
  const test::CliRun run = test::Cli(arguments);
  INFO(run.out << run.err);
  REQUIRE(run.code == kExitSuccess);
  const auto json = nlohmann::json::parse(run.out);
  CHECK(json["verdict"]["verified"] == true);
  const auto& radius = json["verification"]["state_errors"][0];
  CHECK(radius["state"] == "r");
  CHECK(radius["error"].get<double>() ==
        Approx(lgr.verification.radius_relative_error).epsilon(1e-9));
  CHECK(radius["error"].get<double>() < kDefaultVerificationTolerance);  // measured 1.4e-7
  // The flight-path angle is judged in radians (its error scale), not against its 1e-5 size.
  CHECK(json["verification"]["state_errors"][2]["scale"] == 1.0);
}

TEST_CASE("leo reproduction: a mesh too coarse for the tolerance is refined until it holds") {
  LeoReproductionOptions options;
  const LeoMethod coarse{"lgr", 4, 1.0, "circular"};
  options.verification_tolerance = 0.5;  // accept the first solve as it is
  const LeoCaseResult first = SolveLeoCase(kShortCycle, "leo-altitude", coarse, options);
  REQUIRE(first.refinements == 0);
  options.verification_tolerance = 0.1 * first.verification.radius_relative_error;
  const LeoCaseResult refined = SolveLeoCase(kShortCycle, "leo-altitude", coarse, options);
  INFO("coarse " << first.verification.radius_relative_error << ", refined "
                 << refined.verification.radius_relative_error);
  CHECK(refined.refinements >= 1);
  CHECK(refined.segments > first.segments);
  CHECK(refined.verification.radius_relative_error <= options.verification_tolerance);
}

}  // namespace
}  // namespace ocplab::papers
