// A mesh of the normalised horizon tau in [0, 1] (t = t0 + tau (tf - t0)): interval breaks
// 0 = b_0 < b_1 < ... < b_K = 1 and, for pseudospectral methods, the number of nodes in
// each interval.
#pragma once

#include <vector>

namespace ocplab::transcriptions {

/// Most intervals of a mesh.
inline constexpr int kMaxMeshIntervals = 100000;

struct Mesh {
  std::vector<double> breaks;
  std::vector<int> degrees;  ///< Nodes per interval; empty for local methods.

  /// K equal intervals, each with `nodes_per_interval` nodes (0: local method).
  static Mesh Uniform(int intervals, int nodes_per_interval = 0);
  int intervals() const { return static_cast<int>(breaks.size()) - 1; }
  /// Throws InvalidInput unless there are 1 to kMaxMeshIntervals intervals, the breaks
  /// increase strictly from 0 to 1 and the degrees (if any) are one per interval in
  /// [minimum_degree, maximum_degree].
  void Validate(int minimum_degree, int maximum_degree) const;
};

}  // namespace ocplab::transcriptions
