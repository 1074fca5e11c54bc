// The refinement loop's rules, shared by Solve (solve/solve.h) and SolveMultiPhase
// (solve/multiphase_solve.h), so that refinement never makes a solution worse:
//  * the kept solve is the latest verified one, else the converged one with the least
//    verification error, else (nothing converged) the last one;
//  * the loop stops after a solve that did not converge, when the estimated error is below
//    the mesh tolerance, after the most mesh iterations, or past the deadline.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ocplab/solve/mesh_refinement.h"

namespace ocplab {

/// The solves a refinement loop may return, by the rules of the header comment.
template <typename Result>
class KeptSolve {
 public:
  /// Offers the solve of one mesh with its verdict (verified, converged) and its verification
  /// error (the largest relative state error).
  void Offer(Result attempt, bool verified, bool converged, double verification_error) {
    if (verified) {
      verified_ = std::move(attempt);
    } else if (converged && (!closest_ || verification_error < closest_error_)) {
      closest_ = std::move(attempt);
      closest_error_ = verification_error;
    } else if (!converged) {
      failed_ = std::move(attempt);
    }  // else a converged, unverified solve no closer than `closest_`: not kept
  }

  /// The kept solve (Offer must have been called; the first offer is always kept) with the
  /// loop's record: every solve's `history` step, the solver iterations of them all, the
  /// loop's `note` (why it stopped, then KeptSolveNote) and its seconds.
  template <typename Step>
  Result Take(std::vector<Step> history, int total_iterations, const std::string& note,
              double seconds) && {
    Result result = std::move(verified_ ? *verified_ : closest_ ? *closest_ : *failed_);
    const Step& kept = history[result.kept_iteration_];
    result.refinement_note_ = note + KeptSolveNote(kept.iteration, history.back().iteration,
                                                   kept.verified, kept.verification_error);
    result.mesh_history_ = std::move(history);
    result.total_iterations_ = total_iterations;
    result.times_.refinement = seconds;
    return result;
  }

 private:
  std::optional<Result> verified_, closest_, failed_;
  double closest_error_ = 0.0;
};

/// Why the loop stops after the solve of mesh `iteration` (`status` the solver's), or "" when
/// it goes on to refine.
inline std::string RefinementStop(int iteration, bool converged, const std::string& status,
                                  bool below_tolerance, bool past_deadline,
                                  const MeshRefinementOptions& options) {
  if (!converged) return "mesh " + std::to_string(iteration) + " did not converge (" + status + ")";
  if (below_tolerance) return "the estimated error is below the mesh tolerance";
  if (iteration >= options.max_iterations) {
    return "the most mesh iterations (" + std::to_string(options.max_iterations) + ") are done";
  }
  if (past_deadline) return "the time limit ended the refinement";
  return "";
}

}  // namespace ocplab
