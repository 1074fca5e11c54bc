#include "ocplab/solvers/ceres_least_squares_solver.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ocplab/core/error.h"
#include "ocplab/core/seconds_since.h"
#include "ocplab/solvers/bound_distance.h"
#include "ocplab/solvers/ceres_linear_solver.h"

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
class LeastSquaresCallback final : public ceres::EvaluationCallback {
 public:
  LeastSquaresCallback(NlpEvaluator& evaluator, const std::vector<double>& x,
                       Clock::time_point start)
      : evaluator_(evaluator),
        x_(x),
        start_(start),
        r_(evaluator.nlp().num_residuals()),
        r_jacobian_(evaluator.nlp().residual_pattern().nonzeros()),
        c_(evaluator.nlp().num_constraints()),
        c_jacobian_(evaluator.nlp().jacobian_pattern().nonzeros()) {}

  void PrepareForEvaluation(bool jacobians, bool) override {
    if (!setup_seconds_) setup_seconds_ = SecondsSince(start_) - evaluator_.seconds();
    try {
      valid_ = !failure_ && evaluator_.Residuals(x_, r_) && evaluator_.Constraints(x_, c_);
      jacobians_valid_ = valid_ && jacobians && evaluator_.ResidualJacobianValues(x_, r_jacobian_) &&
                         evaluator_.JacobianValues(x_, c_jacobian_);
      if (!valid_ || (jacobians && !jacobians_valid_)) ++failed_evaluations_;
    } catch (...) {
      failure_ = std::current_exception();
      valid_ = jacobians_valid_ = false;
    }
  }

  const double* r() const { return valid_ ? r_.data() : nullptr; }
  const double* c() const { return valid_ ? c_.data() : nullptr; }
  const double* r_jacobian() const { return jacobians_valid_ ? r_jacobian_.data() : nullptr; }
  const double* c_jacobian() const { return jacobians_valid_ ? c_jacobian_.data() : nullptr; }
  int failed_evaluations() const { return failed_evaluations_; }
  std::optional<double> setup_seconds() const { return setup_seconds_; }
  void RethrowFailure() const {
    if (failure_) std::rethrow_exception(failure_);
  }

 private:
  NlpEvaluator& evaluator_;
  const std::vector<double>& x_;
  const Clock::time_point start_;
  std::vector<double> r_, r_jacobian_, c_, c_jacobian_;
  bool valid_ = false, jacobians_valid_ = false;
  int failed_evaluations_ = 0;
  std::optional<double> setup_seconds_;
  std::exception_ptr failure_;
};

/// A Jacobian value of a row and the parameter block of its column.
struct Term {
  int value;
  int block;
};

/// Row `row` of r (kind kObjective) or sqrt(mu) d(c_row + lambda_row/mu, [lower, upper])
/// (kConstraint), over one-value parameter blocks; repeated columns add up.
class RowResidual final : public ceres::CostFunction {
 public:
  enum Kind { kObjective, kConstraint };

  RowResidual(const LeastSquaresCallback& callback, const Multipliers& multipliers, Kind kind,
              int row, double lower, double upper, int blocks, std::vector<Term> terms)
      : callback_(callback),
        multipliers_(multipliers),
        kind_(kind),
        row_(row),
        lower_(lower),
        upper_(upper),
        blocks_(blocks),
        terms_(std::move(terms)) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->assign(blocks, 1);
  }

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
    for (int block = 0; block < blocks_; ++block) {
      if (jacobians[block]) jacobians[block][0] = 0.0;
    }
    if (!active) return true;
    for (const Term& term : terms_) {
      if (jacobians[term.block]) jacobians[term.block][0] += factor * derivatives[term.value];
    }
    return true;
  }

 private:
  const LeastSquaresCallback& callback_;
  const Multipliers& multipliers_;
  const Kind kind_;
  const int row_;
  const double lower_, upper_;
  const int blocks_;
  const std::vector<Term> terms_;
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

/// Adds one residual block per row of `pattern` (rows < `rows`) that has a column and passes
/// `keep`, built by `make(row, blocks, terms)`.
template <typename Keep, typename Make>
void AddRowBlocks(const SparsityPattern& pattern, int rows, std::vector<double>& x,
                  ceres::Problem& problem,
                  std::vector<std::unique_ptr<ceres::CostFunction>>& residuals, Keep&& keep,
                  Make&& make) {
  std::vector<std::vector<int>> values_of_row(rows);
  for (int k = 0; k < pattern.nonzeros(); ++k) values_of_row[pattern.rows[k]].push_back(k);
  std::vector<int> block_of_column(x.size(), -1);
  for (int row = 0; row < rows; ++row) {
    if (!keep(row) || values_of_row[row].empty()) continue;
    std::vector<double*> blocks;
    std::vector<Term> terms;
    for (const int k : values_of_row[row]) {
      int& block = block_of_column[pattern.cols[k]];
      if (block < 0) {
        block = static_cast<int>(blocks.size());
        blocks.push_back(&x[pattern.cols[k]]);
      }
      terms.push_back({k, block});
    }
    for (const int k : values_of_row[row]) block_of_column[pattern.cols[k]] = -1;
    residuals.push_back(make(row, static_cast<int>(blocks.size()), std::move(terms)));
    problem.AddResidualBlock(residuals.back().get(), nullptr, blocks);
  }
}

}  // namespace

SolverCapabilities CeresLeastSquaresSolver::capabilities() const {
  SolverCapabilities can;
  can.exact_hessian = false;
  can.needs_residual_objective = true;
  return can;
}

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
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.evaluation_callback = &callback;
  ceres::Problem problem(problem_options);
  AddRowBlocks(nlp.residual_pattern(), nlp.num_residuals(), x, problem, residuals,
               [](int) { return true; }, [&](int row, int blocks, std::vector<Term> terms) {
                 return std::make_unique<RowResidual>(callback, multipliers,
                                                      RowResidual::kObjective, row, 0.0, 0.0,
                                                      blocks, std::move(terms));
               });
  AddRowBlocks(
      nlp.jacobian_pattern(), m, x, problem, residuals,
      [&](int row) { return std::isfinite(cl[row]) || std::isfinite(cu[row]); },
      [&](int row, int blocks, std::vector<Term> terms) {
        return std::make_unique<RowResidual>(callback, multipliers, RowResidual::kConstraint,
                                             row, cl[row], cu[row], blocks, std::move(terms));
      });
  for (int j = 0; j < n; ++j) {
    if (!problem.HasParameterBlock(&x[j])) continue;  // in no residual: stays at x0
    if (xl[j] == xu[j]) {
      problem.SetParameterBlockConstant(&x[j]);
    } else if (std::isfinite(xl[j]) || std::isfinite(xu[j])) {
      residuals.push_back(std::make_unique<PenalisedBoundResidual>(multipliers, j, xl[j], xu[j]));
      problem.AddResidualBlock(residuals.back().get(), nullptr, &x[j]);
    }
  }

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
