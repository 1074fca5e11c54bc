#include "ocplab/transcriptions/collocation_transcription.h"

#include "ocplab/transcriptions/collocation_program.h"

namespace ocplab::transcriptions {

NlpSizeEstimate CollocationTranscription::EstimateSize(const Dimensions& dims,
                                                       const Mesh& mesh) const {
  const SchemeShape shape = Shape(mesh);
  const double nx = dims.states, nu = dims.controls, np = dims.parameters;
  const double point = nx + nu + np + 2;  // x, u, p, t0, tf
  NlpSizeEstimate size;
  size.variables = shape.nodes * nx + shape.evaluated * nu + np + 2;
  size.constraints = shape.defect_rows * nx + shape.evaluated * dims.path + dims.boundary;
  size.jacobian_nonzeros = nx * shape.state_coefficients +
                           nx * point * shape.rate_coefficients +
                           shape.evaluated * dims.path * point + dims.boundary * (2 * nx + np + 2);
  size.hessian_nonzeros = shape.evaluated * point * (point + 1) / 2 +
                          (2 * nx + np + 2) * (2 * nx + np + 3) / 2;
  const double block = 2 * nx + nu;
  size.factor_bytes = shape.largest_interval > 3
                          ? 8.0 * block * block * shape.block_sum_squares / 2
                          : 8.0 * 20.0 * block * (size.variables + size.constraints);
  return size;
}

std::unique_ptr<TranscribedNlp> CollocationTranscription::DoTranscribe(const Problem& problem,
                                                                       const Mesh& mesh) const {
  return std::make_unique<CollocationProgram>(problem, Scheme(mesh));
}

}  // namespace ocplab::transcriptions
