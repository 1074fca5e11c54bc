#include "ocplab/problems/geo/mft_target_nlp.h"

#include <catch2/catch.hpp>
#include <vector>

#include "ocplab/core/error.h"
#include "tests/support/derivative_checks.h"

namespace ocplab::problems::geo {
namespace {

// A straight 14-day drift of 0.6 R towards +y from i0 = (0, 0.9 R), R = 0.04 deg.
MftTargetNlp StraightDrift(double radius, Eigen::Vector2d i0) {
  std::vector<Eigen::Vector2d> drift;
  for (int j = 1; j <= 14; ++j) drift.emplace_back(0.0, 0.6 * radius * j / 14.0);
  return MftTargetNlp(i0, drift, Eigen::Vector2d::Zero(), radius);
}

TEST_CASE("MFT NLP derivatives against finite differences") {
  const double radius = 6.98e-4;
  const MftTargetNlp nlp = StraightDrift(radius, {0.2 * radius, 0.9 * radius});
  auto work = nlp.MakeWorkspace();
  const std::vector<double> x = {0.3, -0.4};
  std::vector<double> lambda(nlp.num_constraints());
  for (size_t j = 0; j < lambda.size(); ++j) lambda[j] = 0.1 * (j + 1);
  const test::NlpDerivatives d = test::EvaluateWithFiniteDifferences(nlp, x, 0.7, lambda, *work);
  CHECK(test::RelativeError(d.gradient, d.fd_gradient) < 1e-7);
  CHECK(test::RelativeError(d.jacobian, d.fd_jacobian) < 1e-7);
  CHECK(test::RelativeError(d.hessian, d.fd_hessian) < 1e-5);
}

TEST_CASE("MFT NLP: scaled targets and analytic optimum") {
  const double radius = 6.98e-4;
  const MftTargetNlp nlp = StraightDrift(radius, {0.0, 0.9 * radius});
  // Start: the track-back chord target -D/2 = (0, -0.3 R).
  CHECK(nlp.Target(nlp.initial_point()).y() == Approx(-0.3 * radius).epsilon(1e-12));
  // The drift ends at y + 0.6 <= 1, so the nearest admissible target to (0, 0.9) on the
  // y-axis is (0, 0.4): objective (0.5)^2, the last constraint active.
  auto work = nlp.MakeWorkspace();
  const std::vector<double> optimum = {0.0, 0.4};
  double f = 0.0;
  REQUIRE(nlp.Objective(optimum, *work, f));
  CHECK(f == Approx(0.25).epsilon(1e-12));
  std::vector<double> c(nlp.num_constraints());
  REQUIRE(nlp.Constraints(optimum, *work, c));
  CHECK(c.back() == Approx(1.0).epsilon(1e-12));
  CHECK_THROWS_AS(MftTargetNlp({0.0, 0.0}, {}, {0.0, 0.0}, radius), InvalidInput);
  CHECK_THROWS_AS(MftTargetNlp({0.0, 0.0}, {{0.0, 1e-4}}, {0.0, 0.0}, -1.0), InvalidInput);
}

}  // namespace
}  // namespace ocplab::problems::geo
