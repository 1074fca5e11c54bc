// The verdict on a solve: is the solution the solver returned a solution of the problem?
//
// A solve is `verified` when
//   1. the solver converged (an "acceptable" stop only with VerdictOptions::accept_acceptable),
//   2. the re-propagation error max_i E_i (core/verification.h: each state relative to
//      max(max_t |x_i|, e_i)) is at most `tolerance`,
//   3. the path constraints and bounds at the nodes, and the boundary constraints with the
//      propagated end state, are violated by at most `tolerance` (in the problem's units),
//   4. the verification covered the whole horizon (it was not stopped by a time limit).
// The interpolation overshoot between nodes is reported but not judged: a correct bang-bang
// solution's interpolated control overshoots its bounds between nodes.  The default
// tolerance, 1e-6, was chosen by measuring every registered problem and the paper
// reproductions (docs/reliability.md): it separates the solutions the reproductions report
// (at most 3e-7) from those whose interpolated control cannot follow a switching optimum
// (goddard's bang-singular-bang thrust, 2e-4 at 100 Hermite-Simpson intervals).
#pragma once

#include <string>

#include "ocplab/core/verification.h"
#include "ocplab/solvers/solver_status.h"

namespace ocplab {

inline constexpr double kDefaultVerificationTolerance = 1e-6;

/// How a solve is judged.
struct VerdictOptions {
  double tolerance = kDefaultVerificationTolerance;
  /// True: a verified point at which the solver stopped "acceptable" counts as converged.
  bool accept_acceptable = false;

  /// Throws InvalidInput (field "VerdictOptions::tolerance") unless 0 < tolerance < 1.
  void Validate() const;
};

struct Verdict {
  bool verified = false;
  /// Why: the failed criteria (the state, its error and where), or the margins when verified.
  std::string reason;
  double tolerance = kDefaultVerificationTolerance;
  /// True when the solver's status counts as converged under the options.
  bool converged = false;
};

/// The verdict on a solve that ended with `status` and was verified as `report` says.
Verdict JudgeSolution(solvers::SolverStatus status, const VerificationReport& report,
                      const VerdictOptions& options);

}  // namespace ocplab
