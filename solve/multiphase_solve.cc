#include "ocplab/solve/multiphase_solve.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "ocplab/core/error.h"
#include "ocplab/solve/solve.h"
#include "ocplab/solve/solver_defaults.h"
#include "ocplab/solve/trajectory_guess.h"
#include "ocplab/solvers/ceres_solver.h"

namespace ocplab {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

transcriptions::PhaseTranscription MultiPhaseSolveOptions::Phase(int k) const {
  const PhaseSolveOptions own = phases.empty() ? PhaseSolveOptions{} : phases[k];
  transcriptions::PhaseTranscription phase;
  phase.transcription = own.transcription ? own.transcription : solve.transcription;
  if (own.mesh) {
    phase.mesh = *own.mesh;
  } else if (!own.transcription && own.nodes == 0 && own.segments == 0 && solve.mesh) {
    phase.mesh = *solve.mesh;
  } else {
    // A phase's own local method takes one segment unless the phase says otherwise.
    const int segments =
        own.segments > 0                                                   ? own.segments
        : own.transcription && own.transcription->minimum_degree() == 0 ? 1
                                                                          : solve.segments;
    phase.mesh =
        phase.transcription->DefaultMesh(own.nodes > 0 ? own.nodes : solve.nodes, segments);
  }
  return phase;
}

void MultiPhaseSolveOptions::Validate(const MultiPhaseProblem& problem) const {
  problem.Validate();
  if (!solve.transcription) throw InvalidInput("transcription", "none", "a transcription");
  if (!solve.solver) throw InvalidInput("solver", "none", "a solver");
  solve.solver_options.Validate();
  if (solve.refinement) solve.refinement->Validate();
  const int count = problem.num_phases();
  if (!phases.empty() && static_cast<int>(phases.size()) != count) {
    throw InvalidInput("phase options", std::to_string(phases.size()) + " entries",
                       "none or " + std::to_string(count) + ", one per phase of " +
                           problem.name());
  }
  for (const PhaseSolveOptions& phase : phases) {
    if (phase.nodes < 0 || phase.segments < 0) {
      throw InvalidInput("phase nodes and segments",
                         std::to_string(phase.nodes) + " and " + std::to_string(phase.segments),
                         "integers >= 0 (0: the common value)");
    }
  }
  for (int k = 0; k < count; ++k) {
    const transcriptions::PhaseTranscription phase = Phase(k);
    phase.mesh.Validate(phase.transcription->minimum_degree(),
                        phase.transcription->maximum_degree());
    SolveOptions own = solve;
    own.transcription = phase.transcription;
    CheckMeshFits(problem.phase(k), own, phase.mesh);  // each phase's NLP block
  }
  solve.verdict.Validate();
}

std::vector<double> MultiPhaseSolveResult::Jump(int j) const {
  const JumpRecord& record = problem_->jumps()[j];
  const auto first = globals_.begin() + record.first_global;
  return std::vector<double>(first, first + record.jump.components.size());
}

/// The loop of SolveMultiPhase, filling a MultiPhaseSolveResult.
class MultiPhaseSolveRun {
 public:
  MultiPhaseSolveRun(std::shared_ptr<const MultiPhaseProblem> problem,
                     const MultiPhaseSolveOptions& options) {
    result_.problem_ = std::move(problem);
    result_.options_ = options;
  }

