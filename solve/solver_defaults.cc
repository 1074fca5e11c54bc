#include "ocplab/solve/solver_defaults.h"

namespace ocplab {

std::vector<solvers::SolverOption> DefaultSolverOptions(
    const transcriptions::Transcription& transcription, const transcriptions::Mesh& mesh,
    const solvers::Solver& solver) {
  if (solver.name() != "ipopt") return {};
  // One pseudospectral interval: dense differentiation blocks, a dense KKT matrix.
  const bool dense = transcription.minimum_degree() > 0 && mesh.intervals() == 1;
  return {{"mumps_pivot_order", dense ? "7" : "0"},
          {"mumps_mem_percent", "100"},
          {"nlp_scaling_method", "none"}};
}

std::vector<solvers::SolverOption> DefaultMultiPhaseSolverOptions(const solvers::Solver& solver) {
  if (solver.name() != "ipopt") return {};
  return {{"mumps_pivot_order", "7"}, {"mumps_mem_percent", "100"}, {"nlp_scaling_method", "none"}};
}

}  // namespace ocplab
