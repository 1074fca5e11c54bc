#include "ocplab/solvers/solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "ocplab/core/error.h"
#include "ocplab/core/seconds_since.h"

namespace ocplab::solvers {

void SolverOptions::Validate() const {
  if (!(tolerance > 0.0 && tolerance < 1.0)) {
    throw InvalidInput("SolverOptions::tolerance", FormatNumber(tolerance), "a number in (0, 1)");
  }
  if (!(constraint_tolerance > 0.0 && constraint_tolerance < 1.0)) {
    throw InvalidInput("SolverOptions::constraint_tolerance", FormatNumber(constraint_tolerance), "a number in (0, 1)");
  }
  if (max_iterations < 1) {
    throw InvalidInput("SolverOptions::max_iterations", std::to_string(max_iterations), "an integer >= 1");
  }
  if (!(max_seconds > 0.0) || !std::isfinite(max_seconds)) {
    throw InvalidInput("SolverOptions::max_seconds", FormatNumber(max_seconds),
                       "a finite number > 0");
  }
  if (verbosity < 0 || verbosity > 12) {
    throw InvalidInput("SolverOptions::verbosity", std::to_string(verbosity), "an integer in [0, 12]");
  }
}

SolverOption SolverOption::Parse(const std::string& assignment) {
  const size_t equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == assignment.size()) {
    throw InvalidInput("SolverOptions::specific", assignment, "NAME=VALUE, e.g. mumps_pivot_order=5");
  }
  return {assignment.substr(0, equals), assignment.substr(equals + 1)};
}

void Solver::ValidateOptions(const SolverOptions& options) const {
  options.Validate();
  DoValidateSpecific(options.specific);
}

void Solver::DoValidateSpecific(const std::vector<SolverOption>& specific) const {
  if (!specific.empty()) {
    throw InvalidInput("SolverOptions::specific", specific.front().ToString(),
                       "none: solver " + std::string(name()) + " takes no options of its own");
  }
}

namespace {

/// The reason an NLP exceeds the solver's capabilities, or empty when it does not.
/// The first bound pair that is NaN or crossed, or empty.
std::string InvalidBounds(const char* what, const Eigen::VectorXd& lower,
                          const Eigen::VectorXd& upper) {
  for (int i = 0; i < lower.size(); ++i) {
    if (!(lower[i] <= upper[i])) {
      return std::string(what) + " " + std::to_string(i) + " has bounds [" +
             FormatNumber(lower[i]) + ", " + FormatNumber(upper[i]) + "]";
    }
  }
  return {};
}

std::string CapabilityMismatch(const Nlp& nlp, const SolverCapabilities& can) {
  if (std::string bad = InvalidBounds("variable", nlp.variable_lower(), nlp.variable_upper());
      !bad.empty()) {
    return bad;
  }
  if (std::string bad =
          InvalidBounds("constraint", nlp.constraint_lower(), nlp.constraint_upper());
      !bad.empty()) {
    return bad;
  }
  const int equalities = nlp.num_equalities();
  const int inequalities = nlp.num_constraints() - equalities;
  if (equalities > 0 && !can.equality_constraints) {
    return "the NLP has " + std::to_string(equalities) +
           " equality constraints and this solver accepts none";
  }
  if (inequalities > 0 && !can.inequality_constraints) {
    return "the NLP has " + std::to_string(inequalities) +
           " inequality constraints and this solver accepts none";
  }
  if (equalities > nlp.num_variables()) {
    return "the NLP has " + std::to_string(equalities) + " equality constraints for " +
           std::to_string(nlp.num_variables()) +
           " variables (fewer degrees of freedom than equations; refine the mesh differently "
           "or use another transcription)";
  }
  if (can.needs_residual_objective && nlp.num_residuals() == 0) {
    return "its objective is not stated as a sum of squares (no residual form, core/nlp.h), and "
           "this least-squares solver minimises only such objectives (a collocation "
           "transcription offers the form for a running cost given as residuals, no terminal "
           "cost and fixed times); to start another solver at a feasible point found by "
           "Ceres set SolveOptions::feasibility_warm_start (--warm-start ceres)";
  }
  if (nlp.num_variables() > can.max_variables) {
    return "the NLP has " + std::to_string(nlp.num_variables()) +
           " variables; this solver is limited to " + std::to_string(can.max_variables);
  }
  return {};
}

}  // namespace

SolverResult Solver::Solve(const Nlp& nlp, const SolverOptions& options) const {
  ValidateOptions(options);
  const auto start = std::chrono::steady_clock::now();
  SolverResult result;
  if (const std::string mismatch = CapabilityMismatch(nlp, capabilities());
      !mismatch.empty()) {
    result.status = SolverStatus::kInvalidProblem;
    result.message = std::string(name()) + " cannot solve this problem: " + mismatch;
    result.x = nlp.initial_point();
    return result;
  }
  NlpEvaluator evaluator(nlp);
  result = DoSolve(nlp, options, evaluator);
  result.evaluations = evaluator.counts();
  result.times.total = SecondsSince(start);
  result.times.evaluation = evaluator.seconds();
  result.times.solver =
      std::max(0.0, result.times.total - result.times.setup - result.times.evaluation);

  // Judge the final point with the NLP's own functions, the same way for every solver.
  if (result.x.size() == nlp.num_variables()) {
    auto work = nlp.MakeWorkspace();
    Eigen::VectorXd c(nlp.num_constraints());
    double f = 0.0;
    if (nlp.Objective(AsSpan(result.x), *work, f) &&
        nlp.Constraints(AsSpan(result.x), *work, AsSpan(c))) {
      result.objective = f;
      result.max_constraint_violation = MaxViolation(nlp, AsSpan(result.x), AsSpan(c));
    }
  }
  return result;
}

}  // namespace ocplab::solvers
