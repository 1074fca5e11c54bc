// Adapter for Ceres Solver 2.1 (http://ceres-solver.org) on NLPs whose objective is a sum of
// squares, f(x) = 1/2 |r(x)|^2 (the optional residual form of core/nlp.h), by an augmented
// Lagrangian loop around Ceres' trust-region (Levenberg-Marquardt) solver.
//
// Each outer iteration k minimises, over x, with Ceres,
//   1/2 |r(x)|^2 + mu/2 sum_i d(c_i(x) + lambda_i/mu, [c_L,i, c_U,i])^2
//                + mu/2 sum_j d(x_j + nu_j/mu, [x_L,j, x_U,j])^2,
// d(v, [l, u]) = v - P(v) the signed distance (P the projection), which is a least-squares
// problem with residuals r(x), sqrt(mu) d(c_i + lambda_i/mu) and sqrt(mu) d(x_j + nu_j/mu).
// Inequalities are handled by slacks with bounds, c_i(x) - s_i = 0, s_i in [c_L,i, c_U,i]
// (an equality is s_i = c_L,i = c_U,i), with the slack eliminated in closed form: the
// minimiser over s_i of the augmented term is s_i = P(c_i + lambda_i/mu), which leaves the
// distance above (Powell-Hestenes-Rockafellar; Nocedal and Wright, Numerical Optimization,
// 2nd ed., sec. 17.4, eq. (17.63)-(17.65); Bertsekas, Constrained Optimization and Lagrange
// Multiplier Methods, 1982, sec. 3.1).  The variable bounds are treated the same way (their
// own multipliers nu) rather than as Ceres parameter bounds: the feasibility mode measured
// Ceres' bound projection stalling on active bounds (solvers/ceres_feasibility_solver.h).  Each distance
// residual has the gradient of c_i (or 1) while its shifted value is on or outside the
// interval and zero inside, so Levenberg-Marquardt on it is a semismooth Gauss-Newton method.
// Multiplier update after each inner solve, the first-order rule
//   lambda_i <- mu d(c_i + lambda_i/mu, [c_L,i, c_U,i]),   nu_j likewise,
// (lambda_i <- lambda_i + mu c_i - ... for an equality: lambda + mu (c_i - c_L,i)); mu <- 10 mu
// when the violation did not fall below a quarter of the previous one (Nocedal and Wright,
// Algorithm 17.4's rule, with the factors of LANCELOT: Conn, Gould and Toint 1992).  The signs
// make lambda the multipliers of L = f + lambda^T c (Ipopt's convention).
//
// Stops (kConverged) when the maximum violation of the constraint and variable bounds is at
// most constraint_tolerance and the objective changed by at most tolerance max(1, |f|) over
// the last outer iteration; kIterationLimit after max_iterations Ceres iterations in all,
// kTimeLimit after max_seconds, kEvaluationError when Ceres failed after failed evaluations,
// kNumericalFailure after 40 outer iterations or on another Ceres failure.
// Gauss-Newton approximates the Hessian of the Lagrangian by J^T J of the residuals (no second
// derivatives of r or c; options.exact_hessian is ignored).
#pragma once

#include <string_view>

#include "ocplab/solvers/solver.h"

namespace ocplab::solvers {

/// Ceres on a least-squares objective, registry name "ceres-least-squares" ("ceres", its old name).  An NLP without the residual
/// form (num_residuals() == 0) is refused (kInvalidProblem, message "ceres cannot solve this
/// problem: ..." saying why and pointing to `--warm-start ceres`).  Sparse: one parameter
/// block per variable, one residual block per residual, constraint row with a finite bound and
/// bounded variable, over the columns of their Jacobian rows; variables with equal bounds are
/// held constant.  The message reports outer iterations and the final penalty mu.
class CeresLeastSquaresSolver final : public Solver {
 public:
  std::string_view name() const override { return "ceres-least-squares"; }
  SolverCapabilities capabilities() const override {
    return {.exact_hessian = false, .needs_residual_objective = true};
  }

 private:
  SolverResult DoSolve(const Nlp& nlp, const SolverOptions& options,
                       NlpEvaluator& evaluator) const override;
};

}  // namespace ocplab::solvers
