// Independent check of a solution: does the control, applied to the model, produce the
// state trajectory the transcription reports, and does it meet the constraints?
//
// 1. Re-propagation: x' = f(t, x, u(t), p) from the solution's x(t0) with the solution's
//    interpolated control u(t), by an adaptive Runge-Kutta-Fehlberg 7(8) integrator
//    (Boost.Odeint), restarted at every piece boundary of the control so that no step
//    straddles a kink, and each piece integrated with its own polynomial up to its end
//    (a control that jumps at a break is not seen early).  The error of state i is
//      E_i = max over samples t of |x_prop,i(t) - x_i(t)| / n_i,
//    n_i = max(max_t |x_i(t)|, e_i) with e_i the state's error scale (Scales::state_errors,
//    else its NLP scale Scales::states, else 1), so a state that stays far below its scale
//    (a flight-path angle of 1e-6 rad) is judged against the scale, not against its own
//    tiny magnitude.  Each E_i is reported with the time of its maximum, and max_i E_i as
//    the state error.
//    Samples: each control piece is split into max(samples_per_piece, 2 m) equal parts, m the
//    number of samples of its state or control polynomial, so that a single high-degree
//    pseudospectral interval is sampled as densely as many low-degree pieces.
// 2. Constraints, in the problem's own scales, so that a problem stated in feet and the same
//    problem in scaled units get the same figures: a bound on state i is violated by its
//    excess over n_i (the normaliser of item 1), a bound on control j by its excess over
//    m_j = max(max_nodes |u_j|, the bound width where finite, its scale), and a path or
//    boundary constraint c_k by its excess over its sensitivity
//      s_k = max_j |dc_k/dz_j| N_j,
//    N_j the normaliser of input j (n_i for states, m_j for controls, the same form for
//    parameters, tf - t0 for times): to first order, the largest normalised change of one
//    input that removes the excess (a constraint that depends on no input keeps its excess).
//    Judged: path constraints g and the state and control bounds at the nodes where the NLP
//    imposes them (NodeValues::enforced), which is what a solution must meet; reported apart:
//    the same on the dense grid of the interpolated solution, the interpolation overshoot (a
//    polynomial through a bang-bang control's nodes leaves its bounds between them even when
//    every node is exact); and boundary constraints b and the initial/final state bounds
//    evaluated with the propagated final state.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "ocplab/core/problem.h"
#include "ocplab/core/trajectory.h"

namespace ocplab {

struct VerificationOptions {
  double relative_tolerance = 1e-11;
  double absolute_tolerance = 1e-12;
  int samples_per_piece = 8;  ///< Least number of parts of each control piece.
  /// Set: the re-propagation stops at the first piece boundary after this instant and the
  /// report says it is incomplete.
  std::optional<std::chrono::steady_clock::time_point> deadline;
};

/// The re-propagation error of one state.
struct StateError {
  std::string name;
  double error = 0.0;           ///< E_i = max_t |x_prop,i - x_i| / n_i.
  double absolute_error = 0.0;  ///< max_t |x_prop,i - x_i|, in the state's unit.
  double time = 0.0;            ///< t where E_i is reached.
  double scale = 0.0;           ///< n_i.
};

struct VerificationReport {
  std::string integrator;
  std::vector<StateError> state_errors;  ///< One per state, in the problem's order.
  double max_relative_state_error = 0.0;  ///< max_i E_i.
  int worst_state = 0;                    ///< The i of max_i E_i.
  /// g and the state and control bounds at the nodes where the NLP imposes them (item 2:
  /// relative to the constraints' normalised sensitivities).
  double max_path_violation = 0.0;
  /// g and the bounds on the dense grid of the interpolated solution (includes the nodes).
  double max_interpolation_overshoot = 0.0;
  double max_boundary_violation = 0.0;  ///< b and x(t0)/x(tf) bounds, propagated end state.
  std::vector<double> propagated_final_state;  ///< x_prop(tf) (where it stopped if incomplete).
  int samples = 0;
  bool complete = true;  ///< False: stopped at the deadline; the errors cover [t0, stopped_at].
  double stopped_at = 0.0;
};

VerificationReport Verify(const Problem& problem, const Trajectory& trajectory,
                          const VerificationOptions& options = {});

}  // namespace ocplab
