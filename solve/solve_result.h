// The outcome of ocplab::Solve as a value: the solver's result on the final mesh, the
// trajectory it represents, its independent verification, the problem's derived values and,
// with mesh refinement, the history of every solve.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ocplab/core/problem.h"
#include "ocplab/core/trajectory.h"
#include "ocplab/core/verification.h"
#include "ocplab/solve/mesh_refinement.h"
#include "ocplab/solve/solve_options.h"
#include "ocplab/solve/verdict.h"
#include "ocplab/solvers/solver.h"
#include "ocplab/transcriptions/mesh.h"
#include "ocplab/transcriptions/transcription.h"

namespace ocplab {

template <typename Result>
class KeptSolve;  // solve/kept_solve.h

/// Seconds spent by phase over the final solve (with refinement, `refinement` is the whole
/// loop).
struct SolveTimes {
  double transcription = 0.0;  ///< Building the NLP.
  double warm_start = 0.0;     ///< The feasibility solve, if any.
  double verification = 0.0;   ///< Recovery, re-propagation and derived values.
  double refinement = 0.0;     ///< With refinement: every solve and estimate of the loop.
};

class SolveResult {
 public:
  const Problem& problem() const { return *problem_; }
  std::shared_ptr<const Problem> shared_problem() const { return problem_; }
  const SolveOptions& options() const { return options_; }
  /// The solver options of the final solve: options().solver_options with the family
  /// defaults (solve/solver_defaults.h) ahead of its own specific options.
  const solvers::SolverOptions& solver_options() const { return solver_options_; }

  /// The solver's status, objective, iterations, violation and times on the final mesh.
  const solvers::SolverResult& solver_result() const { return solver_result_; }
  solvers::SolverStatus status() const { return solver_result_.status; }
  double objective() const { return solver_result_.objective; }
  /// False for a feasibility-only solver, whose objective is not minimised.
  bool objective_minimised() const { return options_.solver->capabilities().minimises_objective; }

  const transcriptions::Mesh& mesh() const { return mesh_; }
  const transcriptions::TranscribedNlp& nlp() const { return *nlp_; }
  const Trajectory& trajectory() const { return trajectory_; }
  const VerificationReport& verification() const { return verification_; }
  /// Whether the solution is verified (solve/verdict.h), and why.
  const Verdict& verdict() const { return verdict_; }
  /// The final point's largest violation of the NLP's constraints and variable bounds in
  /// the problem's units (defects in state units, bounds in the variables' units); the
  /// scaled NLP's own is solver_result().max_constraint_violation, the one the solver met.
  double max_violation_problem_units() const { return violation_problem_units_; }
  /// Solver iterations of every solve (with refinement, the sum over the loop).
  int total_iterations() const { return total_iterations_; }
  const std::vector<DerivedValue>& derived() const { return derived_; }
  /// With a feasibility warm start: the solve whose final point started solver_result().
  const std::optional<solvers::SolverResult>& warm_start_result() const { return warm_start_; }
  const SolveTimes& times() const { return times_; }

  /// With refinement only: every solve of the loop and the per-interval error estimates e_k
  /// of this result's mesh.
  const std::vector<MeshIteration>& mesh_history() const { return mesh_history_; }
  const std::vector<double>& interval_errors() const { return interval_errors_; }
  /// With refinement: the iteration of mesh_history() this result is (the best solve when a
  /// later one failed or verified worse), and why the loop ended.
  int kept_iteration() const { return kept_iteration_; }
  const std::string& refinement_note() const { return refinement_note_; }

 private:
  friend class SolveRun;
  template <typename Result>
  friend class KeptSolve;

  std::shared_ptr<const Problem> problem_;
  SolveOptions options_;
  solvers::SolverOptions solver_options_;
  transcriptions::Mesh mesh_;
  std::unique_ptr<transcriptions::TranscribedNlp> nlp_;
  solvers::SolverResult solver_result_;
  std::optional<solvers::SolverResult> warm_start_;
  Trajectory trajectory_;
  VerificationReport verification_;
  Verdict verdict_;
  double violation_problem_units_ = 0.0;
  int total_iterations_ = 0;
  std::vector<DerivedValue> derived_;
  SolveTimes times_;
  std::vector<MeshIteration> mesh_history_;
  std::vector<double> interval_errors_;
  int kept_iteration_ = 0;
  std::string refinement_note_;
};

}  // namespace ocplab
