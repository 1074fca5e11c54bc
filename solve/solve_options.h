// What a solve is asked to do: the transcription and its mesh, the NLP solver and its
// options, mesh refinement and the verification.  Every choice is a typed object with a
// default, so a library call needs none of the command line's names (which map onto these
// through transcriptions::MakeTranscription and solvers::MakeSolver).
#pragma once

#include <chrono>
#include <memory>
#include <optional>

#include "ocplab/core/verification.h"
#include "ocplab/solve/mesh_refinement.h"
#include "ocplab/solve/verdict.h"
#include "ocplab/solvers/solver.h"
#include "ocplab/transcriptions/mesh.h"
#include "ocplab/transcriptions/transcription.h"

namespace ocplab {

struct SolveOptions {
  SolveOptions();

  /// The method; default Hermite-Simpson.
  std::shared_ptr<const transcriptions::Transcription> transcription;
  /// Intervals of a local method, or nodes per interval of a pseudospectral one.
  int nodes = 100;
  /// Intervals of a pseudospectral method (1 for a local method).
  int segments = 1;
  /// Set: this mesh instead of the uniform one of `nodes` and `segments`.
  std::optional<transcriptions::Mesh> mesh;

  /// The NLP solver; default Ipopt.
  std::shared_ptr<const solvers::Solver> solver;
  solvers::SolverOptions solver_options;
  /// True: first find a feasible point with Ceres (solvers::CeresSolver, feasibility mode)
  /// and start `solver` there.
  bool feasibility_warm_start = false;

  /// Set: refine the mesh from the one above, each solve started from the previous one.
  std::optional<MeshRefinementOptions> refinement;
  VerificationOptions verification;
  /// How the verified solution is judged (tolerance, acceptable points).
  VerdictOptions verdict;

  /// Set: the whole Solve (building each NLP, every solver run, the verification) ends by
  /// this instant; each solver run gets at most what remains (and at most
  /// solver_options.max_seconds), and a stop at the deadline is the status time_limit.
  std::optional<std::chrono::steady_clock::time_point> deadline;
  /// Most memory an NLP may need by its size estimate (transcriptions/nlp_size.h); Solve
  /// refuses a larger mesh before building it.  0: the machine's physical memory, or the
  /// process's address-space limit when that is lower.
  double memory_limit_bytes = 0.0;

  /// The mesh of the first solve: `mesh`, or the transcription's uniform mesh.
  transcriptions::Mesh InitialMesh() const;
  /// Throws InvalidInput naming the first field that cannot be used (a null transcription or
  /// solver, a mesh the transcription rejects, solver, refinement or verdict options out of
  /// range).
  void Validate() const;
};

}  // namespace ocplab
