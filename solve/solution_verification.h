// Independent check of a solution, one phase or many: each phase re-propagated
// (core/verification.h), and the phases chained through their linkages.
//
// 1. Per phase: core::Verify from the phase's own reported initial state (relative state
//    error on a dense grid, path and bound violations, boundary violation).
// 2. Chain: in phase order, the initial state of a phase b entered by a linkage from phase a
//    is the state that the linkage gives for a's *propagated* final state: for a continuity
//    linkage x_b = x_a(tf_a) + E dv (the jumps applied; x_a the given state of a start,
//    MultiPhaseProblem::Start); for a linkage function, the x_b that
//    zeroes its equality rows, by Gauss-Newton from the reported x_b (minimum-norm steps, so
//    components the rows do not determine keep their reported values).  Each phase is then
//    propagated from that state to its final time (Runge-Kutta-Fehlberg 7(8), the tolerances
//    of VerificationOptions, restarted at every control piece boundary, each piece with its
//    own control up to its end).  The junction error of a linkage is
//    max_i |x_b,i(chain) - x_b,i(reported)| / max(|x_b,i|, s_i), s_i the state scale; a
//    phase without an incoming linkage starts from its reported state, so its chain is its
//    own re-propagation of item 1.
// 3. Every linkage, event and parameter binding evaluated at the chain's endpoint states
//    (start: the chain's initial state, end: its propagated final state) with the solution's
//    times, parameters and global variables; its violation of the bounds is measured in its
//    NLP row scaling (MultiPhaseProblem's row scales).
// The whole solution's report has the form of one phase's: every state of every phase (named
// "phase.state" when there are several phases) and every junction (as a state "junction
// NAME") with its error, the largest state error, path violation at the nodes and
// interpolation overshoot of any phase, and the largest boundary violation of any phase or
// term.  For a one-phase problem it is that phase's report.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "ocplab/core/multiphase_problem.h"
#include "ocplab/core/trajectory.h"
#include "ocplab/core/verification.h"

namespace ocplab {

/// A linkage's check (item 2 and 3 of the header comment).
struct LinkageCheck {
  std::string name;
  double junction_error = 0.0;  ///< Relative, chain against reported initial state of b.
  double violation = 0.0;       ///< Of its rows at the chain's endpoints (scaled).
};

/// The whole solution's verification (the header comment) with each phase's and each
/// linkage's; propagated_final_state is the last phase's chain end.
struct SolutionVerification : VerificationReport {
  std::vector<VerificationReport> phases;  ///< core::Verify of each phase.
  std::vector<LinkageCheck> linkages;
  double max_event_violation = 0.0;  ///< Events and parameter bindings (scaled rows).
  /// Name of the phase or linkage with the largest state error.
  std::string worst;
};

/// Verifies `trajectories` (one per phase) with the physical global variables `globals`.
SolutionVerification VerifySolution(const MultiPhaseProblem& problem,
                                    const std::vector<Trajectory>& trajectories,
                                    std::span<const double> globals,
                                    const VerificationOptions& options = {});

}  // namespace ocplab