  MultiPhaseSolveResult Run() && {
    const MultiPhaseSolveOptions& options = result_.options_;
    const MultiPhaseProblem& problem = *result_.problem_;
    std::vector<transcriptions::PhaseTranscription> phases;
    for (int k = 0; k < problem.num_phases(); ++k) phases.push_back(options.Phase(k));
    const auto loop_start = std::chrono::steady_clock::now();
    for (int iteration = 0;; ++iteration) {
      const auto start = std::chrono::steady_clock::now();
      SolveOn(phases, iteration > 0);
      if (!options.solve.refinement) break;
      const MeshRefinementOptions& refinement = *options.solve.refinement;
      MultiPhaseMeshIteration step;
      step.iteration = iteration;
      bool converged = true;
      for (int k = 0; k < problem.num_phases(); ++k) {
        PhaseSolution& phase = result_.phases_[k];
        phase.interval_errors =
            EstimateIntervalErrors(problem.phase(k), phase.trajectory, phases[k].mesh);
        const double error =
            *std::max_element(phase.interval_errors.begin(), phase.interval_errors.end());
        step.intervals.push_back(phases[k].mesh.intervals());
        step.estimated_errors.push_back(error);
        converged = converged && error < refinement.tolerance;
      }
      step.objective = result_.objective();
      step.status = std::string(solvers::ToString(result_.solver_result_.status));
      step.solver_iterations = result_.solver_result_.iterations;
      step.seconds = SecondsSince(start);
      result_.mesh_history_.push_back(step);
      const bool past_deadline =
          options.solve.deadline && std::chrono::steady_clock::now() > *options.solve.deadline;
      if (!solvers::IsSuccess(result_.solver_result_.status) || converged || past_deadline ||
          iteration >= refinement.max_iterations) {
        break;
      }
      bool too_large = false;
      std::vector<transcriptions::PhaseTranscription> next = phases;
      for (int k = 0; k < problem.num_phases(); ++k) {
        if (step.estimated_errors[k] < refinement.tolerance) continue;
        next[k].mesh = RefineMesh(phases[k].mesh, result_.phases_[k].interval_errors,
                                  phases[k].transcription->order(), refinement);
        too_large = too_large || next[k].mesh.intervals() > refinement.max_intervals;
      }
      if (too_large) break;
      phases = std::move(next);
    }
    result_.times_.refinement = options.solve.refinement ? SecondsSince(loop_start) : 0.0;
    return std::move(result_);
  }

