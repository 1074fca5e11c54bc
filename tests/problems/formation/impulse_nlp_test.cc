// The impulse NLP (problems/formation/impulse_nlp.h): derivatives against finite
// differences, its least-squares form, and the framework's solvers through the registry
// against the analytic root (agreement to 1e-9 relative).
#include "ocplab/problems/formation/impulse_nlp.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "ocplab/core/error.h"
#include "ocplab/papers/formation_reproduction.h"
#include "ocplab/problems/formation/scenario_one.h"
#include "tests/support/derivative_checks.h"

namespace ocplab::problems::formation {
namespace {

TEST_CASE("impulse_nlp: derivatives match finite differences", "[formation]") {
  const ImpulseProblem problem = ScenarioOneProblem(SetUpScenarioOne(), 0.6, 0.4);
  const ImpulseNlp nlp(problem);
  auto work = nlp.MakeWorkspace();
  const std::vector<double> x = {0.3, -0.2, 0.1, -0.5, 0.4, 0.25};
  const std::vector<double> lambda = {0.7};
  const test::NlpDerivatives d = test::EvaluateWithFiniteDifferences(nlp, x, 1.3, lambda, *work);
  CHECK(test::RelativeError(d.gradient, d.fd_gradient) <= 1e-7);
  CHECK(test::RelativeError(d.jacobian, d.fd_jacobian) <= 1e-7);
  CHECK(test::RelativeError(d.hessian, d.fd_hessian) <= 1e-5);
  // At the analytic solution the constraint holds.
  const ImpulseSolution exact = SolveImpulseAnalytically(problem);
  std::vector<double> u(6);
  for (int i = 0; i < 3; ++i) {
    u[i] = exact.chief_dv_km_s[i] / nlp.scale_km_s();
    u[i + 3] = exact.deputy_dv_km_s[i] / nlp.scale_km_s();
  }
  std::vector<double> c(1);
  REQUIRE(nlp.Constraints(u, *work, c));
  CHECK(std::abs(c[0]) <= 1e-12);
}

TEST_CASE("impulse_nlp: the residual form is the objective, its Jacobian exact", "[formation]") {
  const ImpulseProblem problem = ScenarioOneProblem(SetUpScenarioOne(), 0.4, 0.6);
  const ImpulseNlp nlp(problem);
  auto work = nlp.MakeWorkspace();
  REQUIRE(nlp.num_residuals() == 6);
  const std::vector<double> u = {0.3, -0.2, 0.1, -0.5, 0.4, 0.25};
  std::vector<double> r(6), values(nlp.residual_pattern().nonzeros());
  double f = 0.0;
  REQUIRE(nlp.Objective(u, *work, f));
  REQUIRE(nlp.Residuals(u, *work, r));
  double half_squares = 0.0;
  for (double ri : r) half_squares += 0.5 * ri * ri;
  CHECK(half_squares == Approx(f).epsilon(1e-15));
  // r is linear in u: dr_j/du_j = r_j / u_j.
  REQUIRE(nlp.ResidualJacobianValues(u, *work, values));
  for (int k = 0; k < nlp.residual_pattern().nonzeros(); ++k) {
    const int j = nlp.residual_pattern().cols[k];
    CHECK(nlp.residual_pattern().rows[k] == j);
    CHECK(values[k] == Approx(r[j] / u[j]).epsilon(1e-15));
  }
}

double Disagreement(const std::string& method, const ImpulseProblem& problem) {
  const papers::ImpulseMethodResult result = papers::SolveImpulseWith(method, problem);
  INFO(method << ": " << result.status);
  CHECK(result.status == (method == "analytic" ? "solved" : "converged"));
  return papers::ImpulseRelativeDifference(result.solution, SolveImpulseAnalytically(problem));
}

TEST_CASE("impulse_nlp: Ipopt, SLSQP and Ceres agree with the analytic root to 1e-9", "[formation]") {
  const ScenarioOneSetup setup = SetUpScenarioOne();
  for (double alpha : {0.1, 0.4, 0.5, 0.6, 0.9}) {
    const ImpulseProblem problem = ScenarioOneProblem(setup, alpha, 1.0 - alpha);
    for (const std::string method : {"ipopt", "nlopt-slsqp", "ceres"}) {
      INFO("alpha " << alpha << " " << method);
      CHECK(Disagreement(method, problem) <= 1e-9);
    }
  }
}

TEST_CASE("impulse_nlp: deputy-only through the solvers", "[formation]") {
  const ImpulseProblem problem =
      ScenarioOneProblem(SetUpScenarioOne(), std::numeric_limits<double>::infinity(), 1.0);
  for (const std::string method : {"ipopt", "nlopt-slsqp", "ceres"}) {
    INFO(method);
    CHECK(Disagreement(method, problem) <= 1e-9);
  }
}

TEST_CASE("impulse_nlp: unknown method is InvalidInput", "[formation]") {
  const ImpulseProblem problem = ScenarioOneProblem(SetUpScenarioOne(), 0.5, 0.5);
  CHECK_THROWS_AS(papers::SolveImpulseWith("newton", problem), InvalidInput);
}

}  // namespace
}  // namespace ocplab::problems::formation
