#include "ocplab/solve/solver_defaults.h"

namespace ocplab {
namespace {

/// The defaults every family shares, with the family's ordering (solve/solver_defaults.h).
std::vector<solvers::SolverOption> IpoptDefaults(const char* pivot_order) {
  return {{"mumps_pivot_order", pivot_order},
          {"mumps_mem_percent", "100"},
          {"nlp_scaling_method", "none"}};
}

}  // namespace

std::vector<solvers::SolverOption> DefaultSolverOptions(
    const transcriptions::Transcription& transcription, const transcriptions::Mesh& mesh,
    const solvers::Solver& solver) {
  if (solver.name() != "ipopt") return {};
  // One pseudospectral interval: dense differentiation blocks, a dense KKT matrix.
  const bool dense = transcription.minimum_degree() > 0 && mesh.intervals() == 1;
  if (dense) return IpoptDefaults("7");
  std::vector<solvers::SolverOption> banded = IpoptDefaults("0");
  banded.push_back({"quality_function_max_section_steps", "24"});
  return banded;
}

std::vector<solvers::SolverOption> DefaultMultiPhaseSolverOptions(const solvers::Solver& solver) {
  if (solver.name() != "ipopt") return {};
  return IpoptDefaults("7");
}

}  // namespace ocplab