 private:
  /// Transcribes every phase (started from the previous solution when `warm`), solves,
  /// recovers, verifies.
  void SolveOn(const std::vector<transcriptions::PhaseTranscription>& phases, bool warm) {
    const MultiPhaseSolveOptions& options = result_.options_;
    const MultiPhaseProblem& problem = *result_.problem_;
    const auto start = std::chrono::steady_clock::now();
    std::vector<InitialGuess> guesses;
    for (const PhaseSolution& phase : result_.phases_) guesses.push_back(GuessFrom(phase.trajectory));
    result_.nlp_.reset();
    result_.nlp_ = std::make_unique<transcriptions::MultiPhaseProgram>(problem, phases);
    if (warm) result_.nlp_->StartFrom(guesses, result_.globals_);
    result_.times_.transcription = SecondsSince(start);

    result_.warm_start_.reset();
    result_.times_.warm_start = 0.0;
    // The family defaults first, then the user's options (a later entry wins); the solver
    // and the warm start share what is left of the deadline.
    solvers::SolverOptions solver_options = options.solve.solver_options;
    solver_options.specific = DefaultSolverOptions(phases, *options.solve.solver);
    solver_options.specific.insert(solver_options.specific.end(),
                                   options.solve.solver_options.specific.begin(),
                                   options.solve.solver_options.specific.end());
    result_.solver_options_ = solver_options;
    if (options.solve.deadline) {
      const double remaining = std::chrono::duration<double>(
                                   *options.solve.deadline - std::chrono::steady_clock::now())
                                   .count();
      solver_options.max_seconds = std::min(solver_options.max_seconds, remaining);
    }
    if (options.solve.feasibility_warm_start && solver_options.max_seconds > 0.0) {
      solvers::SolverOptions feasibility = solver_options;
      feasibility.specific.clear();  // the options of `solver`'s own are not Ceres'
      result_.warm_start_ = solvers::CeresSolver().Solve(*result_.nlp_, feasibility);
      result_.nlp_->SetInitialPoint(result_.warm_start_->x);
      result_.times_.warm_start = result_.warm_start_->times.total;
      solver_options.max_seconds -= result_.times_.warm_start;
    }
    if (solver_options.max_seconds > 0.0) {
      result_.solver_result_ = options.solve.solver->Solve(*result_.nlp_, solver_options);
    } else {
      result_.solver_result_ = {};
      result_.solver_result_.status = solvers::SolverStatus::kTimeLimit;
      result_.solver_result_.message = "the time limit passed before the solver finished";
      result_.solver_result_.x = result_.nlp_->initial_point();
    }

    const auto verify_start = std::chrono::steady_clock::now();
    const solvers::SolverResult& solved = result_.solver_result_;
    const std::vector<Trajectory> trajectories =
        result_.nlp_->Recover(AsSpan(solved.x), AsSpan(solved.constraint_multipliers));
    result_.globals_ = result_.nlp_->Globals(AsSpan(solved.x));
    result_.phases_.clear();
    for (int k = 0; k < problem.num_phases(); ++k) {
      PhaseSolution phase;
      phase.name = problem.phase_name(k);
      phase.transcription = phases[k].transcription->specification();
      phase.mesh = phases[k].mesh;
      phase.trajectory = trajectories[k];
      phase.derived = problem.phase(k).Derived(trajectories[k]);
      phase.variables = result_.nlp_->phase(k).num_variables();
      phase.constraints = result_.nlp_->phase(k).num_constraints();
      result_.phases_.push_back(std::move(phase));
    }
    VerificationOptions verification = options.solve.verification;
    if (options.solve.deadline) verification.deadline = options.solve.deadline;
    result_.verification_ = VerifyMultiPhase(problem, trajectories, result_.globals_, verification);
    result_.derived_.clear();
    if (problem.derived) result_.derived_ = problem.derived(trajectories, result_.globals_);
    result_.verdict_ = JudgeMultiPhase(problem, result_.solver_result_.status,
                                       result_.verification_, options.solve.verdict);
    result_.times_.verification = SecondsSince(verify_start);
  }

  MultiPhaseSolveResult result_;
};

Verdict JudgeMultiPhase(const MultiPhaseProblem& problem, solvers::SolverStatus status,
                        const MultiPhaseVerification& verification,
                        const VerdictOptions& options) {
  // One report over all phases: every state named by its phase, every junction a state.
  VerificationReport all;
  all.max_relative_state_error = verification.max_relative_state_error;
  all.max_path_violation = verification.max_path_violation;
  all.max_boundary_violation = verification.max_boundary_violation;
  double worst = -1.0;
  for (size_t k = 0; k < verification.phases.size(); ++k) {
    const VerificationReport& phase = verification.phases[k];
    all.complete = all.complete && phase.complete;
    if (!phase.complete) all.stopped_at = phase.stopped_at;
    for (StateError error : phase.state_errors) {
      error.name = problem.phase_name(static_cast<int>(k)) + "." + error.name;
      all.state_errors.push_back(error);
    }
  }
  for (const LinkageCheck& linkage : verification.linkages) {
    StateError junction;
    junction.name = "junction " + linkage.name;
    junction.error = linkage.junction_error;
    all.state_errors.push_back(junction);
  }
  for (size_t i = 0; i < all.state_errors.size(); ++i) {
    if (all.state_errors[i].error > worst) {
      worst = all.state_errors[i].error;
      all.worst_state = static_cast<int>(i);
    }
  }
  return JudgeSolution(status, all, options);
}

MultiPhaseSolveResult SolveMultiPhase(std::shared_ptr<const MultiPhaseProblem> problem,
                                      const MultiPhaseSolveOptions& options) {
  if (!problem) throw InvalidInput("problem", "none", "a multi-phase problem");
  options.Validate(*problem);
  return MultiPhaseSolveRun(std::move(problem), options).Run();
}

}  // namespace ocplab
