#include "ocplab/solve/multiphase_solve.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "ocplab/core/error.h"
#include "ocplab/core/seconds_since.h"
#include "ocplab/solve/kept_solve.h"
#include "ocplab/solve/solve.h"
#include "ocplab/solve/solver_defaults.h"
#include "ocplab/solve/warm_start.h"
#include "ocplab/solve/trajectory_guess.h"

namespace ocplab {
namespace {

/// Throws InvalidInput (CheckSizeFits) when the phases' NLP blocks together would not fit:
/// the sum of their estimates (the linkage, event and jump rows, a few per junction, left out).
void CheckPhasesFit(const MultiPhaseProblem& problem, const SolveOptions& options,
                    const std::vector<transcriptions::PhaseTranscription>& phases) {
  transcriptions::NlpSizeEstimate sum;
  int intervals = 0;
  for (int k = 0; k < problem.num_phases(); ++k) {
    const transcriptions::NlpSizeEstimate phase =
        phases[k].transcription->EstimateSize(problem.phase(k).dimensions(), phases[k].mesh);
    sum.variables += phase.variables;
    sum.constraints += phase.constraints;
    sum.jacobian_nonzeros += phase.jacobian_nonzeros;
    sum.hessian_nonzeros += phase.hessian_nonzeros;
    sum.factor_bytes += phase.factor_bytes;
    intervals += phases[k].mesh.intervals();
  }
  CheckSizeFits(sum, options,
                std::to_string(problem.num_phases()) + " phases, " + std::to_string(intervals) +
                    " intervals in all");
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
  std::vector<transcriptions::PhaseTranscription> first;
  for (int k = 0; k < count; ++k) {
    first.push_back(Phase(k));
    first.back().mesh.Validate(first.back().transcription->minimum_degree(),
                               first.back().transcription->maximum_degree());
  }
  solve.verdict.Validate();
  CheckPhasesFit(problem, solve, first);
}

std::vector<double> MultiPhaseSolveResult::Jump(int j) const {
  const JumpRecord& record = problem_->jumps()[j];
  const auto first = globals_.begin() + record.first_global;
  return std::vector<double>(first, first + record.jump.components.size());
}

/// The loop of SolveMultiPhase, filling MultiPhaseSolveResults (whose members it may set).
class MultiPhaseSolveRun {
 public:
  MultiPhaseSolveRun(std::shared_ptr<const MultiPhaseProblem> problem,
                     const MultiPhaseSolveOptions& options)
      : problem_(std::move(problem)), options_(options) {}

  MultiPhaseSolveResult Run() && {
    const MultiPhaseProblem& problem = *problem_;
    std::vector<transcriptions::PhaseTranscription> phases;
    for (int k = 0; k < problem.num_phases(); ++k) phases.push_back(options_.Phase(k));
    const auto loop_start = std::chrono::steady_clock::now();
    KeptSolve<MultiPhaseSolveResult> kept_solve;  // solve/kept_solve.h
    std::vector<InitialGuess> previous;  // the last solve's, which starts the next one
    std::vector<double> previous_globals;
    std::vector<MultiPhaseMeshIteration> history;
    int total_iterations = 0;
    std::string note;
    for (int iteration = 0;; ++iteration) {
      const auto start = std::chrono::steady_clock::now();
      MultiPhaseSolveResult attempt = SolveOn(phases, previous, previous_globals);
      total_iterations += attempt.solver_result_.iterations;
      if (!options_.solve.refinement) {
        attempt.total_iterations_ = total_iterations;
        return attempt;
      }
      const MeshRefinementOptions& refinement = *options_.solve.refinement;
      attempt.kept_iteration_ = iteration;
      MultiPhaseMeshIteration step;
      step.iteration = iteration;
      bool below_tolerance = true;
      for (int k = 0; k < problem.num_phases(); ++k) {
        PhaseSolution& phase = attempt.phases_[k];
        phase.interval_errors =
            EstimateIntervalErrors(problem.phase(k), phase.trajectory, phases[k].mesh);
        const double error =
            *std::max_element(phase.interval_errors.begin(), phase.interval_errors.end());
        step.intervals.push_back(phases[k].mesh.intervals());
        step.estimated_errors.push_back(error);
      }
      const MeshRefinementOptions step_refinement = StepRefinement(
          refinement, *std::max_element(step.estimated_errors.begin(), step.estimated_errors.end()),
          attempt.verification_.max_relative_state_error, options_.solve.verdict.tolerance);
      for (double error : step.estimated_errors) {
        below_tolerance = below_tolerance && error < step_refinement.tolerance;
      }
      step.objective = attempt.objective();
      step.status = std::string(solvers::ToString(attempt.solver_result_.status));
      step.solver_iterations = attempt.solver_result_.iterations;
      step.verification_error = attempt.verification_.max_relative_state_error;
      step.verified = attempt.verdict_.verified;
      step.seconds = SecondsSince(start);
      history.push_back(step);
      const bool converged = attempt.verdict_.converged;
      previous.clear();
      for (const PhaseSolution& phase : attempt.phases_) previous.push_back(GuessFrom(phase.trajectory));
      previous_globals = attempt.globals_;
      std::vector<std::vector<double>> interval_errors;
      for (const PhaseSolution& phase : attempt.phases_) interval_errors.push_back(phase.interval_errors);
      kept_solve.Offer(std::move(attempt), step.verified, converged, step.verification_error);
      const bool past_deadline =
          options_.solve.deadline && std::chrono::steady_clock::now() > *options_.solve.deadline;
      note = RefinementStop(iteration, converged, step.status, below_tolerance, past_deadline,
                            refinement);
      if (!note.empty()) break;
      std::vector<transcriptions::PhaseTranscription> next = phases;
      bool too_large = false;
      for (int k = 0; k < problem.num_phases(); ++k) {
        if (step.estimated_errors[k] < step_refinement.tolerance) continue;
        next[k].mesh = RefineMesh(phases[k].mesh, interval_errors[k],
                                  phases[k].transcription->order(), step_refinement);
        too_large = too_large || next[k].mesh.intervals() > refinement.max_intervals;
      }
      if (too_large) {
        note = "the next mesh would exceed " + std::to_string(refinement.max_intervals) +
               " intervals in a phase";
        break;
      }
      phases = std::move(next);
    }
    return std::move(kept_solve).Take(std::move(history), total_iterations, note,
                                      SecondsSince(loop_start));
  }

