// Base of the transcriptions that are fully described by a CollocationScheme: they build
// the tables for a mesh, and CollocationProgram does the rest.
#pragma once

#include "ocplab/transcriptions/collocation_scheme.h"
#include "ocplab/transcriptions/transcription.h"

namespace ocplab::transcriptions {

/// The sizes of a CollocationScheme's tables, counted without building them.
struct SchemeShape {
  double nodes = 0;               ///< tau.size()
  double evaluated = 0;           ///< Nodes with a control and F(z_j) (and path rows).
  double defect_rows = 0;         ///< num_defect_rows (each applied to every state).
  double state_coefficients = 0;  ///< A entries.
  double rate_coefficients = 0;   ///< B entries.
  double largest_interval = 0;    ///< Most nodes of one interval (the densest block).
  double block_sum_squares = 0;   ///< Sum over intervals of (nodes of the interval)^2.
};

class CollocationTranscription : public Transcription {
 public:
  /// The method's tables on `mesh` (already validated).
  virtual CollocationScheme Scheme(const Mesh& mesh) const = 0;
  /// The tables' sizes on `mesh`, by arithmetic (what Scheme(mesh) would hold).
  virtual SchemeShape Shape(const Mesh& mesh) const = 0;

  NlpSizeEstimate EstimateSize(const Dimensions& dims, const Mesh& mesh) const override;

 protected:
  std::unique_ptr<TranscribedNlp> DoTranscribe(const Problem& problem,
                                               const Mesh& mesh) const override;
};

}  // namespace ocplab::transcriptions
