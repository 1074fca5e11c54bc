#include "ocplab/solve/solver_defaults.h"

#include <algorithm>

namespace ocplab {
namespace {

/// One pseudospectral interval: dense differentiation blocks, a dense KKT matrix.
bool IsDense(const transcriptions::Transcription& transcription,
             const transcriptions::Mesh& mesh) {
  return transcription.minimum_degree() > 0 && mesh.intervals() == 1;
}

std::vector<solvers::SolverOption> IpoptDefaults(bool dense) {
  return {{"mumps_pivot_order", dense ? "7" : "0"}, {"mumps_mem_percent", "100"}};
}

}  // namespace

std::vector<solvers::SolverOption> DefaultSolverOptions(
    const transcriptions::Transcription& transcription, const transcriptions::Mesh& mesh,
    const solvers::Solver& solver) {
  if (solver.name() != "ipopt") return {};
  return IpoptDefaults(IsDense(transcription, mesh));
}

std::vector<solvers::SolverOption> DefaultSolverOptions(
    const std::vector<transcriptions::PhaseTranscription>& phases, const solvers::Solver& solver) {
  if (solver.name() != "ipopt") return {};
  return IpoptDefaults(std::all_of(phases.begin(), phases.end(), [](const auto& phase) {
    return IsDense(*phase.transcription, phase.mesh);
  }));
}

}  // namespace ocplab
