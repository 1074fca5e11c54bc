#include "ocplab/solve/verdict.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "ocplab/core/error.h"

namespace ocplab {
namespace {

std::string Short(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2g", value);
  return buffer;
}

}  // namespace

void VerdictOptions::Validate() const {
  if (!(tolerance > 0.0 && tolerance < 1.0)) {
    throw InvalidInput("VerdictOptions::tolerance", FormatNumber(tolerance), "a number in (0, 1)");
  }
}

double ObjectiveAccuracy(double objective, double finer, double scale) {
  const double size = std::max({std::abs(objective), std::abs(finer), std::abs(scale)});
  const double accuracy = std::abs(objective - finer) / size;
  return std::isfinite(accuracy) ? accuracy : kInfinity;
}

Verdict JudgeSolution(solvers::SolverStatus status, const VerificationReport& report,
                      const VerdictOptions& options, double objective_accuracy) {
  Verdict verdict;
  verdict.tolerance = options.tolerance;
  verdict.converged = status == solvers::SolverStatus::kConverged ||
                      (status == solvers::SolverStatus::kAcceptable && options.accept_acceptable);
  const double tol = options.tolerance;
  std::string state_text = "state error " + Short(report.max_relative_state_error);
  if (!report.state_errors.empty()) {
    const StateError& worst = report.state_errors[report.worst_state];
    state_text += " (" + worst.name + " at t = " + Short(worst.time) + ")";
  }
  std::vector<std::string> failures;
  if (!verdict.converged) {
    failures.push_back(
        status == solvers::SolverStatus::kAcceptable
            ? "the solver stopped at an acceptable point, not converged "
              "(VerdictOptions::accept_acceptable takes it when it verifies)"
            : "the solver did not converge (" + std::string(solvers::ToString(status)) + ")");
  }
  if (!report.complete) {
    failures.push_back("the verification stopped at the time limit at t = " +
                       Short(report.stopped_at));
  }
  const std::string above = " above " + Short(tol);
  if (!(report.max_relative_state_error <= tol)) failures.push_back(state_text + above);
  if (!(report.max_path_violation <= tol)) {
    failures.push_back("path violation at the nodes " + Short(report.max_path_violation) + above);
  }
  if (!(report.max_boundary_violation <= tol)) {
    failures.push_back("boundary violation " + Short(report.max_boundary_violation) + above);
  }
  verdict.feasible = failures.empty();
  verdict.objective_accuracy = objective_accuracy;
  const std::string objective_text =
      "objective accuracy " + Short(objective_accuracy) + " (against a finer mesh)";
  if (options.check_objective && verdict.feasible) {
    if (std::isnan(objective_accuracy)) {
      failures.push_back("the objective's accuracy was not measured (no finer mesh solved)");
    } else if (!(objective_accuracy <= tol)) {
      failures.push_back(objective_text + " above " + Short(tol) +
                         ": the objective is not converged in the mesh");
    }
  }
  verdict.verified = failures.empty();
  if (verdict.verified) {
    verdict.reason = state_text + ", path violation at the nodes " +
                     Short(report.max_path_violation) + ", boundary violation " +
                     Short(report.max_boundary_violation) + ": within " + Short(tol) +
                     (options.check_objective ? ", " + objective_text : "");
    return verdict;
  }
  for (size_t i = 0; i < failures.size(); ++i) verdict.reason += (i > 0 ? "; " : "") + failures[i];
  return verdict;
}

}  // namespace ocplab
