// The least-squares form of collocation objectives (core/nlp.h): 1/2 |r|^2 is the objective,
// dr/dx agrees with finite differences, and the form is offered only where it exists.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <string>

#include "ocplab/problems/validation/validation_problems.h"
#include "ocplab/transcriptions/registry.h"

namespace ocplab::transcriptions {
namespace {

std::unique_ptr<Problem> Make(const std::string& name) {
  return problems::validation::ValidationProblems().Find(name).MakePhase();
}

TEST_CASE("residual_form: 1/2 |r|^2 equals f, and dr/dx matches central differences") {
  for (const std::string problem_name : {"lq-scalar", "bryson-denham"}) {
    for (const std::string method : {"trapezoidal", "hermite-simpson", "lgl", "lgr"}) {
      CAPTURE(problem_name, method);
      const auto problem = Make(problem_name);
      const auto& transcription = FindTranscription(method);
      const auto nlp = transcription.Transcribe(*problem, transcription.UniformMesh(5));
      REQUIRE(nlp->num_residuals() > 0);
      auto work = nlp->MakeWorkspace();
      Eigen::VectorXd x = nlp->initial_point();
      for (int c = 0; c < x.size(); ++c) x[c] += 0.1 * std::sin(2.0 + c);
      Eigen::VectorXd r(nlp->num_residuals());
      double f = 0.0;
      REQUIRE(nlp->Residuals(AsSpan(x), *work, AsSpan(r)));
      REQUIRE(nlp->Objective(AsSpan(x), *work, f));
      CHECK(0.5 * r.squaredNorm() == Approx(f).epsilon(1e-13));
      const SparsityPattern& pattern = nlp->residual_pattern();
      Eigen::VectorXd values(pattern.nonzeros());
      REQUIRE(nlp->ResidualJacobianValues(AsSpan(x), *work, AsSpan(values)));
      Eigen::MatrixXd analytic = Eigen::MatrixXd::Zero(r.size(), x.size());
      for (int k = 0; k < pattern.nonzeros(); ++k) {
        analytic(pattern.rows[k], pattern.cols[k]) += values[k];
      }
      Eigen::MatrixXd numeric(r.size(), x.size());
      const double h = 1e-6;
      Eigen::VectorXd plus(r.size()), minus(r.size());
      for (int c = 0; c < x.size(); ++c) {
        Eigen::VectorXd xp = x, xm = x;
        xp[c] += h;
        xm[c] -= h;
        REQUIRE(nlp->Residuals(AsSpan(xp), *work, AsSpan(plus)));
        REQUIRE(nlp->Residuals(AsSpan(xm), *work, AsSpan(minus)));
        numeric.col(c) = (plus - minus) / (2.0 * h);
      }
      CHECK((analytic - numeric).cwiseAbs().maxCoeff() < 1e-8);
    }
  }
}

TEST_CASE("residual_form: not offered without residuals, with free times or by shooting") {
  // orbit-raising has a terminal cost, brachistochrone a free final time and no residuals;
  // multiple shooting integrates the cost inside its stepper.
  for (const std::string name : {"orbit-raising", "brachistochrone"}) {
    const auto problem = Make(name);
    const auto nlp = FindTranscription("hermite-simpson").Transcribe(*problem, Mesh::Uniform(4));
    CHECK(nlp->num_residuals() == 0);
  }
  const auto lq = Make("lq-scalar");
  CHECK(FindTranscription("multiple-shooting").Transcribe(*lq, Mesh::Uniform(4))->num_residuals() ==
        0);
}

}  // namespace
}  // namespace ocplab::transcriptions
