// `ocplab reproduce thruster-attitude`: Oh (1999), "Attitude control by asymmetric
// thrusters' independent off modulation during orbit adjustment maneuvers", JASS 16(2),
// sec. 6, Table 1 and Figs. 3-4, recomputed per allocator (problems/attitude/allocation.h):
// the closed loop (problems/attitude/closed_loop.h) with the paper's null-space rule, the
// exact LP and a QP solved by the framework's solver layer, and the redistributed
// pseudo-inverse; settling time, steady error, off-duty per thruster, delta-V efficiency,
// fuel.  The paper prints no numbers for these (only the figures and "three thrusters
// modulated, one always on"), so those rows carry paper = NaN with a note; the one
// published count is a row of its own.  Beyond the paper: the minimum-time recovery of the
// delta-V attitude as an optimal-control problem ("thruster-attitude-recovery"), solved with
// two transcriptions and verified, beside the feedback law.
#pragma once

#include <string>

#include "ocplab/papers/paper_registry.h"
#include "ocplab/problems/attitude/allocation_nlp.h"

namespace ocplab::papers {

/// An NlpSolveFunction running the named solver of the registry (solvers/registry.h) with
/// tight tolerances and no output; a solve that does not succeed returns false.
problems::attitude::NlpSolveFunction MakeNlpSolveFunction(const std::string& solver);

/// What the reproduction runs; the defaults are the paper's case.
struct ThrusterAttitudeOptions {
  double duration_s = 2000.0;  ///< Closed-loop run length [s] (>= one control period).
};

/// The reproduction with explicit options (tests use a shorter run).
bench::PaperReproduction ReproduceThrusterAttitudeWith(const ThrusterAttitudeOptions& attitude_options,
                                                const bench::PaperRunOptions& options);

/// `ocplab reproduce thruster-attitude`: the default options.
bench::PaperReproduction ReproduceThrusterAttitude(const bench::PaperRunOptions& options);

}  // namespace ocplab::papers