 private:
  /// Transcribes every phase (started from `previous` and `previous_globals` when `previous`
  /// is not empty), solves, recovers, verifies and judges.
  MultiPhaseSolveResult SolveOn(const std::vector<transcriptions::PhaseTranscription>& phases,
                                const std::vector<InitialGuess>& previous,
                                const std::vector<double>& previous_globals) {
    const MultiPhaseProblem& problem = *problem_;
    MultiPhaseSolveResult result;
    result.problem_ = problem_;
    result.options_ = options_;
    const MultiPhaseSolveOptions& options = result.options_;
    CheckPhasesFit(problem, options_.solve, phases);
    const auto start = std::chrono::steady_clock::now();
    result.nlp_ = std::make_unique<transcriptions::MultiPhaseProgram>(problem, phases);
    if (!previous.empty()) result.nlp_->StartFrom(previous, previous_globals);
    result.times_.transcription = SecondsSince(start);

    // The family defaults first, then the user's options (a later entry wins); the solver
    // and the warm start share what is left of the deadline.
    solvers::SolverOptions solver_options = options.solve.solver_options;
    solver_options.specific = DefaultMultiPhaseSolverOptions(*options.solve.solver);
    solver_options.specific.insert(solver_options.specific.end(),
                                   options.solve.solver_options.specific.begin(),
                                   options.solve.solver_options.specific.end());
    result.solver_options_ = solver_options;
    if (options.solve.deadline) {
      const double remaining = std::chrono::duration<double>(
                                   *options.solve.deadline - std::chrono::steady_clock::now())
                                   .count();
      solver_options.max_seconds = std::min(solver_options.max_seconds, remaining);
    }
    if (options.solve.feasibility_warm_start && solver_options.max_seconds > 0.0) {
      result.warm_start_ = FeasibilityWarmStart(*result.nlp_, solver_options);
      result.times_.warm_start = result.warm_start_->times.total;
    }
    if (solver_options.max_seconds > 0.0) {
      result.solver_result_ = options.solve.solver->Solve(*result.nlp_, solver_options);
    } else {
      result.solver_result_.status = solvers::SolverStatus::kTimeLimit;
      result.solver_result_.message = "the time limit passed before the solver finished";
      result.solver_result_.x = result.nlp_->initial_point();
    }

    const auto verify_start = std::chrono::steady_clock::now();
    const solvers::SolverResult& solved = result.solver_result_;
    const std::vector<Trajectory> trajectories =
        result.nlp_->Recover(AsSpan(solved.x), AsSpan(solved.constraint_multipliers));
    result.globals_ = result.nlp_->Globals(AsSpan(solved.x));
    for (int k = 0; k < problem.num_phases(); ++k) {
      PhaseSolution phase;
      phase.name = problem.phase_name(k);
      phase.transcription = phases[k].transcription->specification();
      phase.mesh = phases[k].mesh;
      phase.trajectory = trajectories[k];
      phase.derived = problem.phase(k).Derived(trajectories[k]);
      phase.variables = result.nlp_->phase(k).num_variables();
      phase.constraints = result.nlp_->phase(k).num_constraints();
      result.phases_.push_back(std::move(phase));
    }
    VerificationOptions verification = options.solve.verification;
    if (options.solve.deadline) verification.deadline = options.solve.deadline;
    result.verification_ = VerifyMultiPhase(problem, trajectories, result.globals_, verification);
    if (problem.derived) result.derived_ = problem.derived(trajectories, result.globals_);
    result.verdict_ = JudgeMultiPhase(problem, result.solver_result_.status,
                                      result.verification_, options.solve.verdict);
    result.times_.verification = SecondsSince(verify_start);
    return result;
  }

  std::shared_ptr<const MultiPhaseProblem> problem_;
  MultiPhaseSolveOptions options_;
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
