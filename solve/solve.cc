#include "ocplab/solve/solve.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "ocplab/core/error.h"
#include "ocplab/core/seconds_since.h"
#include "ocplab/solve/kept_solve.h"
#include "ocplab/solve/solver_defaults.h"
#include "ocplab/solve/warm_start.h"
#include "ocplab/solve/trajectory_guess.h"
#include "ocplab/solvers/ipopt_solver.h"
#include "ocplab/transcriptions/hermite_simpson.h"

namespace ocplab {
namespace {

/// Physical memory, or the address-space limit of the process when lower [bytes].
double AvailableMemoryBytes() {
  double bytes = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * sysconf(_SC_PAGESIZE);
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    bytes = std::min(bytes, static_cast<double>(limit.rlim_cur));
  }
  return bytes;
}

/// Largest violation of the constraints and variable bounds of `nlp` at x, in the problem's
/// units (NaN when the NLP cannot be evaluated there).
double ProblemUnitsViolation(const transcriptions::TranscribedNlp& nlp,
                             const Eigen::VectorXd& x) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (x.size() != nlp.num_variables()) return nan;
  auto work = nlp.MakeWorkspace();
  Eigen::VectorXd c(nlp.num_constraints());
  if (!nlp.Constraints(AsSpan(x), *work, AsSpan(c))) return nan;
  double violation = 0.0;
  for (int i = 0; i < nlp.num_variables(); ++i) {
    violation = std::max({violation, (nlp.variable_lower()[i] - x[i]) * nlp.variable_scales()[i],
                          (x[i] - nlp.variable_upper()[i]) * nlp.variable_scales()[i]});
  }
  for (int r = 0; r < nlp.num_constraints(); ++r) {
    const double scale = nlp.constraint_scales()[r];
    violation = std::max({violation, (nlp.constraint_lower()[r] - c[r]) / scale,
                          (c[r] - nlp.constraint_upper()[r]) / scale});
  }
  return violation;
}

std::string Brief(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", value);
  return buffer;
}

}  // namespace

SolveOptions::SolveOptions()
    : transcription(std::make_shared<transcriptions::HermiteSimpson>()),
      solver(std::make_shared<solvers::IpoptSolver>()) {}

transcriptions::Mesh SolveOptions::InitialMesh() const {
  return mesh ? *mesh : transcription->DefaultMesh(nodes, segments);
}

void SolveOptions::Validate() const {
  if (!transcription) throw InvalidInput("transcription", "none", "a transcription");
  if (!solver) throw InvalidInput("solver", "none", "a solver");
  InitialMesh().Validate(transcription->minimum_degree(), transcription->maximum_degree());
  if (guess && !guess->at) throw InvalidInput("guess", "missing", "a function of time");
  solver->ValidateOptions(solver_options);
  if (refinement) refinement->Validate();
  verdict.Validate();
  if (!(memory_limit_bytes >= 0.0)) {
    throw InvalidInput("memory_limit_bytes", FormatNumber(memory_limit_bytes), ">= 0");
  }
}

void CheckSizeFits(const transcriptions::NlpSizeEstimate& size, const SolveOptions& options,
                   const std::string& mesh) {
  const double limit =
      options.memory_limit_bytes > 0.0 ? options.memory_limit_bytes : AvailableMemoryBytes();
  if (size.memory_bytes() > limit) {
    throw InvalidInput("mesh", mesh,
                       "an NLP that fits in " + Brief(limit / 1e9) +
                           " GB of memory; this one would have " + size.Describe());
  }
}

void CheckMeshFits(const Problem& problem, const SolveOptions& options,
                   const transcriptions::Mesh& mesh) {
  std::string value = options.transcription->specification() + ", " +
                      std::to_string(mesh.intervals()) + " intervals";
  if (!mesh.degrees.empty()) {
    value += " of up to " +
             std::to_string(*std::max_element(mesh.degrees.begin(), mesh.degrees.end())) +
             " nodes";
  }
  CheckSizeFits(options.transcription->EstimateSize(problem.dimensions(), mesh), options, value);
}

void CheckNlpFits(const Problem& problem, const SolveOptions& options) {
  options.Validate();
  CheckMeshFits(problem, options, options.InitialMesh());
}

/// The loop of Solve, filling SolveResults (whose members it may set).
class SolveRun {
 public:
  SolveRun(std::shared_ptr<const Problem> problem, const SolveOptions& options)
      : problem_(std::move(problem)), options_(options) {}

