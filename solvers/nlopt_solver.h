// Adapter for four local algorithms of NLopt 2.7 (S. G. Johnson, "The NLopt nonlinear-
// optimization package", https://github.com/stevengj/nlopt):
//   LD_SLSQP   sequential quadratic programming with a BFGS Hessian and least-squares
//              subproblems, D. Kraft, "A software package for sequential quadratic
//              programming", DFVLR-FB 88-28 (1988);
//   AUGLAG     the augmented Lagrangian of E. G. Birgin and J. M. Martinez, "Improving
//              ultimate convergence of an augmented Lagrangian method", Optim. Methods Softw.
//              23 (2008) 177-195, each bound-constrained subproblem solved by LD_LBFGS;
//   LD_MMA     the method of moving asymptotes, K. Svanberg, "A class of globally convergent
//              optimization methods based on conservative convex separable approximations",
//              SIAM J. Optim. 12 (2002) 555-573 (inequality constraints only);
//   LN_COBYLA  M. J. D. Powell's derivative-free method of linear approximations, in
//              "Advances in Optimization and Numerical Analysis", Kluwer (1994) 51-67 (NLopt
//              turns each equality into a pair of inequalities).
//
// NLopt solves  min f(x)  s.t.  lb <= x <= ub,  g(x) <= 0,  h(x) = 0  with dense gradients.
// Row i of c_L <= c(x) <= c_U becomes  h = c_i - c_L,i  when c_L,i = c_U,i, and otherwise the
// inequalities  c_i - c_U,i <= 0  (if c_U,i is finite) and  c_L,i - c_i <= 0  (if c_L,i is
// finite); g and h are two vector-valued constraints whose dense m x n gradients are scattered
// from the sparse Jacobian values through the NLP's pattern.  Infinite bounds are +-HUGE_VAL,
// which NLopt reads as absent.
#pragma once

#include <string_view>

#include "ocplab/solvers/solver.h"
#include "ocplab/solvers/solver_status.h"

namespace ocplab::solvers {

/// The NLopt algorithms offered, by registry name.
enum class NloptAlgorithm {
  kSlsqp,   ///< "nlopt-slsqp": LD_SLSQP, equalities and inequalities.
  kAuglag,  ///< "nlopt-auglag": AUGLAG over LD_LBFGS, equalities and inequalities.
  kMma,     ///< "nlopt-mma": LD_MMA, inequalities only.
  kCobyla,  ///< "nlopt-cobyla": LN_COBYLA, derivative-free, equalities and inequalities.
};

/// NLopt with one of the algorithms above.  Dense: the constraint gradients are m x n
/// matrices and SLSQP's subproblems cost O(n^3), so NLPs above 2000 variables (1000 for
/// SLSQP) are refused;
/// no exact Hessian is used (options.exact_hessian is ignored), no multipliers are returned.
///
/// Option mapping: ftol_rel = xtol_rel = tolerance (relative change of f and of x between
/// iterates: NLopt has no optimality test); each constraint's tolerance = constraint_tolerance
/// (NLopt's SLSQP and AUGLAG test convergence at points feasible to it); maxeval =
/// max_iterations, which NLopt counts as objective evaluations, not iterations (an SLSQP or
/// MMA iteration takes one or more, COBYLA's first simplex n + 1, AUGLAG counts those of all
/// its subproblems), and result.iterations reports that count; maxtime = max_seconds (wall
/// time); NLopt prints nothing, whatever the verbosity.  The initial point is projected onto
/// the variable bounds (NLopt refuses one outside them).
///
/// NLopt cannot shorten a step whose evaluation failed: a failed evaluation stops it
/// (nlopt::forced_stop) with kEvaluationError at its best point so far.  An exception raised
/// inside the NLP other than a failed evaluation (an InternalError) is rethrown after NLopt
/// has returned.  times.setup runs to NLopt's first evaluation.
class NloptSolver final : public Solver {
 public:
  explicit NloptSolver(NloptAlgorithm algorithm) : algorithm_(algorithm) {}

  std::string_view name() const override;
  SolverCapabilities capabilities() const override;
  NloptAlgorithm algorithm() const { return algorithm_; }

 private:
  SolverResult DoSolve(const Nlp& nlp, const SolverOptions& options,
                       NlpEvaluator& evaluator) const override;

  NloptAlgorithm algorithm_;
};

/// Maps an nlopt_result, given as its integer value (nlopt.h) so that no NLopt header is needed
/// here, and whether the final point meets the constraint tolerance, to a SolverStatus:
/// SUCCESS, STOPVAL_REACHED, FTOL_REACHED, XTOL_REACHED -> kConverged if feasible, else
/// kInfeasible (stalled at a point violating the constraints); MAXEVAL_REACHED ->
/// kIterationLimit; MAXTIME_REACHED -> kTimeLimit; ROUNDOFF_LIMITED -> kAcceptable if feasible,
/// else kNumericalFailure; FORCED_STOP (raised here only for a failed evaluation) ->
/// kEvaluationError; FAILURE -> kNumericalFailure; INVALID_ARGS -> kInvalidProblem; anything
/// else (OUT_OF_MEMORY, unknown codes) -> kUnknown.
SolverStatus MapNloptResult(int nlopt_result, bool feasible);

}  // namespace ocplab::solvers
