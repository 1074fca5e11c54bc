// Ceres' augmented-Lagrangian mode on least-squares objectives: a small NLP with an equality
// and an active inequality (known optimum and multipliers), lq-scalar and bryson-denham
// through the pipeline, and the refusal of an objective without residual form.
#include "ocplab/solvers/ceres_least_squares_solver.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "ocplab/solvers/registry.h"
#include "tests/support/pipeline_solve.h"

namespace ocplab::solvers {
namespace {

// min 1/2 ((x0 - 2)^2 + (x1 - 2)^2)  s.t.  x0 + x1 = 2,  x0 - x1 >= 1,  -10 <= x <= 10.
// On the line x = (1 + t, 1 - t) the objective is t^2 + 1, so the inequality is active at
// t = 1/2: x* = (1.5, 0.5), f* = 1.25.  Stationarity (-0.5, -1.5) + l0 (1, 1) + l1 (1, -1) = 0
// gives l0 = 1, l1 = -0.5 (L = f + lambda^T c).
class ProjectionNlp final : public Nlp {
 public:
  ProjectionNlp() {
    variable_lower_ = Eigen::Vector2d::Constant(-10.0);
    variable_upper_ = Eigen::Vector2d::Constant(10.0);
    constraint_lower_ = Eigen::Vector2d(2.0, 1.0);
    constraint_upper_ = Eigen::Vector2d(2.0, std::numeric_limits<double>::infinity());
    initial_point_ = Eigen::Vector2d(0.0, 0.0);
    jacobian_pattern_ = {{0, 0, 1, 1}, {0, 1, 0, 1}};
    num_residuals_ = 2;
    residual_pattern_ = {{0, 1}, {0, 1}};
  }
  bool has_hessian() const override { return false; }

 protected:
  bool DoObjective(std::span<const double> x, NlpWorkspace&, double& f) const override {
    f = 0.5 * ((x[0] - 2.0) * (x[0] - 2.0) + (x[1] - 2.0) * (x[1] - 2.0));
    return true;
  }
  bool DoGradient(std::span<const double> x, NlpWorkspace&, std::span<double> g) const override {
    g[0] = x[0] - 2.0;
    g[1] = x[1] - 2.0;
    return true;
  }
  bool DoConstraints(std::span<const double> x, NlpWorkspace&, std::span<double> c) const override {
    c[0] = x[0] + x[1];
    c[1] = x[0] - x[1];
    return true;
  }
  bool DoJacobianValues(std::span<const double>, NlpWorkspace&,
                        std::span<double> values) const override {
    values[0] = 1.0;
    values[1] = 1.0;
    values[2] = 1.0;
    values[3] = -1.0;
    return true;
  }
  bool DoResiduals(std::span<const double> x, NlpWorkspace&, std::span<double> r) const override {
    r[0] = x[0] - 2.0;
    r[1] = x[1] - 2.0;
    return true;
  }
  bool DoResidualJacobianValues(std::span<const double>, NlpWorkspace&,
                                std::span<double> values) const override {
    values[0] = 1.0;
    values[1] = 1.0;
    return true;
  }
};

TEST_CASE("ceres_least_squares: equality and active inequality reach the known optimum") {
  const SolverResult result = CeresLeastSquaresSolver().Solve(ProjectionNlp(), SolverOptions{});
  CAPTURE(result.message);
  REQUIRE(result.status == SolverStatus::kConverged);
  CHECK(result.x[0] == Approx(1.5).margin(1e-8));
  CHECK(result.x[1] == Approx(0.5).margin(1e-8));
  CHECK(result.objective == Approx(1.25).epsilon(1e-8));
  CHECK(result.max_constraint_violation < 1e-8);
  CHECK(result.constraint_multipliers[0] == Approx(1.0).margin(1e-6));
  CHECK(result.constraint_multipliers[1] == Approx(-0.5).margin(1e-6));
  CHECK(result.evaluations.residuals > 0);
}

TEST_CASE("ceres_least_squares: lq-scalar within 1e-6 of tanh(1)/2") {
  // Hermite-Simpson, 20 intervals; measured relative error 6.6e-9 (Ipopt on the same NLP:
  // 1.2e-8, the discretisation's own error).
  const SolveResult outcome = test::SolveThroughPipeline("lq-scalar", 20, "ceres");
  CAPTURE(outcome.solver_result().message);
  REQUIRE(outcome.solver_result().status == SolverStatus::kConverged);
  const double reference = std::tanh(1.0) / 2.0;
  CHECK(std::abs(outcome.solver_result().objective - reference) / reference < 1e-6);
  CHECK(outcome.solver_result().max_constraint_violation < 1e-8);
  CHECK(outcome.objective_minimised());
}

TEST_CASE("ceres_least_squares: bryson-denham agrees with Ipopt on the same NLP") {
  // Hermite-Simpson, 20 intervals: the state bound x <= 1/9 is active on an arc, handled by
  // its multipliers; measured J = 4.0000305 for both (relative difference 9e-8).
  const SolveResult ceres = test::SolveThroughPipeline("bryson-denham", 20, "ceres");
  const SolveResult ipopt = test::SolveThroughPipeline("bryson-denham", 20, "ipopt");
  CAPTURE(ceres.solver_result().message);
  REQUIRE(ceres.solver_result().status == SolverStatus::kConverged);
  REQUIRE(IsSuccess(ipopt.solver_result().status));
  CHECK(std::abs(ceres.solver_result().objective - ipopt.solver_result().objective) <
        1e-6 * std::abs(ipopt.solver_result().objective));
  CHECK(ceres.solver_result().max_constraint_violation < 1e-8);
}

TEST_CASE("ceres_least_squares: an objective without residual form is refused, saying why") {
  // orbit-raising maximises r(tf): a terminal cost, not a sum of squares.
  const SolveResult outcome = test::SolveThroughPipeline("orbit-raising", 6, "ceres");
  CHECK(outcome.solver_result().status == SolverStatus::kInvalidProblem);
  CHECK(outcome.solver_result().message.find("ceres-least-squares cannot solve this problem: its "
                                             "objective is not stated as a sum of squares") !=
        std::string::npos);
  CHECK(outcome.solver_result().message.find("SolveOptions::feasibility_warm_start (--warm-start "
                                             "ceres)") != std::string::npos);
  // "ceres" is the old name of the same solver.
  CHECK(MakeSolver("ceres")->name() == "ceres-least-squares");
  const SolverCapabilities can = MakeSolver("ceres")->capabilities();
  CHECK(can.needs_residual_objective);
  CHECK(can.minimises_objective);
}

}  // namespace
}  // namespace ocplab::solvers
