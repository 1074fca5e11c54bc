// Exit codes of the command line:
//   0  success (a solve converged and its solution is verified),
//   1  the solver did not converge (its status is in the output; also a time limit),
//   2  bad input, refused before any work with a one-line error on stderr,
//   3  the solver converged but the solution is not verified (solve/verdict.h),
//   4  the results could not be written (a full disk, a closed stdout).
#pragma once

#include "ocplab/solve/verdict.h"

namespace ocplab {

inline constexpr int kExitSuccess = 0;
inline constexpr int kExitSolverFailure = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitUnverified = 3;
inline constexpr int kExitOutputError = 4;

/// 0, 1 or 3 for a solve judged `verdict`.
inline int ExitCodeOf(const Verdict& verdict) {
  if (!verdict.converged) return kExitSolverFailure;
  return verdict.verified ? kExitSuccess : kExitUnverified;
}

/// The worse of two exit codes of the codes 0, 1 and 3 (1 before 3 before 0).
inline int WorseExitCode(int a, int b) {
  const auto rank = [](int code) {
    return code == kExitSolverFailure ? 2 : code == kExitUnverified ? 1 : 0;
  };
  return rank(a) >= rank(b) ? a : b;
}

}  // namespace ocplab
