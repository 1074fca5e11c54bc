// Transcriptions by their command-line names.
//
// A transcription specification is a name optionally followed by options, each introduced by
// a colon: "multiple-shooting:stepper=rkf78:substeps=2:control=linear".  Only
// multiple-shooting takes options (MultipleShootingOptions: stepper rk4 or rkf78, substeps a
// positive integer, control constant or linear); the other methods take none.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ocplab/transcriptions/transcription.h"

namespace ocplab::transcriptions {

/// Every transcription with its default options, in display order.
const std::vector<std::unique_ptr<Transcription>>& AllTranscriptions();

/// The transcription called `name` with its default options; throws InvalidInput (field
/// "transcription") otherwise.
const Transcription& FindTranscription(const std::string& name);

/// A transcription built from a specification (see above).  Throws InvalidInput for an
/// unknown name, an unknown or malformed option, or an option value out of range.
std::unique_ptr<Transcription> MakeTranscription(const std::string& specification);

}  // namespace ocplab::transcriptions
