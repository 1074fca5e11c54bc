#include "ocplab/solvers/ceres_least_squares_solver.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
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

constexpr int kMaxOuterIterations = 40;
constexpr double kInitialPenalty = 10.0;
constexpr double kPenaltyGrowth = 10.0;
constexpr double kMaxPenalty = 1e12;
constexpr double kRequiredDecrease = 0.25;

/// The penalty and multipliers of the current outer iteration, read by the residual blocks.
struct Multipliers {
  double mu = kInitialPenalty;
  std::vector<double> lambda;  ///< Per constraint row.
  std::vector<double> nu;      ///< Per variable.
};

/// r, dr/dx, c and dc/dx at the point Ceres is about to evaluate, once for all residual
/// blocks; a failed evaluation fails every block so that Ceres shortens its step; an
/// exception is kept and rethrown after Ceres returns.
class LeastSquaresCallback final : public GuardedEvaluationCallback {
 public:
  LeastSquaresCallback(NlpEvaluator& evaluator, const std::vector<double>& x,
                       Clock::time_point start)
      : GuardedEvaluationCallback(evaluator, start),
        x_(x),
        r_(evaluator.nlp().num_residuals()),
        r_jacobian_(evaluator.nlp().residual_pattern().nonzeros()),
        c_(evaluator.nlp().num_constraints()),
        c_jacobian_(evaluator.nlp().jacobian_pattern().nonzeros()) {}

  void PrepareForEvaluation(bool jacobians, bool) override {
    Guard([&] {
      valid_ = !failed() && evaluator_.Residuals(x_, r_) && evaluator_.Constraints(x_, c_);
      jacobians_valid_ = valid_ && jacobians && evaluator_.ResidualJacobianValues(x_, r_jacobian_) &&
                         evaluator_.JacobianValues(x_, c_jacobian_);
      return valid_ && (!jacobians || jacobians_valid_);
    });
    if (failed()) valid_ = jacobians_valid_ = false;
  }

  const double* r() const { return valid_ ? r_.data() : nullptr; }
  const double* c() const { return valid_ ? c_.data() : nullptr; }
  const double* r_jacobian() const { return jacobians_valid_ ? r_jacobian_.data() : nullptr; }
  const double* c_jacobian() const { return jacobians_valid_ ? c_jacobian_.data() : nullptr; }

 private:
  const std::vector<double>& x_;
  std::vector<double> r_, r_jacobian_, c_, c_jacobian_;
  bool valid_ = false, jacobians_valid_ = false;
};

/// Row `row` of r (kind kObjective) or sqrt(mu) d(c_row + lambda_row/mu, [lower, upper])
/// (kConstraint).
class RowResidual final : public RowCostFunction {
 public:
  enum Kind { kObjective, kConstraint };

  RowResidual(const LeastSquaresCallback& callback, const Multipliers& multipliers, Kind kind,
              int row, double lower, double upper, int blocks, std::vector<RowTerm> terms)
      : RowCostFunction(blocks, std::move(terms)),
        callback_(callback),
        multipliers_(multipliers),
        kind_(kind),
        row_(row),
        lower_(lower),
        upper_(upper) {}

  bool Evaluate(double const* const*, double* residuals, double** jacobians) const override {
    const double* values = kind_ == kObjective ? callback_.r() : callback_.c();
    if (values == nullptr) return false;
    double factor = 1.0;
    bool active = true;
    if (kind_ == kObjective) {
      residuals[0] = values[row_];
    } else {
      const double mu = multipliers_.mu;
      factor = std::sqrt(mu);
      residuals[0] = factor * BoundDistance(values[row_] + multipliers_.lambda[row_] / mu, lower_,
                                            upper_, active);
    }
    if (jacobians == nullptr) return true;
    const double* derivatives =
        kind_ == kObjective ? callback_.r_jacobian() : callback_.c_jacobian();
    if (derivatives == nullptr) return false;
    SetJacobian(active, factor, derivatives, jacobians);
    return true;
  }

 private:
  const LeastSquaresCallback& callback_;
  const Multipliers& multipliers_;
  const Kind kind_;
  const int row_;
  const double lower_, upper_;
};

/// sqrt(mu) d(x_j + nu_j/mu, [lower, upper]) over the block x_j.
class PenalisedBoundResidual final : public ceres::SizedCostFunction<1, 1> {
 public:
  PenalisedBoundResidual(const Multipliers& multipliers, int column, double lower, double upper)
      : multipliers_(multipliers), column_(column), lower_(lower), upper_(upper) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double mu = multipliers_.mu, factor = std::sqrt(mu);
    bool active = false;
    residuals[0] = factor * BoundDistance(parameters[0][0] + multipliers_.nu[column_] / mu, lower_,
                                          upper_, active);
    if (jacobians && jacobians[0]) jacobians[0][0] = active ? factor : 0.0;
    return true;
  }

 private:
  const Multipliers& multipliers_;
  const int column_;
  const double lower_, upper_;
};

}  // namespace