  SolveResult Run() && {
    transcriptions::Mesh mesh = options_.InitialMesh();
    const auto loop_start = std::chrono::steady_clock::now();
    KeptSolve<SolveResult> kept_solve;  // solve/kept_solve.h
    std::optional<Trajectory> previous;  // the last solve's, which starts the next one
    std::vector<MeshIteration> history;
    int total_iterations = 0;
    std::string note;
    for (int iteration = 0;; ++iteration) {
      const auto start = std::chrono::steady_clock::now();
      SolveResult attempt = SolveOnMesh(mesh, previous ? &*previous : nullptr);
      total_iterations += attempt.solver_result_.iterations;
      if (!options_.refinement) {
        attempt.total_iterations_ = total_iterations;
        return attempt;
      }
      const MeshRefinementOptions& refinement = *options_.refinement;
      attempt.interval_errors_ = EstimateIntervalErrors(*problem_, attempt.trajectory_, mesh);
      attempt.kept_iteration_ = iteration;
      MeshIteration step;
      step.iteration = iteration;
      step.intervals = mesh.intervals();
      step.nodes = static_cast<int>(attempt.trajectory_.nodes.times.size());
      step.estimated_error =
          *std::max_element(attempt.interval_errors_.begin(), attempt.interval_errors_.end());
      step.objective = attempt.solver_result_.objective;
      step.status = std::string(solvers::ToString(attempt.solver_result_.status));
      step.solver_iterations = attempt.solver_result_.iterations;
      step.verification_error = attempt.verification_.max_relative_state_error;
      step.verified = attempt.verdict_.verified;
      step.seconds = SecondsSince(start);
      history.push_back(step);
      const bool converged = attempt.verdict_.converged;
      previous = attempt.trajectory_;
      const std::vector<double> interval_errors = attempt.interval_errors_;
      kept_solve.Offer(std::move(attempt), step.verified, converged, step.verification_error);
      const MeshRefinementOptions step_refinement = StepRefinement(
          refinement, step.estimated_error, step.verification_error, options_.verdict.tolerance);
      note = RefinementStop(iteration, converged, step.status,
                            step.estimated_error < step_refinement.tolerance, PastDeadline(),
                            refinement);
      if (!note.empty()) break;
      transcriptions::Mesh next = RefineMesh(mesh, interval_errors,
                                             options_.transcription->order(), step_refinement);
      if (next.intervals() > refinement.max_intervals) {
        note = "the next mesh would exceed " + std::to_string(refinement.max_intervals) +
               " intervals";
        break;
      }
      mesh = std::move(next);
    }
    return std::move(kept_solve).Take(std::move(history), total_iterations, note,
                                      SecondsSince(loop_start));
  }

 private:
  bool PastDeadline() const {
    return options_.deadline && std::chrono::steady_clock::now() > *options_.deadline;
  }

  /// Transcribes on `mesh` (started from `previous` when not null), solves, recovers,
  /// verifies and judges.
  SolveResult SolveOnMesh(const transcriptions::Mesh& mesh, const Trajectory* previous) {
    CheckMeshFits(*problem_, options_, mesh);
    SolveResult result;
    result.problem_ = problem_;
    result.options_ = options_;
    const auto start = std::chrono::steady_clock::now();
    result.nlp_ = options_.transcription->Transcribe(*problem_, mesh);
    if (previous) {
      result.nlp_->StartFrom(GuessFrom(*previous));
    } else if (options_.guess) {
      result.nlp_->StartFrom(*options_.guess);
    }
    result.mesh_ = mesh;
    result.times_.transcription = SecondsSince(start);

    // The family defaults first, then the user's options (a later entry wins).
    solvers::SolverOptions solver_options = options_.solver_options;
    solver_options.specific = DefaultSolverOptions(*options_.transcription, mesh, *options_.solver);
    solver_options.specific.insert(solver_options.specific.end(),
                                   options_.solver_options.specific.begin(),
                                   options_.solver_options.specific.end());
    result.solver_options_ = solver_options;
    if (options_.deadline) {
      const double remaining = std::chrono::duration<double>(
                                   *options_.deadline - std::chrono::steady_clock::now())
                                   .count();
      solver_options.max_seconds = std::min(solver_options.max_seconds, remaining);
    }
    if (!(solver_options.max_seconds > 0.0)) {
      result.solver_result_.status = solvers::SolverStatus::kTimeLimit;
      result.solver_result_.message = "the time limit passed before the solver started";
      result.solver_result_.x = result.nlp_->initial_point();
    } else {
      if (options_.feasibility_warm_start) {
        result.warm_start_ = FeasibilityWarmStart(*result.nlp_, solver_options);
        result.times_.warm_start = result.warm_start_->times.total;
      }
      if (solver_options.max_seconds > 0.0) {
        result.solver_result_ = options_.solver->Solve(*result.nlp_, solver_options);
      } else {
        result.solver_result_.status = solvers::SolverStatus::kTimeLimit;
        result.solver_result_.message = "the time limit passed during the warm start";
        result.solver_result_.x = result.nlp_->initial_point();
      }
    }
    const auto verify_start = std::chrono::steady_clock::now();
    result.violation_problem_units_ = ProblemUnitsViolation(*result.nlp_, result.solver_result_.x);
    result.trajectory_ = result.nlp_->Recover(
        AsSpan(result.solver_result_.x), AsSpan(result.solver_result_.constraint_multipliers));
    VerificationOptions verification = options_.verification;
    if (options_.deadline) verification.deadline = options_.deadline;
    result.verification_ = Verify(*problem_, result.trajectory_, verification);
    result.verdict_ =
        JudgeSolution(result.solver_result_.status, result.verification_, options_.verdict);
    result.derived_ = problem_->Derived(result.trajectory_);
    result.times_.verification = SecondsSince(verify_start);
    return result;
  }

  std::shared_ptr<const Problem> problem_;
  SolveOptions options_;
};

SolveResult Solve(std::shared_ptr<const Problem> problem, const SolveOptions& options) {
  if (!problem) throw InvalidInput("problem", "none", "a problem");
  options.Validate();
  return SolveRun(std::move(problem), options).Run();
}

}  // namespace ocplab
