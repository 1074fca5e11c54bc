// Base of the transcriptions that are fully described by a CollocationScheme: they build
// the tables for a mesh, and CollocationProgram does the rest.
#pragma once

#include "ocplab/transcriptions/collocation_scheme.h"
#include "ocplab/transcriptions/transcription.h"

namespace ocplab::transcriptions {

class CollocationTranscription : public Transcription {
 public:
  /// The method's tables on `mesh` (already validated).
  virtual CollocationScheme Scheme(const Mesh& mesh) const = 0;

 protected:
  std::unique_ptr<TranscribedNlp> DoTranscribe(const Problem& problem,
                                               const Mesh& mesh) const override;
};

}  // namespace ocplab::transcriptions
