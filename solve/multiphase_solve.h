// SolveMultiPhase(problem, options): the solve loop of ocplab::Solve (solve/solve.h) for a
// multi-phase problem (core/multiphase_problem.h).  Each phase is transcribed by its own
// method on its own mesh (transcriptions/multiphase_program.h), the whole NLP solved at once,
// the phases recovered (with costates), verified phase by phase and as a chain through the
// linkages with the jumps applied (solve/multiphase_verification.h), and, with mesh
// refinement, every phase whose estimated error exceeds the tolerance refined on its own
// (solve/mesh_refinement.h) and the whole re-solved from the previous solution; the result is
// the solve Solve would keep (the latest verified one, else the converged one with the least
// verification error, else the last).
//
//   ocplab::MultiPhaseSolveOptions options;               // Hermite-Simpson, 100 intervals, Ipopt
//   options.solve.nodes = 20;
//   options.phases = {{lgr, 10, 2}, {}, {}, {hermite_simpson, 40}};   // or empty: all alike
//   const ocplab::MultiPhaseSolveResult result = ocplab::SolveMultiPhase(problem, options);
//   result.objective(); result.phases()[k].trajectory; result.verdict().verified;
//
// The verdict is the single-phase one (solve/verdict.h, with `solve.verdict`'s tolerance and
// acceptance) over all phases: `verified` when the solver converged, the largest relative
// state error of every state of every phase and of every junction, the path violation at the
// nodes of every phase, the phases' boundary violations and the linkages' and events'
// violations (in their NLP row scaling) are all at most the tolerance, and every phase was
// verified to its end; the interpolation overshoot between nodes is reported, not judged.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ocplab/core/multiphase_problem.h"
#include "ocplab/core/trajectory.h"
#include "ocplab/solve/mesh_refinement.h"
#include "ocplab/solve/multiphase_verification.h"
#include "ocplab/solve/solve_options.h"
#include "ocplab/solve/verdict.h"
#include "ocplab/solvers/solver.h"
#include "ocplab/transcriptions/multiphase_program.h"

namespace ocplab {

template <typename Result>
class KeptSolve;  // solve/kept_solve.h

/// One phase's method and mesh; unset fields take MultiPhaseSolveOptions::solve's.
struct PhaseSolveOptions {
  std::shared_ptr<const transcriptions::Transcription> transcription{};  ///< Null: the common one.
  int nodes = 0;     ///< 0: the common `nodes`.
  int segments = 0;  ///< 0: the common `segments`.
  std::optional<transcriptions::Mesh> mesh{};  ///< Set: this mesh.
};

struct MultiPhaseSolveOptions {
  /// Method, mesh size, solver, solver options, warm start, refinement and verification
  /// options for every phase (its `mesh` applies to every phase when set).
  SolveOptions solve;
  /// Empty, or one entry per phase that overrides `solve`'s method and mesh.
  std::vector<PhaseSolveOptions> phases;

