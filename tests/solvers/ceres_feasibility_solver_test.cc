#include "ocplab/solvers/ceres_feasibility_solver.h"

#include <catch2/catch.hpp>

#include "ocplab/core/error.h"
#include "ocplab/solve/solve.h"
#include "ocplab/solvers/registry.h"
#include "tests/solvers/hock_schittkowski_71.h"
#include "tests/solvers/small_nlps.h"
#include "tests/support/pipeline_solve.h"

namespace ocplab::solvers {
namespace {

using test::HockSchittkowski71;

constexpr const char* kFeasibilityMode = "ceres: feasibility mode (objective ignored)";

/// True when x lies within the NLP's variable bounds.
bool WithinBounds(const Nlp& nlp, const Eigen::VectorXd& x) {
  return (x.array() >= nlp.variable_lower().array()).all() &&
         (x.array() <= nlp.variable_upper().array()).all();
}

TEST_CASE("ceres_solver: finds a point of HS71's feasible set from its start") {
  // x0 = (1, 5, 5, 1) sits on the bounds with c1 = 25 on its bound and c2 = 52 > 40.
  const HockSchittkowski71 nlp;
  const SolverResult result = CeresFeasibilitySolver().Solve(nlp, SolverOptions{});
  REQUIRE(result.status == SolverStatus::kConverged);
  CHECK_THAT(result.message, Catch::StartsWith(kFeasibilityMode));
  CHECK(result.max_constraint_violation < 1e-8);
  CHECK(WithinBounds(nlp, result.x));
  CHECK(result.iterations > 0);
  CHECK(result.iterations < 50);
  CHECK(result.evaluations.objective == 0);  // the objective is ignored...
  CHECK(result.objective > HockSchittkowski71::kOptimalObjective + 0.1);  // ...and not minimal
  CHECK(result.times.setup > 0.0);
  CHECK(result.times.evaluation > 0.0);
}

TEST_CASE("ceres_solver: infeasible constraints give kInfeasible") {
  const test::Infeasible nlp;
  const SolverResult result = CeresFeasibilitySolver().Solve(nlp, SolverOptions{});
  CHECK(result.status == SolverStatus::kInfeasible);
  CHECK_THAT(result.message,
             Catch::StartsWith(kFeasibilityMode) && Catch::Contains("constraint violation"));
  CHECK(result.max_constraint_violation == Approx(1.0));  // P(x) = 1, c = 1 < 2
  CHECK(WithinBounds(nlp, result.x));
}

TEST_CASE("ceres_solver: equalities, duplicate entries and unconstrained variables") {
  const SolverResult square = CeresFeasibilitySolver().Solve(test::DuplicateEntries(), SolverOptions{});
  REQUIRE(square.status == SolverStatus::kConverged);
  CHECK(square.x[0] == Approx(1.0).margin(1e-9));

  // No constraint at all: nothing for Ceres to do, x0 projected onto the bounds is the answer.
  const SolverResult box = CeresFeasibilitySolver().Solve(test::Box(3), SolverOptions{});
  CHECK(box.status == SolverStatus::kConverged);
  CHECK(box.x == Eigen::VectorXd::Zero(3));
}

TEST_CASE("ceres_solver: iteration limit") {
  SolverOptions options;
  options.max_iterations = 1;
  const SolverResult result = CeresFeasibilitySolver().Solve(HockSchittkowski71(), options);
  CHECK(result.status == SolverStatus::kIterationLimit);
  CHECK(result.iterations == 1);
}

TEST_CASE("ceres_solver: failed evaluations and internal errors") {
  SolverResult result;
  REQUIRE_NOTHROW(result = CeresFeasibilitySolver().Solve(test::FailingConstraints(), SolverOptions{}));
  CHECK(result.status == SolverStatus::kEvaluationError);
  CHECK(result.x.size() == 4);
  CHECK_THROWS_AS(CeresFeasibilitySolver().Solve(test::BrokenJacobian(), SolverOptions{}), InternalError);
}

TEST_CASE("ceres_solver: capabilities and registry") {
  const SolverCapabilities can = CeresFeasibilitySolver().capabilities();
  CHECK_FALSE(can.minimises_objective);
  CHECK_FALSE(can.exact_hessian);
  CHECK(can.equality_constraints);
  CHECK(can.inequality_constraints);
  CHECK(can.sparse);
  CHECK(MakeSolver("ceres-feasibility")->name() == "ceres-feasibility");
}

TEST_CASE("ceres_solver: a feasible point of a transcribed optimal-control problem") {
  // bryson-denham, 20 Hermite-Simpson intervals: the state bound x <= 1/9 is active at the
  // solution and the linear guess violates the defects.
  const SolveResult outcome = test::SolveThroughPipeline("bryson-denham", 20,
                                                                     "ceres-feasibility");
  REQUIRE(outcome.solver_result().status == SolverStatus::kConverged);
  CHECK(outcome.solver_result().max_constraint_violation < 1e-8);
  CHECK(WithinBounds(outcome.nlp(), outcome.solver_result().x));
  CHECK(outcome.solver_result().objective > 4.1);  // the optimum is 4: feasible, not optimal
}

}  // namespace
}  // namespace ocplab::solvers
