// The shape of a pseudospectral scheme (collocation_transcription.h's SchemeShape) from its
// intervals, for the LGL and LGR transcriptions (internal to transcriptions/, included by .cc
// files only): the first node, then what each interval of n points adds.
#pragma once

#include "ocplab/transcriptions/collocation_transcription.h"
#include "ocplab/transcriptions/mesh.h"

namespace ocplab::transcriptions {

/// The shape of one node followed by add_interval(shape, n) for each interval of `mesh`, n its
/// number of points.
template <typename AddInterval>
SchemeShape PseudospectralShape(const Mesh& mesh, AddInterval&& add_interval) {
  SchemeShape shape;
  shape.nodes = 1;
  for (const int degree : mesh.degrees) add_interval(shape, static_cast<double>(degree));
  return shape;
}

}  // namespace ocplab::transcriptions
