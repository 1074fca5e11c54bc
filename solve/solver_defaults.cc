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
    const std::vector<transcriptions::PhaseTranscription>& phases, const solvers::Solver& solver) {
  if (solver.name() != "ipopt") return {};
  if (phases.size() != 1) return IpoptDefaults("7");  // a multi-phase NLP
  // One pseudospectral interval: dense differentiation blocks, a dense KKT matrix.
  const transcriptions::PhaseTranscription& phase = phases.front();
  const bool dense = phase.transcription->minimum_degree() > 0 && phase.mesh.intervals() == 1;
  if (dense) return IpoptDefaults("7");
  std::vector<solvers::SolverOption> banded = IpoptDefaults("0");
  banded.push_back({"quality_function_max_section_steps", "24"});
  return banded;
}

}  // namespace ocplab
