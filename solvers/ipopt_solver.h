// Adapter for Ipopt, the primal-dual interior-point method with a filter line search of
// Waechter and Biegler, "On the implementation of an interior-point filter line-search
// algorithm for large-scale nonlinear programming", Math. Program. 106 (2006) 25-57.
//
// Ipopt solves exactly the NLP of core/nlp.h: min f(x) s.t. x_L <= x <= x_U, c_L <= c(x) <= c_U,
// with the Lagrangian L = sigma f + lambda^T c, so bounds, sparsity patterns (triplets, lower
// triangle of the Hessian) and multipliers pass through unchanged; infinite bounds become
// +-2e19, which Ipopt reads as absent.  The linear solver is MUMPS (the only one built here).
#pragma once

#include <string_view>
#include <vector>

#include "ocplab/solvers/solver.h"
#include "ocplab/solvers/solver_status.h"

namespace ocplab::solvers {

/// Ipopt 3.11 with MUMPS, registry name "ipopt".  Takes every NLP (sparse, equalities,
/// inequalities, exact or limited-memory Hessian).  Option mapping: tol, constr_viol_tol,
/// max_iter, max_cpu_time (Ipopt limits CPU, not wall time), print_level = verbosity,
/// mu_strategy = adaptive, linear_solver = mumps, then SolverOptions::specific in order:
/// any option of Ipopt's own registry (name, type, range or list of values checked against
/// it), except those set from SolverOptions (tol, max_iter, max_cpu_time, print_level,
/// hessian_approximation), the file and documentation output options and linear solvers
/// other than MUMPS; ./ipopt.opt is never read.  Ipopt with MUMPS is not thread-safe, so solves
/// from several threads are serialised.  An exception raised inside the NLP other than a failed
/// evaluation (an InternalError) stops Ipopt and is rethrown once Ipopt has returned.
/// times.setup runs from the start of the solve to Ipopt's first evaluation of the NLP (its
/// own set-up before that: option parsing, structure, MUMPS allocation; MUMPS' symbolic
/// factorisation comes later and counts as solver time).  kkt_factorisations is the sum of
/// the trial factorisations Ipopt reports for its search directions (restoration included;
/// the factorisation of the initial least-squares multiplier estimate is not among them).
class IpoptSolver final : public Solver {
 public:
  std::string_view name() const override { return "ipopt"; }
  SolverCapabilities capabilities() const override { return {}; }

 protected:
  void DoValidateSpecific(const std::vector<SolverOption>& specific) const override;

 private:
  SolverResult DoSolve(const Nlp& nlp, const SolverOptions& options,
                       NlpEvaluator& evaluator) const override;
};

/// Maps Ipopt's ApplicationReturnStatus, given as its integer value (IpReturnCodes_inc.h) so
/// that no Ipopt header is needed here, to a SolverStatus; unlisted codes give kUnknown.
SolverStatus MapIpoptStatus(int application_return_status);

}  // namespace ocplab::solvers
