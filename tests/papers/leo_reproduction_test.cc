// Tests of the LEO reproduction's case solver (papers/leo_reproduction.h): the same
// climb/coast cycle by three transcriptions gives the same fuel (within 0.5 %), every
// solution is verified by the solve's own verdict (which `ocplab solve` reports alike:
// tests/app/solve_command_test.cc), and a mesh that leaves the verification above the
// tolerance is refined until it meets it.
#include "ocplab/papers/leo_reproduction.h"

#include <cmath>
#include <string>

#include <catch2/catch.hpp>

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
