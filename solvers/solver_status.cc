#include "ocplab/solvers/solver_status.h"

namespace ocplab::solvers {

std::string_view ToString(SolverStatus status) {
  switch (status) {
    case SolverStatus::kConverged: return "converged";
    case SolverStatus::kAcceptable: return "acceptable";
    case SolverStatus::kIterationLimit: return "iteration_limit";
    case SolverStatus::kTimeLimit: return "time_limit";
    case SolverStatus::kInfeasible: return "infeasible";
    case SolverStatus::kUnbounded: return "unbounded";
    case SolverStatus::kEvaluationError: return "evaluation_error";
    case SolverStatus::kNumericalFailure: return "numerical_failure";
    case SolverStatus::kInvalidProblem: return "invalid_problem";
    case SolverStatus::kRefinementLimit: return "refinement_limit";
    case SolverStatus::kUnknown: return "unknown";
  }
  return "unknown";
}

bool IsSuccess(SolverStatus status) {
  return status == SolverStatus::kConverged || status == SolverStatus::kAcceptable;
}

}  // namespace ocplab::solvers