  /// Phase k's method and first mesh.
  transcriptions::PhaseTranscription Phase(int k) const;
  /// Throws InvalidInput naming the first field that cannot be used: SolveOptions::Validate,
  /// `phases` with neither 0 nor problem.num_phases() entries, a mesh a phase's method
  /// rejects, verdict options out of range, then (field "mesh") an NLP whose phases together
  /// would not fit in memory (CheckSizeFits on the sum of their estimates).
  void Validate(const MultiPhaseProblem& problem) const;
};

/// One phase of the solution.
struct PhaseSolution {
  std::string name;
  std::string transcription;  ///< Its specification.
  transcriptions::Mesh mesh;  ///< The final mesh.
  Trajectory trajectory;      ///< With costates where the method estimates them.
  std::vector<DerivedValue> derived;
  std::vector<double> interval_errors;  ///< With refinement: the final estimates e_k.
  int variables = 0, constraints = 0;   ///< Its block of the NLP.
};

/// One solve of the refinement loop.
struct MultiPhaseMeshIteration {
  int iteration = 0;
  std::vector<int> intervals;          ///< Per phase.
  std::vector<double> estimated_errors;  ///< Per phase, max_k e_k.
  double objective = 0.0;
  std::string status;
  int solver_iterations = 0;
  double verification_error = 0.0;  ///< MultiPhaseVerification::max_relative_state_error.
  bool verified = false;            ///< Verdict::verified.
  double seconds = 0.0;
};

/// Seconds by phase of the work (with refinement, of the final solve; `refinement` the loop).
struct MultiPhaseSolveTimes {
  double transcription = 0.0;
  double warm_start = 0.0;
  double verification = 0.0;
  double refinement = 0.0;
};

class MultiPhaseSolveResult {
 public:
  const MultiPhaseProblem& problem() const { return *problem_; }
  const MultiPhaseSolveOptions& options() const { return options_; }
  const solvers::SolverResult& solver_result() const { return solver_result_; }
  /// The solver options of the final solve: options().solve.solver_options with the family
  /// defaults (solve/solver_defaults.h) before the user's options.
  const solvers::SolverOptions& solver_options() const { return solver_options_; }
  solvers::SolverStatus status() const { return solver_result_.status; }
  /// The objective in the problem's units (the NLP's times the objective scale).
  double objective() const { return solver_result_.objective * problem_->objective_scale; }
  bool objective_minimised() const {
    return options_.solve.solver->capabilities().minimises_objective;
  }
  const transcriptions::MultiPhaseProgram& nlp() const { return *nlp_; }
  const std::vector<PhaseSolution>& phases() const { return phases_; }
  /// Physical values of the global variables (MultiPhaseProblem::globals()).
  const std::vector<double>& globals() const { return globals_; }
  /// Components of jump `j` (MultiPhaseProblem::jumps()).
  std::vector<double> Jump(int j) const;
  /// The value of static parameter `s`.
  double Static(int s) const { return globals_[problem_->statics()[s]]; }
  const MultiPhaseVerification& verification() const { return verification_; }
  /// Whether the solution is verified over all phases (the header comment), and why.
  const Verdict& verdict() const { return verdict_; }
  /// The problem's derived values (MultiPhaseProblem::derived), then each phase's.
  const std::vector<DerivedValue>& derived() const { return derived_; }
  const std::optional<solvers::SolverResult>& warm_start_result() const { return warm_start_; }
  const MultiPhaseSolveTimes& times() const { return times_; }
  /// Every solve of the refinement loop (empty without refinement).
  const std::vector<MultiPhaseMeshIteration>& mesh_history() const { return mesh_history_; }
  /// With refinement, the solve this result is (as in Solve: the latest verified one, else
  /// the converged one with the least verification error, else the last); 0 without.
  int kept_iteration() const { return kept_iteration_; }
  /// Solver iterations summed over every solve of the refinement loop.
  int total_iterations() const { return total_iterations_; }
  /// Why the refinement stopped, and which solve it kept when not the last (empty without).
  const std::string& refinement_note() const { return refinement_note_; }

 private:
  friend class MultiPhaseSolveRun;
  template <typename Result>
  friend class KeptSolve;

  std::shared_ptr<const MultiPhaseProblem> problem_;
  MultiPhaseSolveOptions options_;
  std::unique_ptr<transcriptions::MultiPhaseProgram> nlp_;
  solvers::SolverResult solver_result_;
  solvers::SolverOptions solver_options_;
  std::optional<solvers::SolverResult> warm_start_;
  std::vector<PhaseSolution> phases_;
  std::vector<double> globals_;
  MultiPhaseVerification verification_;
  Verdict verdict_;
  std::vector<DerivedValue> derived_;
  MultiPhaseSolveTimes times_;
  std::vector<MultiPhaseMeshIteration> mesh_history_;
  int kept_iteration_ = 0;
  int total_iterations_ = 0;
  std::string refinement_note_;
};

/// The verdict over all phases of `verification` for a solve that ended with `status`.
Verdict JudgeMultiPhase(const MultiPhaseProblem& problem, solvers::SolverStatus status,
                        const MultiPhaseVerification& verification, const VerdictOptions& options);

/// Solves `problem` as `options` say.  Invalid options throw InvalidInput before any work; a
/// solver failure is a status in the result, never an exception.
MultiPhaseSolveResult SolveMultiPhase(std::shared_ptr<const MultiPhaseProblem> problem,
                                      const MultiPhaseSolveOptions& options = {});

}  // namespace ocplab
