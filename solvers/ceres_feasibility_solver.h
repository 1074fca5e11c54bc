// Adapter for Ceres Solver 2.1 (S. Agarwal, K. Mierle et al., http://ceres-solver.org) in
// feasibility mode.  Ceres minimises nonlinear least squares, not a general objective under
// constraints, so it is asked for a point of the NLP's feasible set only: with the signed
// distance  d(v, [l, u]) = v - P(v),  P the projection onto [l, u],
//
//   minimise  1/2 sum_i d(c_i(x), [c_L,i, c_U,i])^2 + 1/2 sum_j d(x_j, [x_L,j, x_U,j])^2
//
// (d = c_i - c_L,i for an equality), and return P(x), x projected onto the variable bounds.
// The objective f is ignored.  Each d is a residual whose Jacobian is that of c_i (or 1) while
// its bound is active, c_i on or outside it, and zero inside: Levenberg-Marquardt on these
// residuals is a semismooth Gauss-Newton method, an active-set iteration that linearises the
// active bounds.  The alternatives were measured worse: bounded slacks s_i with r = c_i - s_i,
// or the variable bounds given to Ceres, rely on Ceres projecting each step onto the bounds,
// which stalled as soon as bounds became active (bryson-denham, 20 Hermite-Simpson intervals:
// violation stuck at 5e-3; Ceres' own source calls its projected line search "incorrect and
// not terribly effective", ceres-solver issue #187); a smooth squared distance d^2 has a zero
// Jacobian on the boundary, where Gauss-Newton then converges linearly.  Unlike NLopt, Ceres
// shortens its step after a failed evaluation.
#pragma once

#include <string_view>

#include "ocplab/solvers/solver.h"

namespace ocplab::solvers {

/// Ceres in feasibility mode, registry name "ceres-feasibility" (used by `--warm-start
/// ceres`; the registry's "ceres-least-squares" is solvers/ceres_least_squares_solver.h): seeks x within the
/// variable bounds with
/// c_L <= c(x) <= c_U and ignores the objective (capabilities().minimises_objective is false;
/// the message starts "ceres: feasibility mode (objective ignored)").  Ceres stops as soon as
/// P(x) is feasible to constraint_tolerance (an iteration callback, the test Solve() applies);
/// kConverged then, or whenever the final P(x) is feasible; otherwise kInfeasible when Ceres
/// converged (the violation stalled: relative decrease below tolerance), kIterationLimit or
/// kTimeLimit when it ran out, kEvaluationError when it failed after failed evaluations (or
/// the NLP cannot be evaluated at P(x0)), kNumericalFailure for other failures.
///
/// Sparse: one parameter block per variable, one residual block per constraint row over the
/// variables of its Jacobian row and one per bounded variable, so Ceres sees the NLP's pattern;
/// the linear solver is SPARSE_NORMAL_CHOLESKY with SuiteSparse or Eigen's sparse Cholesky,
/// whichever this Ceres build has (DENSE_QR if neither).  c and its Jacobian are evaluated once
/// per point for all residual blocks (a ceres::EvaluationCallback).  Variables with equal
/// bounds are held constant; Ceres starts from P(x0).
///
/// Option mapping: function_tolerance = tolerance, Ceres' step and gradient tests off,
/// non-monotonic steps on (see the .cc), max_num_iterations = max_iterations, max solver
/// time = max_seconds; verbosity > 0 prints Ceres' per-iteration progress.  Gauss-Newton: no
/// exact Hessian (options.exact_hessian is ignored), no multipliers.  An exception raised
/// inside the NLP other than a failed evaluation (an InternalError) aborts Ceres and is
/// rethrown.  times.setup runs to Ceres' first evaluation, less the check of P(x0) before it.
class CeresFeasibilitySolver final : public Solver {
 public:
  std::string_view name() const override { return "ceres-feasibility"; }
  SolverCapabilities capabilities() const override {
    return {.exact_hessian = false, .minimises_objective = false};
  }

 private:
  SolverResult DoSolve(const Nlp& nlp, const SolverOptions& options,
                       NlpEvaluator& evaluator) const override;
};

}  // namespace ocplab::solvers
