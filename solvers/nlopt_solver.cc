#include "ocplab/solvers/nlopt_solver.h"

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <exception>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ocplab/core/error.h"
#include "ocplab/core/seconds_since.h"

namespace ocplab::solvers {
namespace {

using Clock = std::chrono::steady_clock;

/// Variables beyond which the dense methods are refused: NLopt's constraint gradients are
/// dense m x n, and an SLSQP iteration solves dense least-squares problems in O(n^3).
constexpr int kMaxDenseVariables = 2000;
// SLSQP's dense subproblems grow as n^3: on lq-scalar 402 variables took 1.7 s, 802 took
// 40 s and 1602 took 460 s, so it is limited to about the size that solves in a minute.
constexpr int kMaxSlsqpVariables = 1000;

nlopt::algorithm ToNlopt(NloptAlgorithm algorithm) {
  switch (algorithm) {
    case NloptAlgorithm::kSlsqp: return nlopt::LD_SLSQP;
    case NloptAlgorithm::kAuglag: return nlopt::AUGLAG;
    case NloptAlgorithm::kMma: return nlopt::LD_MMA;
    case NloptAlgorithm::kCobyla: return nlopt::LN_COBYLA;
  }
  throw InternalError("unknown NloptAlgorithm");
}

/// One row of g or h:  sign (c_constraint - bound).
struct Row {
  int constraint;
  double sign;
  double bound;
};

/// One Jacobian value's place in a dense row-major gradient of g or h.
struct Scatter {
  int value;           ///< Index into the Jacobian values.
  std::size_t offset;  ///< row * n + column in the dense gradient.
  double sign;
};

/// The NLP in NLopt's form: the objective and the vector constraints g <= 0 and h = 0, all
/// evaluated through the evaluator, with c(x) and its Jacobian cached at the last point (NLopt
/// asks for f, g and h at each point in turn).  A failed evaluation stops NLopt with
/// nlopt::forced_stop; any other exception is kept, stops NLopt the same way and is rethrown
/// by RethrowFailure() after NLopt has returned.
class NloptProblem {
 public:
  NloptProblem(NlpEvaluator& evaluator, Clock::time_point start)
      : evaluator_(evaluator),
        n_(evaluator.nlp().num_variables()),
        start_(start),
        c_(evaluator.nlp().num_constraints()),
        jacobian_(evaluator.nlp().jacobian_pattern().nonzeros()) {
    const Nlp& nlp = evaluator.nlp();
    const int m = nlp.num_constraints();
    std::vector<int> upper_row(m, -1), lower_row(m, -1), equality_row(m, -1);
    for (int i = 0; i < m; ++i) {
      const double lower = nlp.constraint_lower()[i];
      const double upper = nlp.constraint_upper()[i];
      if (lower == upper) {
        equality_row[i] = static_cast<int>(equalities_.size());
        equalities_.push_back({i, 1.0, lower});
        continue;
      }
      if (upper < HUGE_VAL) {
        upper_row[i] = static_cast<int>(inequalities_.size());
        inequalities_.push_back({i, 1.0, upper});
      }
      if (lower > -HUGE_VAL) {
        lower_row[i] = static_cast<int>(inequalities_.size());
        inequalities_.push_back({i, -1.0, lower});
      }
    }
    const SparsityPattern& pattern = nlp.jacobian_pattern();
    OCPLAB_ASSERT(pattern.rows.size() == pattern.cols.size());
    for (int k = 0; k < pattern.nonzeros(); ++k) {
      const int i = pattern.rows[k];
      const int j = pattern.cols[k];
      OCPLAB_ASSERT(i >= 0 && i < m && j >= 0 && j < n_);
      const auto offset = [&](int row) { return static_cast<std::size_t>(row) * n_ + j; };
      if (upper_row[i] >= 0) inequality_scatter_.push_back({k, offset(upper_row[i]), 1.0});
      if (lower_row[i] >= 0) inequality_scatter_.push_back({k, offset(lower_row[i]), -1.0});
      if (equality_row[i] >= 0) equality_scatter_.push_back({k, offset(equality_row[i]), 1.0});
    }
  }

  int num_inequalities() const { return static_cast<int>(inequalities_.size()); }
  int num_equalities() const { return static_cast<int>(equalities_.size()); }
  bool evaluation_failed() const { return evaluation_failed_; }
  /// Seconds from `start` to NLopt's first evaluation, if there was one.
  std::optional<double> setup_seconds() const { return setup_seconds_; }

  void RethrowFailure() const {
    if (failure_) std::rethrow_exception(failure_);
  }

  /// nlopt::func for the objective; `data` is the NloptProblem.
  static double Objective(unsigned n, const double* x, double* gradient, void* data) {
    NloptProblem& self = *static_cast<NloptProblem*>(data);
    double f = 0.0;
    self.Guard([&] {
      const std::span<const double> point(x, n);
      self.Check(self.evaluator_.Objective(point, f));
      if (gradient) self.Check(self.evaluator_.Gradient(point, {gradient, n}));
    });
    return f;
  }

