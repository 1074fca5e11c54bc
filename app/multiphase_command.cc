#include "ocplab/app/multiphase_command.h"

#include <sstream>

#include "ocplab/core/error.h"
#include "ocplab/transcriptions/registry.h"

namespace ocplab::cli {

std::vector<std::string> PhaseMethods(const std::string& specification) {
  std::vector<std::string> parts;
  std::stringstream stream(specification);
  std::string part;
  while (std::getline(stream, part, ',')) parts.push_back(part);
  if (parts.empty() || specification.ends_with(',')) parts.push_back("");
  return parts;
}

MultiPhaseSolveOptions MultiPhaseOptions(const MultiPhaseProblem& problem,
                                         const std::vector<std::string>& methods,
                                         const SolveOptions& options) {
  const int count = problem.num_phases();
  if (methods.size() != 1 && static_cast<int>(methods.size()) != count) {
    std::string given;
    for (const std::string& method : methods) given += (given.empty() ? "" : ",") + method;
    throw InvalidInput("--transcription", given,
                       "one transcription, or " + std::to_string(count) +
                           " separated by ',' (one per phase of " + problem.name() + ")");
  }
  MultiPhaseSolveOptions multiphase;
  multiphase.solve = options;
  if (methods.size() > 1) {
    for (const std::string& method : methods) {
      PhaseSolveOptions phase;
      phase.transcription = transcriptions::MakeTranscription(method);
      multiphase.phases.push_back(phase);
    }
  }
  multiphase.Validate(problem);
  return multiphase;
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
