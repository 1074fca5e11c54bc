#include "ocplab/transcriptions/mesh.h"

#include <string>

#include "ocplab/core/error.h"

namespace ocplab::transcriptions {

Mesh Mesh::Uniform(int intervals, int nodes_per_interval) {
  if (intervals < 1 || intervals > kMaxMeshIntervals) {
    throw InvalidInput("intervals", std::to_string(intervals),
                       "an integer in [1, " + std::to_string(kMaxMeshIntervals) + "]");
  }
  Mesh mesh;
  for (int k = 0; k <= intervals; ++k) mesh.breaks.push_back(static_cast<double>(k) / intervals);
  mesh.breaks.back() = 1.0;
  if (nodes_per_interval > 0) mesh.degrees.assign(intervals, nodes_per_interval);
  return mesh;
}

void Mesh::Validate(int minimum_degree, int maximum_degree) const {
  if (breaks.size() < 2 || breaks.front() != 0.0 || breaks.back() != 1.0 ||
      intervals() > kMaxMeshIntervals) {
    throw InvalidInput("mesh breaks", std::to_string(breaks.size()) + " breaks",
                       "2 to " + std::to_string(kMaxMeshIntervals + 1) + " breaks from 0 to 1");
  }
  for (size_t k = 1; k < breaks.size(); ++k) {
    if (!(breaks[k] > breaks[k - 1])) {
      throw InvalidInput("mesh breaks[" + std::to_string(k) + "]", FormatNumber(breaks[k]),
                         "strictly increasing values");
    }
  }
  if (degrees.empty()) return;
  if (static_cast<int>(degrees.size()) != intervals()) {
    throw InvalidInput("mesh degrees", std::to_string(degrees.size()),
                       std::to_string(intervals()) + " entries, one per interval");
  }
  for (int degree : degrees) {
    if (degree < minimum_degree || degree > maximum_degree) {
      throw InvalidInput("points per interval", std::to_string(degree),
                         "an integer in [" + std::to_string(minimum_degree) + ", " +
                             std::to_string(maximum_degree) + "]");
    }
  }
}

}  // namespace ocplab::transcriptions