  /// nlopt::mfunc for g(x) <= 0.
  static void Inequalities(unsigned m, double* g, unsigned n, const double* x, double* gradient,
                           void* data) {
    NloptProblem& self = *static_cast<NloptProblem*>(data);
    OCPLAB_ASSERT(m == self.inequalities_.size() && n == static_cast<unsigned>(self.n_));
    self.Guard([&] { self.Fill(self.inequalities_, self.inequality_scatter_, x, g, gradient); });
  }

  /// nlopt::mfunc for h(x) = 0.
  static void Equalities(unsigned m, double* h, unsigned n, const double* x, double* gradient,
                         void* data) {
    NloptProblem& self = *static_cast<NloptProblem*>(data);
    OCPLAB_ASSERT(m == self.equalities_.size() && n == static_cast<unsigned>(self.n_));
    self.Guard([&] { self.Fill(self.equalities_, self.equality_scatter_, x, h, gradient); });
  }

 private:
  /// Runs `callback`; the first evaluation ends the set-up phase.
  template <typename Callback>
  void Guard(Callback&& callback) {
    if (!setup_seconds_) setup_seconds_ = SecondsSince(start_);
    try {
      callback();
    } catch (const nlopt::forced_stop&) {
      throw;
    } catch (...) {
      failure_ = std::current_exception();
      throw nlopt::forced_stop();
    }
  }

  void Check(bool evaluated) {
    if (evaluated) return;
    evaluation_failed_ = true;
    throw nlopt::forced_stop();
  }

  /// Values and, when `gradient` is not null, dense row-major gradients of `rows` at x.
  void Fill(const std::vector<Row>& rows, const std::vector<Scatter>& scatter, const double* x,
            double* values, double* gradient) {
    Prepare(x, gradient != nullptr);
    for (std::size_t r = 0; r < rows.size(); ++r) {
      values[r] = rows[r].sign * (c_[rows[r].constraint] - rows[r].bound);
    }
    if (gradient == nullptr) return;
    std::fill_n(gradient, rows.size() * n_, 0.0);
    for (const Scatter& entry : scatter)
      gradient[entry.offset] += entry.sign * jacobian_[entry.value];
  }

  /// Evaluates c (and its Jacobian if asked) at x unless cached there.
  void Prepare(const double* x, bool with_jacobian) {
    if (!has_point_ || !std::equal(point_.begin(), point_.end(), x)) {
      has_point_ = has_jacobian_ = false;
      point_.assign(x, x + n_);
      Check(evaluator_.Constraints(point_, c_));
      has_point_ = true;
    }
    if (with_jacobian && !has_jacobian_) {
      Check(evaluator_.JacobianValues(point_, jacobian_));
      has_jacobian_ = true;
    }
  }

