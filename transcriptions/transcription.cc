#include "ocplab/transcriptions/transcription.h"

#include <string>

#include "ocplab/core/error.h"

namespace ocplab::transcriptions {

Mesh Transcription::DefaultMesh(int nodes, int segments) const {
  if (minimum_degree() > 0) return Mesh::Uniform(segments, nodes);
  if (segments != 1) {
    throw InvalidInput("--segments", std::to_string(segments),
                       "1 for " + std::string(name()) + " (its --nodes is the number of intervals)");
  }
  return Mesh::Uniform(nodes);
}

std::unique_ptr<TranscribedNlp> Transcription::Transcribe(const Problem& problem,
                                                          const Mesh& mesh) const {
  mesh.Validate(minimum_degree(), maximum_degree());
  if (minimum_degree() > 0 && mesh.degrees.empty()) {
    throw InvalidInput("mesh degrees", "none",
                       std::string(name()) + " needs the number of nodes of each interval");
  }
  return DoTranscribe(problem, mesh);
}

}  // namespace ocplab::transcriptions
