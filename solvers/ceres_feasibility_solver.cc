#include "ocplab/solvers/ceres_feasibility_solver.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ocplab/core/error.h"
#include "ocplab/core/seconds_since.h"
#include "ocplab/solvers/bound_distance.h"
#include "ocplab/solvers/ceres_evaluation_callback.h"
#include "ocplab/solvers/ceres_linear_solver.h"
#include "ocplab/solvers/ceres_row_blocks.h"

namespace ocplab::solvers {
namespace {

using Clock = std::chrono::steady_clock;

constexpr const char* kFeasibilityMode = "ceres: feasibility mode (objective ignored)";

/// The callbacks of one solve.  As an evaluation callback: c(x) and its Jacobian values at the
/// point Ceres is about to evaluate, computed once for all residual blocks (Ceres copies its
/// state into the parameter blocks, `x`, first) and cached by point; a failed evaluation makes
/// the residual blocks fail, so that Ceres shortens its step.  As an iteration callback: stops
/// Ceres successfully once P(x) is feasible to `tolerance` (checked when sqrt(2 cost) >= max |r| is
/// within it), and aborts it once an evaluation has thrown; RethrowFailure() rethrows after Ceres
/// returns.
class FeasibilityCallbacks final : public GuardedEvaluationCallback,
                                   public ceres::IterationCallback {
 public:
  FeasibilityCallbacks(NlpEvaluator& evaluator, const std::vector<double>& x, double tolerance,
                       Clock::time_point start)
      : GuardedEvaluationCallback(evaluator, start),
        x_(x),
        tolerance_(tolerance),
        c_(evaluator.nlp().num_constraints()),
        jacobian_(evaluator.nlp().jacobian_pattern().nonzeros()),
        projected_(x.size()) {}

  /// Evaluates c and, if asked, its Jacobian at x unless cached there; true when both could be.
  bool Evaluate(bool with_jacobian) {
    if (point_ != x_) {
      point_ = x_;
      has_c_ = has_jacobian_ = false;
    }
    if (!has_c_) {
      c_valid_ = evaluator_.Constraints(point_, c_);
      has_c_ = true;
      jacobian_valid_ = false;
    }
    if (with_jacobian && c_valid_ && !has_jacobian_) {
      jacobian_valid_ = evaluator_.JacobianValues(point_, jacobian_);
      has_jacobian_ = true;
    }
    return c_valid_ && (!with_jacobian || jacobian_valid_);
  }

  void PrepareForEvaluation(bool evaluate_jacobians, bool) override {
    Guard([&] { return failed() || Evaluate(evaluate_jacobians); });
    if (failed()) c_valid_ = jacobian_valid_ = false;
  }

  ceres::CallbackReturnType operator()(const ceres::IterationSummary& iteration) override {
    if (!failed() && std::sqrt(2.0 * iteration.cost) <= tolerance_) {
      bool feasible = false;
      Catch([&] { feasible = ProjectedViolation() <= tolerance_; });
      if (feasible) return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    return failed() ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }

  /// Projects x onto the variable bounds (projected()) and returns the NLP's maximum violation
  /// there, +infinity when c cannot be evaluated.
  double ProjectedViolation() {
    const Nlp& nlp = evaluator_.nlp();
    for (std::size_t j = 0; j < x_.size(); ++j) {
      projected_[j] = std::clamp(x_[j], nlp.variable_lower()[j], nlp.variable_upper()[j]);
    }
    std::vector<double> c(nlp.num_constraints());
    return evaluator_.Constraints(projected_, c) ? MaxViolation(nlp, projected_, c) : HUGE_VAL;
  }

  const std::vector<double>& projected() const { return projected_; }
  /// c(x) at the current point, or nullptr when it could not be evaluated.
  const double* c() const { return c_valid_ ? c_.data() : nullptr; }
  /// Jacobian values at the current point, or nullptr when they could not be evaluated.
  const double* jacobian() const { return jacobian_valid_ ? jacobian_.data() : nullptr; }

 private:
  const std::vector<double>& x_;
  const double tolerance_;
  std::vector<double> point_, c_, jacobian_, projected_;
  bool has_c_ = false, has_jacobian_ = false;
  bool c_valid_ = false, jacobian_valid_ = false;
};

/// r = d(c_row(x), [c_L, c_U]), with the Jacobian row of c while the bound is active and zero
/// inside.  One parameter block per variable of the row; `terms` add the Jacobian values into
/// them (a column listed twice adds up, as in the NLP's triplets).
class ConstraintResidual final : public RowCostFunction {
 public:
  ConstraintResidual(const FeasibilityCallbacks& callbacks, int row, double lower, double upper,
                     int blocks, std::vector<RowTerm> terms)
      : RowCostFunction(blocks, std::move(terms)),
        callbacks_(callbacks),
        row_(row),
        lower_(lower),
        upper_(upper) {}

  bool Evaluate(double const* const*, double* residuals, double** jacobians) const override {
    const double* c = callbacks_.c();
    if (c == nullptr) return false;
    bool active = false;
    residuals[0] = BoundDistance(c[row_], lower_, upper_, active);
    if (jacobians == nullptr) return true;
    const double* values = callbacks_.jacobian();
    if (values == nullptr) return false;
    SetJacobian(active, 1.0, values, jacobians);
    return true;
  }

 private:
  const FeasibilityCallbacks& callbacks_;
  const int row_;
  const double lower_, upper_;
};

/// r = d(x_j, [x_L,j, x_U,j]) over the one-value block x_j.
class BoundResidual final : public ceres::SizedCostFunction<1, 1> {
 public:
  BoundResidual(double lower, double upper) : lower_(lower), upper_(upper) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    bool active = false;
    residuals[0] = BoundDistance(parameters[0][0], lower_, upper_, active);
    if (jacobians && jacobians[0]) jacobians[0][0] = active ? 1.0 : 0.0;
    return true;
  }

 private:
  const double lower_, upper_;
};

/// The feasibility outcome; see CeresFeasibilitySolver.
SolverStatus FeasibilityStatus(ceres::TerminationType termination, bool feasible,
                               bool evaluations_failed, bool out_of_time) {
  if (feasible) return SolverStatus::kConverged;
  switch (termination) {
    case ceres::CONVERGENCE: return SolverStatus::kInfeasible;
    case ceres::NO_CONVERGENCE:
      return out_of_time ? SolverStatus::kTimeLimit : SolverStatus::kIterationLimit;
    case ceres::FAILURE:
      return evaluations_failed ? SolverStatus::kEvaluationError : SolverStatus::kNumericalFailure;
    default: return SolverStatus::kUnknown;
  }
}

}  // namespace

SolverResult CeresFeasibilitySolver::DoSolve(const Nlp& nlp, const SolverOptions& options,
                                  NlpEvaluator& evaluator) const {
  const Clock::time_point start = Clock::now();
  const int n = nlp.num_variables();
  const int m = nlp.num_constraints();
  const SparsityPattern& pattern = nlp.jacobian_pattern();
  OCPLAB_ASSERT(nlp.variable_upper().size() == n && nlp.initial_point().size() == n);
  OCPLAB_ASSERT(nlp.constraint_upper().size() == m);
  OCPLAB_ASSERT((nlp.variable_lower().array() <= nlp.variable_upper().array()).all());
  OCPLAB_ASSERT((nlp.constraint_lower().array() <= nlp.constraint_upper().array()).all());
  OCPLAB_ASSERT(pattern.rows.size() == pattern.cols.size());

  std::vector<double> x(n);
  for (int j = 0; j < n; ++j) {
    x[j] = std::clamp(nlp.initial_point()[j], nlp.variable_lower()[j], nlp.variable_upper()[j]);
  }
  FeasibilityCallbacks callbacks(evaluator, x, options.constraint_tolerance, start);
  if (!callbacks.Evaluate(true)) {  // Ceres would stop at once, logging to stderr
    SolverResult result;
    result.status = SolverStatus::kEvaluationError;
    result.message = std::string(kFeasibilityMode) +
                     "; the constraints or their Jacobian cannot be evaluated at the initial point";
    result.x = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
    result.times.setup = SecondsSince(start) - evaluator.seconds();
    return result;
  }
  std::vector<std::unique_ptr<ceres::CostFunction>> residuals;  // outlive the problem
  ceres::Problem problem(callbacks.ProblemOptions());
  // A row without a finite bound is left out, as is a constant row (nothing can change it).
  const Eigen::VectorXd &cl = nlp.constraint_lower(), &cu = nlp.constraint_upper();
  AddRowBlocks(
      pattern, m, x, problem, residuals,
      [&](int row) { return std::isfinite(cl[row]) || std::isfinite(cu[row]); },
      [&](int row, int blocks, std::vector<RowTerm> terms) {
        return std::make_unique<ConstraintResidual>(callbacks, row, cl[row], cu[row], blocks,
                                                    std::move(terms));
      });
  AddBoundBlocks(nlp, x, problem, residuals, [](int, double lower, double upper) {
    return std::make_unique<BoundResidual>(lower, upper);
  });

  ceres::Solver::Options solver_options;
  ChooseLinearSolver(solver_options);
  // Feasible points stop Ceres through the callback; with its step and gradient tests off,
  // only a stalled violation (relative decrease below tolerance) stops it otherwise.
  solver_options.function_tolerance = options.tolerance;
  solver_options.parameter_tolerance = 0.0;
  solver_options.gradient_tolerance = 0.0;
  solver_options.max_num_iterations = options.max_iterations;
  solver_options.max_solver_time_in_seconds = options.max_seconds;
  solver_options.logging_type =
      options.verbosity > 0 ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;
  solver_options.minimizer_progress_to_stdout = false;  // stdout carries results; glog: stderr
  // Non-monotonic steps (Conn, Gould and Toint, Trust-Region Methods, SIAM 2000, sec. 10.1)
  // ride over the kinks of the distance residuals: measured at 20 intervals, goddard with
  // Hermite-Simpson stalled at violation 8e-5 after 1232 monotonic iterations and became
  // feasible after 65, orbit-raising took 48 instead of 185.
  solver_options.use_nonmonotonic_steps = true;
  solver_options.update_state_every_iteration = true;  // x is the iterate in the callback
  solver_options.callbacks.push_back(&callbacks);
  std::string invalid;
  OCPLAB_ASSERT(solver_options.IsValid(&invalid));

  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);
  callbacks.RethrowFailure();

  const double violation = callbacks.ProjectedViolation();
  const bool feasible = violation <= options.constraint_tolerance;
  SolverResult result;
  result.x = Eigen::Map<const Eigen::VectorXd>(callbacks.projected().data(), n);
  result.iterations = std::max(0, static_cast<int>(summary.iterations.size()) - 1);  // after x0
  result.status =
      FeasibilityStatus(summary.termination_type, feasible, callbacks.failed_evaluations() > 0,
                        SecondsSince(start) >= options.max_seconds);
  result.message = std::string(kFeasibilityMode) + "; Ceres " +
                   ceres::TerminationTypeToString(summary.termination_type) + ": " +
                   summary.message;
  if (!feasible) {
    result.message += "; constraint violation " + FormatNumber(violation) + " > " +
                      FormatNumber(options.constraint_tolerance);
  }
  result.times.setup =
      callbacks.setup_seconds().value_or(SecondsSince(start) - evaluator.seconds());
  return result;
}

}  // namespace ocplab::solvers
