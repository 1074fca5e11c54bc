// The size of a transcribed NLP found by arithmetic, before anything is allocated, so that a
// mesh that cannot fit is refused with the estimate instead of failing after minutes.
//
// Counts (n variables, m constraints, Jacobian and Hessian non-zeros) follow the
// transcription's layout: states at every node, controls at the nodes that carry them,
// per defect row the state coefficients of one component plus the point Jacobian
// (nx + nu + np + 2 columns) at each rate coefficient, path rows at the evaluated nodes, and
// the lower triangle of each evaluated node's point Hessian.  Memory, in bytes:
//   M = 80 (nnz_J + nnz_H) + 200 (n + m) + F,
// 80 bytes per non-zero covering the NLP's pattern and values, Ipopt's triplet copies and
// its KKT matrix, 200 per row or column for Ipopt's vectors, and F the factor of the KKT
// system: for a pseudospectral interval of N points a dense block of b = N (2 nx + nu)
// rows (MUMPS' LDL^T factor, 8 b^2 / 2 bytes with its pivoting room), for a local method a
// band of 20 (2 nx + nu) per row.  On this machine (lq-scalar, orbit-raising and
// leo-altitude, up to 1.3 GB peak) the estimate is 0.9 to 3 times the measured peak
// resident size (docs/reliability.md).
#pragma once

#include <string>

namespace ocplab::transcriptions {

/// Sizes as doubles: the products of a mesh that cannot fit overflow an int.
struct NlpSizeEstimate {
  double variables = 0.0;
  double constraints = 0.0;
  double jacobian_nonzeros = 0.0;
  double hessian_nonzeros = 0.0;
  double factor_bytes = 0.0;  ///< F of the header comment.
  /// M of the header comment.
  double memory_bytes() const;
  /// "2.1e+06 variables, 1.8e+06 constraints, 4.4e+08 Jacobian non-zeros, about 36 GB".
  std::string Describe() const;
};

}  // namespace ocplab::transcriptions
