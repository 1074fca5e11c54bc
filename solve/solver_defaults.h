// The options of a solver's own that ocplab starts from for a transcription family, chosen by
// measurement (docs/performance.md); the user's options (SolverOptions::specific) come after
// them and win.
//
// Ipopt with MUMPS (measured on the PSOPT cases, benchmarks/peer_cases.sh, and the LEO
// reproduction; docs/performance.md):
//  * mumps_pivot_order: the ordering of the KKT matrix decides the cost of a factorisation
//    and, through MUMPS' pivoting, the rounding of every step, hence the iteration count of a
//    badly conditioned NLP.  Banded KKT matrices (local methods, multiple shooting,
//    pseudospectral methods on several intervals): 0, approximate minimum degree (LEO
//    Hermite-Simpson 160: 31 iterations against 70 with Ipopt's automatic choice, the others
//    equal; Bryson-Denham Hermite-Simpson 1000: half the MUMPS time).  One pseudospectral
//    interval, a dense matrix: 7, Ipopt's automatic choice: LEO LGL 1 x 80 in 25
//    iterations and 0.035 s each, against 500+ iterations and 0.15 s each with AMD.  A
//    multi-phase NLP: 7 as well.  On the four-phase launch AMD took the LGR 8 x 2 mesh per
//    phase to another local optimum (7480.01 kg in 371 iterations, unverified, against
//    7529.7123 kg verified in 226 with 7) and Hermite-Simpson 100 per phase to 7529.7123 kg
//    in 258 iterations (324 with 7, both verified; 7 takes SCOTCH there, which repeats since
//    solvers/mumps_mutex.h).
//  * quality_function_max_section_steps = 24 (Ipopt's default 8), banded KKT matrices only: the
//    golden-section search of the adaptive barrier rule (mu_strategy adaptive,
//    solvers/ipopt_solver.cc) for the centring parameter.  A finer search picks a better mu at
//    each iteration: on the 20 long cycles of `reproduce leo-altitude` 937 iterations instead
//    of 1838, 19 of them at the same J to 1e-6 (the 10.45-day 500 km solar-minimum cycle ends
//    on a solution its mesh does not resolve and is solved again on the reproduction's finer
//    mesh, where it verifies), and the serial reproduction in 40 s instead of 67 s; LEO LGR
//    32 x 6 in 34 iterations instead of 70, Hermite-Simpson 160 in 36 instead of 58, LGL
//    16 x 8 in 186 instead of 95 but at an optimum 9.3e-4 lower; the validation problems
//    within 2 iterations and 1e-9 of their objectives.  Not for the other families: one LGL
//    interval of 80 points took 38 iterations instead of 33, the four-phase launch 435
//    instead of 324 (docs/performance.md).
//  * mumps_mem_percent = 100 (Ipopt's default 1000): MUMPS allocates its working space for
//    every factorisation; ten times the estimate made a 10-day LEO cycle (13,403 variables)
//    cost 4.5 s of CPU against 2.5 s, in page faults, for the same 44 iterations.  MUMPS
//    reports a space too small, and Ipopt then doubles the percentage and factorises again.
//  * nlp_scaling_method = none (Ipopt's default: gradient-based): the NLP is already scaled by the
//    problem's Scales (core/phase_setup.h; variables and defect rows in those units); Ipopt's own
//    rescaling divides every function whose gradient exceeds 100 and checks its tolerance on the
//    rescaled problem, so on a problem with a small state scale (leo-altitude's flight-path angle,
//    1e-5: defect rows of gradient 1e5) it stopped early.  On the 22 full-model cycles of
//    `reproduce leo-altitude` every objective came out lower with none (by 2e-7 to 2.5e-5), the
//    three 10-day cycles that needed a mesh refined twice or once verify on the first, and the
//    reproduction took 86 s instead of 191 s; LEO trapezoidal 320 converges in 40 iterations
//    instead of 283, LGL 1 x 80 in 33 instead of 41, and the two-impulse transfer by LGR 10 x 8 in
//    13 (verified) instead of stopping "acceptable" at a wrong point after 115.  Problems whose
//    gradients stay below 100 (the other validation problems, the launch) are unchanged: Ipopt did
//    not rescale them.
#pragma once

#include <vector>

#include "ocplab/solvers/solver.h"
#include "ocplab/transcriptions/multiphase_program.h"

namespace ocplab {

/// The family defaults for `solver` on the NLP of `phases` (empty for a solver without options
/// of its own): one phase by its method and mesh (dense or banded, above), several phases as a
/// multi-phase NLP.
std::vector<solvers::SolverOption> DefaultSolverOptions(
    const std::vector<transcriptions::PhaseTranscription>& phases, const solvers::Solver& solver);

}  // namespace ocplab
