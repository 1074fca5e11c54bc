// A-posteriori error estimate per mesh interval and the mesh update of one refinement step.
// The loop that re-solves is ocplab::Solve (solve/solve.h): transcriptions never name solvers.
// Every phase of a problem is estimated and refined on its own.
//
// Estimate (after Patterson, Hager and Rao, "A ph mesh refinement method for optimal control",
// Optim. Control Appl. Meth. 36 (2015), eqs. 24-27, with the quadrature of the dynamics
// replaced by an adaptive integrator): on each mesh interval [t_a, t_b] the state
// x_int(t) = x(t_a) + integral_{t_a}^t f(s, x_int(s), u(s), p) ds is propagated from the
// solution's interpolated state x(t_a) with the interpolated control u(t) (Runge-Kutta-
// Fehlberg 7(8), Boost.Odeint), and
//   e_k = max over samples t in [t_a, t_b] and states i of
//         max(|x_int,i(t) - x_i(t)|, x_i(t) - x_max,i, x_min,i - x_i(t))
//         / (1 + max_{t in [t_a, t_b]} |x_i(t)|),
// the larger of the re-propagation error and the interpolated state's excursion beyond its
// bounds between the nodes.  The second term sees what the first cannot: where the state
// runs along a bound (Bryson-Denham's x <= l), the control's kinks at the junctions leave
// the polynomials consistent with the dynamics but lift the state above the bound between
// nodes, by about the objective's relative error.
//
// Tolerance: the intervals must meet tol, or, whenever the verification's re-propagated
// state error E (core/verification.h) exceeds its tolerance tol_v, the tolerance scaled by
// how much the local errors grow into E: min(tol, tol_v max_k e_k / E).  So an unverified
// solve keeps refining until the estimates meet that or the mesh iterations run out.
// The excursion is measured at the samples strictly inside an interval: at its ends (nodes)
// the solver's bound relaxation (Ipopt: 1e-8) would put a floor under it.
//
// Update of an interval with e_k > tol:
//  * local methods (p = Transcription::order(): trapezoidal 2, Hermite-Simpson 4; Betts, "Practical Methods for
//    Optimal Control", 2nd ed., sec. 4.7.5): split into n = ceil((e_k / tol)^(1 / (p + 1)))
//    equal parts, 2 <= n <= max_split;
//  * pseudospectral methods (degrees set; Patterson-Hager-Rao eqs. 30-31): raise the number
//    of nodes N_k by P = ceil(log(e_k / tol) / log(N_k)) (at least 1) when N_k + P <=
//    max_degree, else split into B = min(3, max(2, ceil((N_k + P) / min_degree))) equal
//    intervals of min_degree nodes (without the cap of 3 when N_k > max_degree already, so
//    that a single interval of 100 nodes is not cut to 12).
#pragma once

#include <string>
#include <vector>

#include "ocplab/core/problem.h"
#include "ocplab/core/trajectory.h"
#include "ocplab/transcriptions/mesh.h"

namespace ocplab {

/// Options of the refinement loop.
struct MeshRefinementOptions {
  double tolerance = 1e-6;  ///< Stop when max_k e_k < tolerance (lowered while unverified).
  int max_iterations = 8;   ///< Mesh updates (re-solves) after the first solve.
  int max_split = 4;        ///< Most parts a local-method interval is split into per step.
  int min_degree = 4;       ///< Nodes of each new pseudospectral interval after a split.
  int max_degree = 12;      ///< Most nodes of a pseudospectral interval (N_max).
  int max_intervals = 5000; ///< No update beyond this many intervals (the loop stops).

  /// Throws InvalidInput naming the first field out of range
  /// ("MeshRefinementOptions::tolerance", ...).
  void Validate() const;
};

/// Relative error estimate e_k of every mesh interval (see the header comment).  `mesh` is the
/// mesh the trajectory was solved on (breaks in tau, t = t0 + tau (tf - t0)).  A propagation
/// that fails (a non-finite state) gives +infinity for its interval.
std::vector<double> EstimateIntervalErrors(const Problem& problem, const Trajectory& trajectory,
                                           const transcriptions::Mesh& mesh);

/// `options` for one step of the refinement loop: its tolerance is the one the intervals'
/// estimates must meet (see the header comment), options.tolerance, or less when
/// `verification_error` (finite) exceeds `verification_tolerance`.
MeshRefinementOptions StepRefinement(const MeshRefinementOptions& options, double max_estimate,
                                     double verification_error, double verification_tolerance);

/// The refined mesh for the estimates `errors` (one per interval of `mesh`).  `order` is the
/// local method's order p (Transcription::order()), ignored when mesh.degrees is set.
/// Intervals with e_k <= tolerance are kept unchanged.
transcriptions::Mesh RefineMesh(const transcriptions::Mesh& mesh,
                                const std::vector<double>& errors, int order,
                                const MeshRefinementOptions& options);

/// `mesh` with every interval split in two equal ones (a pseudospectral interval's halves
/// keep its number of nodes): the finer mesh on which the objective's accuracy is measured
/// (solve/verdict.h, item 5).
transcriptions::Mesh SplitEveryInterval(const transcriptions::Mesh& mesh);

/// One solve of the refinement loop, as reported in `mesh_history`.
struct MeshIteration {
  int iteration = 0;  ///< 0: the request's mesh.
  int intervals = 0;  ///< Of every phase together.
  int nodes = 0;      ///< Nodes of the transcriptions (Trajectory::nodes.times), every phase.
  double estimated_error = 0.0;  ///< max_k e_k over every phase's mesh.
  std::vector<int> phase_intervals;         ///< Per phase.
  std::vector<double> phase_estimated_errors;  ///< Per phase, max_k e_k.
  double objective = 0.0;  ///< In the problem's units.
  std::string status;
  int solver_iterations = 0;
  double verification_error = 0.0;  ///< The verification's max_relative_state_error.
  /// Against the previous mesh's objective (solve/verdict.h, item 5); NaN for the first.
  double objective_accuracy = 0.0;
  bool verified = false;            ///< Verdict::verified.
  double seconds = 0.0;  ///< Transcription, solve, verification and estimate.
};

}  // namespace ocplab
