// The interface every NLP solver adapter implements.
//
// Solve() is non-virtual: it validates the options, checks the NLP against the solver's
// capabilities, times the phases, evaluates the final constraint violation with the NLP's own
// functions, and delegates the iterations to DoSolve().  Adapters only translate between the
// NLP and their library; no library header appears here.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ocplab/core/nlp.h"
#include "ocplab/solvers/nlp_evaluator.h"
#include "ocplab/solvers/solver_status.h"

namespace ocplab::solvers {

/// One option of a solver's own, by its name in that solver's documentation and its value
/// as text, e.g. Ipopt's {"mumps_pivot_order", "5"} (`--solver-option name=value`).
struct SolverOption {
  std::string name;
  std::string value;

  /// Parses "name=value"; throws InvalidInput (field "SolverOptions::specific") without a '=' or
  /// with an empty name or value.
  static SolverOption Parse(const std::string& assignment);
  /// "name=value".
  std::string ToString() const { return name + "=" + value; }
};

/// A solver's state after one of its iterations, for progress reports.
struct SolverProgress {
  int iteration = 0;
  double objective = 0.0;
  double infeasibility = 0.0;  ///< The solver's own (scaled) constraint violation.
  double seconds = 0.0;        ///< Since the solve started.
};

/// Options every solver takes; each adapter maps them to its own.
struct SolverOptions {
  double tolerance = 1e-8;          ///< Optimality (dual infeasibility) tolerance, relative.
  double constraint_tolerance = 1e-8;  ///< Absolute constraint violation tolerance.
  int max_iterations = 3000;
  double max_seconds = 600.0;       ///< Time limit of the solve (Ipopt 3.11 counts CPU time).
  bool exact_hessian = true;        ///< False: the solver's quasi-Newton approximation.
  int verbosity = 0;                ///< 0 silent; higher values pass the solver's own output.
  /// Options of the solver's own, applied in order after the ones above (a later entry for the
  /// same name wins); which names and values are allowed is the solver's to say
  /// (Solver::ValidateOptions).
  std::vector<SolverOption> specific;
  /// Set: called after every iteration (Ipopt); must not throw.
  std::function<void(const SolverProgress&)> progress;

  /// Throws InvalidInput naming the first common field out of range (the specific options
  /// are checked by Solver::ValidateOptions).
  void Validate() const;
};

/// What a solver can do, asked before solving so that nothing else is solved silently.
struct SolverCapabilities {
  bool equality_constraints = true;
  bool inequality_constraints = true;
  bool exact_hessian = true;
  bool sparse = true;
  /// False for a solver that seeks a feasible point only and ignores f (feasibility mode).
  bool minimises_objective = true;
  /// True for a least-squares solver: the NLP must state f = 1/2 |r|^2 (core/nlp.h).
  bool needs_residual_objective = false;
  int max_variables = std::numeric_limits<int>::max();
};

/// Wall time of a solve by phase, in seconds.
struct SolverTimes {
  double setup = 0.0;       ///< Building the solver's own data before the first iteration.
  double evaluation = 0.0;  ///< Inside the NLP's functions and derivatives.
  double solver = 0.0;      ///< The solver's own work: total - setup - evaluation.
  double total = 0.0;
};

/// A solve's result, as a value.
struct SolverResult {
  SolverStatus status = SolverStatus::kUnknown;
  std::string message;
  Eigen::VectorXd x;                  ///< Final point (the initial point if nothing ran).
  Eigen::VectorXd constraint_multipliers;  ///< lambda of L = sigma f + lambda^T c.
  double objective = std::numeric_limits<double>::quiet_NaN();
  double max_constraint_violation = std::numeric_limits<double>::quiet_NaN();
  int iterations = 0;
  /// Numerical factorisations of the KKT matrix for the search directions, from a solver that
  /// reports them (Ipopt, restoration phase included): one per iteration, more where the
  /// inertia correction tries several Hessian perturbations.
  std::optional<int> kkt_factorisations;
  EvaluationCounts evaluations;
  SolverTimes times;
};

class Solver {
 public:
  virtual ~Solver() = default;

  /// The registry name, e.g. "ipopt".
  virtual std::string_view name() const = 0;
  virtual SolverCapabilities capabilities() const = 0;

  /// Throws InvalidInput for a common option out of range or a specific option this solver
  /// does not have or whose value it does not accept, naming it and what is allowed.
  void ValidateOptions(const SolverOptions& options) const;

  /// Solves from nlp.initial_point().  Invalid options throw InvalidInput (ValidateOptions);
  /// an NLP the solver cannot take returns kInvalidProblem with a message saying why; never
  /// aborts.
  SolverResult Solve(const Nlp& nlp, const SolverOptions& options) const;

 protected:
  /// Checks options.specific; by default a solver takes none and refuses any.
  virtual void DoValidateSpecific(const std::vector<SolverOption>& specific) const;

  /// Runs the iterations; fills status, message, x, multipliers, iterations and times.setup.
  virtual SolverResult DoSolve(const Nlp& nlp, const SolverOptions& options,
                               NlpEvaluator& evaluator) const = 0;
};

}  // namespace ocplab::solvers