  NlpEvaluator& evaluator_;
  const int n_;
  const Clock::time_point start_;
  std::vector<Row> inequalities_, equalities_;
  std::vector<Scatter> inequality_scatter_, equality_scatter_;
  std::vector<double> point_, c_, jacobian_;
  bool has_point_ = false;
  bool has_jacobian_ = false;
  bool evaluation_failed_ = false;
  std::optional<double> setup_seconds_;
  std::exception_ptr failure_;
};

/// Maximum violation of the NLP's bounds at x, or +infinity when c(x) cannot be evaluated.
double FinalViolation(NlpEvaluator& evaluator, std::span<const double> x) {
  std::vector<double> c(evaluator.nlp().num_constraints());
  if (!evaluator.Constraints(x, c)) return HUGE_VAL;
  return MaxViolation(evaluator.nlp(), x, c);
}

}  // namespace

std::string_view NloptSolver::name() const {
  switch (algorithm_) {
    case NloptAlgorithm::kSlsqp: return "nlopt-slsqp";
    case NloptAlgorithm::kAuglag: return "nlopt-auglag";
    case NloptAlgorithm::kMma: return "nlopt-mma";
    case NloptAlgorithm::kCobyla: return "nlopt-cobyla";
  }
  throw InternalError("unknown NloptAlgorithm");
}

SolverCapabilities NloptSolver::capabilities() const {
  SolverCapabilities can;
  can.equality_constraints = algorithm_ != NloptAlgorithm::kMma;
  can.exact_hessian = false;
  can.sparse = false;
  can.max_variables =
      algorithm_ == NloptAlgorithm::kSlsqp ? kMaxSlsqpVariables : kMaxDenseVariables;
  return can;
}

SolverStatus MapNloptResult(int nlopt_result, bool feasible) {
  switch (static_cast<nlopt::result>(nlopt_result)) {
    case nlopt::SUCCESS:
    case nlopt::STOPVAL_REACHED:
    case nlopt::FTOL_REACHED:
    case nlopt::XTOL_REACHED:
      return feasible ? SolverStatus::kConverged : SolverStatus::kInfeasible;
    case nlopt::MAXEVAL_REACHED: return SolverStatus::kIterationLimit;
    case nlopt::MAXTIME_REACHED: return SolverStatus::kTimeLimit;
    case nlopt::ROUNDOFF_LIMITED:
      return feasible ? SolverStatus::kAcceptable : SolverStatus::kNumericalFailure;
    case nlopt::FORCED_STOP: return SolverStatus::kEvaluationError;
    case nlopt::FAILURE: return SolverStatus::kNumericalFailure;
    case nlopt::INVALID_ARGS: return SolverStatus::kInvalidProblem;
    default: return SolverStatus::kUnknown;
  }
}

SolverResult NloptSolver::DoSolve(const Nlp& nlp, const SolverOptions& options,
                                  NlpEvaluator& evaluator) const {
  const Clock::time_point start = Clock::now();
  const int n = nlp.num_variables();
  OCPLAB_ASSERT(nlp.variable_upper().size() == n && nlp.initial_point().size() == n);
  OCPLAB_ASSERT(nlp.constraint_upper().size() == nlp.num_constraints());
  OCPLAB_ASSERT((nlp.variable_lower().array() <= nlp.variable_upper().array()).all());
  OCPLAB_ASSERT((nlp.constraint_lower().array() <= nlp.constraint_upper().array()).all());
  NloptProblem problem(evaluator, start);

  // Infinite bounds are +-HUGE_VAL, NLopt's "no bound".
  const std::vector<double> lower(nlp.variable_lower().begin(), nlp.variable_lower().end());
  const std::vector<double> upper(nlp.variable_upper().begin(), nlp.variable_upper().end());
  std::vector<double> x(n);
  for (int j = 0; j < n; ++j) x[j] = std::clamp(nlp.initial_point()[j], lower[j], upper[j]);

  const unsigned dimension = static_cast<unsigned>(n);
  nlopt::opt optimizer(ToNlopt(algorithm_), dimension);
  optimizer.set_lower_bounds(lower);
  optimizer.set_upper_bounds(upper);
  optimizer.set_min_objective(NloptProblem::Objective, &problem);
  if (problem.num_inequalities() > 0) {
    optimizer.add_inequality_mconstraint(
        NloptProblem::Inequalities, &problem,
        std::vector<double>(problem.num_inequalities(), options.constraint_tolerance));
  }
  if (problem.num_equalities() > 0) {
    optimizer.add_equality_mconstraint(
        NloptProblem::Equalities, &problem,
        std::vector<double>(problem.num_equalities(), options.constraint_tolerance));
  }
  optimizer.set_ftol_rel(options.tolerance);
  optimizer.set_xtol_rel(options.tolerance);
  optimizer.set_maxeval(options.max_iterations);
  optimizer.set_maxtime(options.max_seconds);
  if (algorithm_ == NloptAlgorithm::kAuglag) {
    // AUGLAG tests ftol and xtol between successive subproblem solutions, so these are solved
    // a hundred times tighter (measured: with both at 1e-8 L-BFGS stopped with FAILURE on
    // lq-scalar and bryson-denham at 20 intervals, with the subproblems at 1e-10 both converged).
    nlopt::opt subproblem(nlopt::LD_LBFGS, dimension);
    subproblem.set_ftol_rel(1e-2 * options.tolerance);
    subproblem.set_xtol_rel(1e-2 * options.tolerance);
    optimizer.set_local_optimizer(subproblem);
  }

  // NLopt's C++ interface throws for every negative result; the code is kept either way.
  double best = HUGE_VAL;  // NLopt's f(x); Solve() evaluates its own
  const nlopt::result code = [&] {
    try {
      return optimizer.optimize(x, best);
    } catch (const std::exception&) {
      return optimizer.last_optimize_result();
    }
  }();
  problem.RethrowFailure();

  SolverResult result;
  result.x = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
  result.iterations = optimizer.get_numevals();
  const double violation = FinalViolation(evaluator, x);
  const bool feasible = violation <= options.constraint_tolerance;
  result.status = MapNloptResult(code, feasible);
  result.message = std::string("NLopt ") +
                   nlopt_algorithm_to_string(static_cast<nlopt_algorithm>(ToNlopt(algorithm_))) +
                   ": " + nlopt_result_to_string(static_cast<nlopt_result>(code));
  if (problem.evaluation_failed()) {
    result.message += " (the NLP could not be evaluated; NLopt cannot shorten its step)";
  } else if (const char* reason = optimizer.get_errmsg()) {
    result.message += std::string(" (") + reason + ")";
  }
  if (!feasible) {
    result.message += "; constraint violation " + FormatNumber(violation) + " > " +
                      FormatNumber(options.constraint_tolerance);
  }
  result.times.setup = problem.setup_seconds().value_or(SecondsSince(start));
  return result;
}

}  // namespace ocplab::solvers
