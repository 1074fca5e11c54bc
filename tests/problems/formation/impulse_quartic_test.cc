// The quartic of the energy condition (problems/formation/impulse_quartic.h): the derived
// polynomial has the root of the bracketed scalar equation, the one printed as eq. (16) of
// Mok et al. (2010) does not.
#include "ocplab/problems/formation/impulse_quartic.h"

#include <catch2/catch.hpp>

#include <cmath>

#include "ocplab/problems/astro/orbital_elements.h"
#include "ocplab/problems/formation/scenario_one.h"

namespace ocplab::problems::formation {
namespace {

double MismatchOf(const ImpulseProblem& problem, double lambda) {
  const ImpulsedStates after = ApplyImpulses(problem, ImpulsesOfMultiplier(problem, lambda));
  const double chief = problems::astro::SpecificOrbitalEnergy(after.chief);
  return std::abs(problems::astro::SpecificOrbitalEnergy(after.deputy) - chief) / std::abs(chief);
}

TEST_CASE("impulse_quartic: derived quartic has the bracketed root, eq. (16) does not", "[formation]") {
  const ScenarioOneSetup setup = SetUpScenarioOne();
  for (double alpha : {0.1, 0.4, 0.5, 0.6, 0.9}) {
    const ImpulseProblem problem = ScenarioOneProblem(setup, alpha, 1.0 - alpha);
    const double lambda = SolveImpulseAnalytically(problem).lambda;
    const double lower = -2.0 * problem.beta, upper = 2.0 * problem.alpha;

    const auto derived = QuarticRootsIn(DerivedQuartic(problem), lower, upper);
    REQUIRE(derived.size() == 1);
    CHECK(std::abs(derived[0] - lambda) <= 1e-9 * std::abs(lambda));
    CHECK(MismatchOf(problem, derived[0]) <= 1e-12);

    const auto printed = QuarticRootsIn(PrintedQuartic(problem), lower, upper);
    REQUIRE(printed.size() == 1);
    CHECK(std::abs(printed[0] - lambda) >= 1e-6 * std::abs(lambda));
    CHECK(MismatchOf(problem, printed[0]) >= 1e-11);
  }
}

TEST_CASE("impulse_quartic: E is 16 alpha^2 beta^2 deps and the quartic is g times the poles", "[formation]") {
  const ImpulseProblem problem = ScenarioOneProblem(SetUpScenarioOne(), 0.6, 0.4);
  const Quartic q = DerivedQuartic(problem);
  const double a = problem.alpha, b = problem.beta;
  CHECK(q[4] == Approx(16.0 * a * a * b * b * problem.EnergyGap()).epsilon(1e-9));
  for (double lambda : {-0.5, -0.1, 0.3, 1.0}) {
    const double poles = (lambda + 2 * b) * (lambda + 2 * b) * (lambda - 2 * a) * (lambda - 2 * a);
    CHECK(EvaluateQuartic(q, lambda) == Approx(poles * EnergyCondition(problem, lambda)).epsilon(1e-9));
  }
}

}  // namespace
}  // namespace ocplab::problems::formation
