#include "ocplab/solve/solve.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>

#include "ocplab/core/error.h"
#include "ocplab/solve/trajectory_guess.h"
#include "ocplab/solvers/ceres_solver.h"
#include "ocplab/solvers/ipopt_solver.h"
#include "ocplab/transcriptions/hermite_simpson.h"

namespace ocplab {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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
  InitialMesh().Validate(transcription->minimum_degree());
  solver_options.Validate();
  if (refinement) refinement->Validate();
}

/// The loop of Solve, filling a SolveResult (whose members it may set).
class SolveRun {
 public:
  SolveRun(std::shared_ptr<const Problem> problem, const SolveOptions& options) {
    result_.problem_ = std::move(problem);
    result_.options_ = options;
  }

  SolveResult Run() && {
    const SolveOptions& options = result_.options_;
    transcriptions::Mesh mesh = options.InitialMesh();
    const auto loop_start = std::chrono::steady_clock::now();
    for (int iteration = 0;; ++iteration) {
      const auto start = std::chrono::steady_clock::now();
      const std::optional<Trajectory> previous =
          iteration == 0 ? std::nullopt : std::optional<Trajectory>(result_.trajectory_);
      SolveOnMesh(mesh, previous ? &*previous : nullptr);
      if (!options.refinement) return std::move(result_);
      const MeshRefinementOptions& refinement = *options.refinement;
      result_.interval_errors_ =
          EstimateIntervalErrors(*result_.problem_, result_.trajectory_, mesh);
      MeshIteration step;
      step.iteration = iteration;
      step.intervals = mesh.intervals();
      step.nodes = static_cast<int>(result_.trajectory_.nodes.times.size());
      step.estimated_error =
          *std::max_element(result_.interval_errors_.begin(), result_.interval_errors_.end());
      step.objective = result_.solver_result_.objective;
      step.status = std::string(solvers::ToString(result_.solver_result_.status));
      step.solver_iterations = result_.solver_result_.iterations;
      step.seconds = SecondsSince(start);
      result_.mesh_history_.push_back(step);
      if (!solvers::IsSuccess(result_.solver_result_.status) ||
          step.estimated_error < refinement.tolerance ||
          iteration >= refinement.max_iterations) {
        break;
      }
      transcriptions::Mesh next = RefineMesh(mesh, result_.interval_errors_,
                                             options.transcription->order(), refinement);
      if (next.intervals() > refinement.max_intervals) break;
      mesh = std::move(next);
    }
    result_.times_.refinement = SecondsSince(loop_start);
    return std::move(result_);
  }

 private:
  /// Transcribes on `mesh` (started from `previous` when not null), solves, recovers and
  /// verifies.
  void SolveOnMesh(const transcriptions::Mesh& mesh, const Trajectory* previous) {
    const SolveOptions& options = result_.options_;
    const auto start = std::chrono::steady_clock::now();
    result_.nlp_.reset();  // refers to the problem only; released before the next is built
    result_.nlp_ = options.transcription->Transcribe(*result_.problem_, mesh);
    if (previous) result_.nlp_->StartFrom(GuessFrom(*previous));
    result_.mesh_ = mesh;
    result_.times_.transcription = SecondsSince(start);

    result_.warm_start_.reset();
    result_.times_.warm_start = 0.0;
    if (options.feasibility_warm_start) {
      // The feasible point (or Ceres' best point if it stopped early) starts the solver.
      result_.warm_start_ = solvers::CeresSolver().Solve(*result_.nlp_, options.solver_options);
      result_.nlp_->SetInitialPoint(result_.warm_start_->x);
      result_.times_.warm_start = result_.warm_start_->times.total;
    }
    result_.solver_result_ = options.solver->Solve(*result_.nlp_, options.solver_options);
    const auto verify_start = std::chrono::steady_clock::now();
    result_.trajectory_ = result_.nlp_->Recover(
        AsSpan(result_.solver_result_.x), AsSpan(result_.solver_result_.constraint_multipliers));
    result_.verification_ = Verify(*result_.problem_, result_.trajectory_, options.verification);
    result_.derived_ = result_.problem_->Derived(result_.trajectory_);
    result_.times_.verification = SecondsSince(verify_start);
  }

  SolveResult result_;
};

SolveResult Solve(std::shared_ptr<const Problem> problem, const SolveOptions& options) {
  if (!problem) throw InvalidInput("problem", "none", "a problem");
  options.Validate();
  return SolveRun(std::move(problem), options).Run();
}

}  // namespace ocplab