SolverResult CeresLeastSquaresSolver::DoSolve(const Nlp& nlp, const SolverOptions& options,
                                              NlpEvaluator& evaluator) const {
  const Clock::time_point start = Clock::now();
  const int n = nlp.num_variables(), m = nlp.num_constraints();
  const Eigen::VectorXd &xl = nlp.variable_lower(), &xu = nlp.variable_upper();
  const Eigen::VectorXd &cl = nlp.constraint_lower(), &cu = nlp.constraint_upper();
  std::vector<double> x(n);
  for (int j = 0; j < n; ++j) x[j] = std::clamp(nlp.initial_point()[j], xl[j], xu[j]);

  Multipliers multipliers;
  multipliers.lambda.assign(m, 0.0);
  multipliers.nu.assign(n, 0.0);
  LeastSquaresCallback callback(evaluator, x, start);
  std::vector<std::unique_ptr<ceres::CostFunction>> residuals;  // outlive the problem
  ceres::Problem problem(callback.ProblemOptions());
  AddRowBlocks(nlp.residual_pattern(), nlp.num_residuals(), x, problem, residuals,
               [](int) { return true; }, [&](int row, int blocks, std::vector<RowTerm> terms) {
                 return std::make_unique<RowResidual>(callback, multipliers,
                                                      RowResidual::kObjective, row, 0.0, 0.0,
                                                      blocks, std::move(terms));
               });
  AddRowBlocks(
      nlp.jacobian_pattern(), m, x, problem, residuals,
      [&](int row) { return std::isfinite(cl[row]) || std::isfinite(cu[row]); },
      [&](int row, int blocks, std::vector<RowTerm> terms) {
        return std::make_unique<RowResidual>(callback, multipliers, RowResidual::kConstraint,
                                             row, cl[row], cu[row], blocks, std::move(terms));
      });
  AddBoundBlocks(nlp, x, problem, residuals, [&](int j, double lower, double upper) {
    return std::make_unique<PenalisedBoundResidual>(multipliers, j, lower, upper);
  });

  ceres::Solver::Options solver_options;
  ChooseLinearSolver(solver_options);
  solver_options.function_tolerance = 1e-14;
  solver_options.gradient_tolerance = 1e-14;
  solver_options.parameter_tolerance = 1e-14;
  solver_options.use_nonmonotonic_steps = true;  // over the kinks of the distances
  solver_options.logging_type =
      options.verbosity > 0 ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;
  solver_options.minimizer_progress_to_stdout = false;  // stdout carries results; glog: stderr

  SolverResult result;
  std::vector<double> c(m);
  double previous_violation = HUGE_VAL, previous_objective = std::nan("");
  int iterations = 0, outer = 0;
  result.status = SolverStatus::kNumericalFailure;
  std::string reason = "no convergence in " + std::to_string(kMaxOuterIterations) +
                       " outer iterations";
  for (; outer < kMaxOuterIterations; ++outer) {
    solver_options.max_num_iterations = std::max(1, options.max_iterations - iterations);
    solver_options.max_solver_time_in_seconds =
        std::max(1e-3, options.max_seconds - SecondsSince(start));
    ceres::Solver::Summary summary;
    ceres::Solve(solver_options, &problem, &summary);
    callback.RethrowFailure();
    iterations += std::max(0, static_cast<int>(summary.iterations.size()) - 1);
    if (summary.termination_type == ceres::FAILURE) {
      result.status = callback.failed_evaluations() > 0 ? SolverStatus::kEvaluationError
                                                        : SolverStatus::kNumericalFailure;
      reason = "Ceres failed: " + summary.message;
      break;
    }
    double f = 0.0;
    if (!evaluator.Constraints(x, c) || !evaluator.Objective(x, f)) {
      result.status = SolverStatus::kEvaluationError;
      reason = "the functions cannot be evaluated at Ceres' point";
      break;
    }
    // Violation at x, then the multiplier update.
    double violation = 0.0;
    bool active = false;
    for (int i = 0; i < m; ++i) {
      violation = std::max(violation, std::abs(BoundDistance(c[i], cl[i], cu[i], active)));
      multipliers.lambda[i] =
          multipliers.mu *
          BoundDistance(c[i] + multipliers.lambda[i] / multipliers.mu, cl[i], cu[i], active);
    }
    for (int j = 0; j < n; ++j) {
      if (xl[j] == xu[j]) continue;
      violation = std::max(violation, std::abs(BoundDistance(x[j], xl[j], xu[j], active)));
      multipliers.nu[j] = multipliers.mu * BoundDistance(x[j] + multipliers.nu[j] / multipliers.mu,
                                                         xl[j], xu[j], active);
    }
    const bool stationary = std::abs(f - previous_objective) <=
                            options.tolerance * std::max(1.0, std::abs(f));
    if (violation <= options.constraint_tolerance && stationary) {
      result.status = SolverStatus::kConverged;
      reason.clear();
      ++outer;
      break;
    }
    if (iterations >= options.max_iterations) {
      result.status = SolverStatus::kIterationLimit;
      reason = "iteration limit";
      ++outer;
      break;
    }
    if (SecondsSince(start) >= options.max_seconds) {
      result.status = SolverStatus::kTimeLimit;
      reason = "time limit";
      ++outer;
      break;
    }
    if (violation > kRequiredDecrease * previous_violation) {
      multipliers.mu = std::min(kMaxPenalty, kPenaltyGrowth * multipliers.mu);
    }
    previous_violation = violation;
    previous_objective = f;
  }
  result.x = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
  result.constraint_multipliers = Eigen::Map<const Eigen::VectorXd>(multipliers.lambda.data(), m);
  result.iterations = iterations;
  result.message = "ceres: augmented Lagrangian, " + std::to_string(outer) +
                   " outer iterations, mu = " + FormatNumber(multipliers.mu) +
                   (reason.empty() ? "" : "; " + reason);
  result.times.setup = callback.setup_seconds().value_or(SecondsSince(start) - evaluator.seconds());
  return result;
}

}  // namespace ocplab::solvers
