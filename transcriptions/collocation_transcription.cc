#include "ocplab/transcriptions/collocation_transcription.h"

#include "ocplab/transcriptions/collocation_program.h"

namespace ocplab::transcriptions {

std::unique_ptr<TranscribedNlp> CollocationTranscription::DoTranscribe(const Problem& problem,
                                                                       const Mesh& mesh) const {
  return std::make_unique<CollocationProgram>(problem, Scheme(mesh));
}

}  // namespace ocplab::transcriptions
