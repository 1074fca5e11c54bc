#include "ocplab/solve/verdict.h"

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

Verdict JudgeSolution(solvers::SolverStatus status, const VerificationReport& report,
                      const VerdictOptions& options) {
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
  verdict.verified = failures.empty();
  if (verdict.verified) {
    verdict.reason = state_text + ", path violation at the nodes " +
                     Short(report.max_path_violation) + ", boundary violation " +
                     Short(report.max_boundary_violation) + ": within " + Short(tol);
    return verdict;
  }
  for (size_t i = 0; i < failures.size(); ++i) verdict.reason += (i > 0 ? "; " : "") + failures[i];
  return verdict;
}

}  // namespace ocplab
