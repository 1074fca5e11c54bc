// The outcome of an NLP solve, common to every solver adapter.
#pragma once

#include <string_view>

namespace ocplab::solvers {

/// What a solver reports; adapters map their native codes onto this enum.
enum class SolverStatus {
  kConverged,          ///< Optimality and feasibility tolerances met.
  kAcceptable,         ///< Stopped at a point meeting the solver's looser acceptable tolerances.
  kIterationLimit,     ///< Iteration limit reached.
  kTimeLimit,          ///< Wall-time limit reached.
  kInfeasible,         ///< The solver concluded that the constraints cannot be met.
  kUnbounded,          ///< The objective decreases without bound.
  kEvaluationError,    ///< Functions could not be evaluated (NaN, domain error) and recovery failed.
  kNumericalFailure,   ///< Restoration, line-search or factorisation failure.
  kInvalidProblem,     ///< The NLP or the options were rejected by the solver.
  /// A mesh refinement loop used its budget (mesh iterations or intervals) unverified
  /// (solve/solve.h); the solves of the loop converged or not as its history says.
  kRefinementLimit,
  kUnknown,            ///< Anything else; see the message.
};

/// Lower-case, hyphen-free name used in JSON ("converged", "iteration_limit", ...).
std::string_view ToString(SolverStatus status);

/// True for kConverged and kAcceptable.
bool IsSuccess(SolverStatus status);

}  // namespace ocplab::solvers
