#include "ocplab/app/multiphase_command.h"

#include <sstream>

#include "ocplab/core/error.h"
#include "ocplab/solve/multiphase_report.h"
#include "ocplab/solve/multiphase_solve.h"
#include "ocplab/solvers/registry.h"
#include "ocplab/solvers/solver_status.h"
#include "ocplab/transcriptions/registry.h"

namespace ocplab::cli {
namespace {

std::vector<std::string> Split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, separator)) parts.push_back(part);
  if (parts.empty()) parts.push_back("");
  return parts;
}

}  // namespace

int RunSolveMultiPhase(const ProblemEntry& entry, const MultiPhaseCommand& command,
                       SolveOptions options, bool json, const std::string& out_directory,
                       std::ostream& out) {
  std::shared_ptr<const MultiPhaseProblem> problem = entry.MakeMultiPhase(command.assignments);
  options.solver = solvers::MakeSolver(command.solver);
  if (!command.warm_start.empty() && command.warm_start != "ceres") {
    throw InvalidInput("--warm-start", command.warm_start, "ceres (or omit)");
  }
  options.feasibility_warm_start = command.warm_start == "ceres";
  const std::vector<std::string> names = Split(command.transcription, ',');
  if (names.size() != 1 && static_cast<int>(names.size()) != problem->num_phases()) {
    throw InvalidInput("--transcription", command.transcription,
                       "one transcription, or " + std::to_string(problem->num_phases()) +
                           " separated by ',' (one per phase of " + entry.name + ")");
  }
  MultiPhaseSolveOptions multiphase;
  options.nodes = command.nodes;
  options.segments = command.segments;
  options.transcription = transcriptions::MakeTranscription(names.front());
  if (names.size() > 1) {
    for (const std::string& name : names) {
      PhaseSolveOptions phase;
      phase.transcription = transcriptions::MakeTranscription(name);
      multiphase.phases.push_back(phase);
    }
  }
  multiphase.solve = std::move(options);
  const MultiPhaseSolveResult outcome = SolveMultiPhase(std::move(problem), multiphase);
  if (!out_directory.empty()) WriteOutputs(outcome, out_directory);
  if (json) {
    out << ToJson(outcome).dump(2) << "\n";
  } else {
    PrintSummary(outcome, out);
  }
  return solvers::IsSuccess(outcome.status()) ? 0 : 1;
}

void PrintPhases(const ProblemEntry& entry, std::ostream& out) {
  const std::shared_ptr<const MultiPhaseProblem> problem = entry.MakeMultiPhase();
  for (int k = 0; k < problem->num_phases(); ++k) {
    const Dimensions& d = problem->phase(k).dimensions();
    out << "      phase " << k << " " << problem->phase_name(k) << ": " << d.states << " states, "
        << d.controls << " controls";
    for (const LinkageRecord& linkage : problem->linkages()) {
      if (linkage.to != k) continue;
      out << ", from " << (linkage.from >= 0 ? problem->phase_name(linkage.from) : "a given state");
      for (int j : linkage.jumps) out << " with jump " << problem->jumps()[j].jump.name;
    }
    out << "\n";
  }
}

}  // namespace ocplab::cli
