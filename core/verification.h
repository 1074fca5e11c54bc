// Independent check of a solution: does the control, applied to the model, produce the
// state trajectory the transcription reports, and does it meet the constraints between nodes?
//
// 1. Re-propagation: x' = f(t, x, u(t), p) from the solution's x(t0) with the solution's
//    interpolated control u(t), by an adaptive Runge-Kutta-Fehlberg 7(8) integrator
//    (Boost.Odeint), restarted at every piece boundary of the control so that no step
//    straddles a kink.  The error is
//      max over samples t and components i of |x_prop,i(t) - x_i(t)| / n_i,
//    n_i = max(max_t |x_i(t)|, s_i) with s_i the state's characteristic scale (Scales), so a
//    state that stays far below its scale (a flight-path angle of 1e-6 rad) is judged
//    against the scale, not against its own tiny magnitude.
//    Samples: each control piece is split into max(samples_per_piece, 2 m) equal parts, m the
//    number of samples of its state or control polynomial, so that a single high-degree
//    pseudospectral interval is sampled as densely as many low-degree pieces.
// 2. Constraints on the same grid: path constraints g and the state and
//    control bounds evaluated on the interpolated solution; boundary constraints b and the
//    initial/final state bounds evaluated with the propagated final state.
#pragma once

#include <string>

#include "ocplab/core/problem.h"
#include "ocplab/core/trajectory.h"

namespace ocplab {

struct VerificationOptions {
  double relative_tolerance = 1e-11;
  double absolute_tolerance = 1e-12;
  int samples_per_piece = 8;  ///< Least number of parts of each control piece.
};

struct VerificationReport {
  std::string integrator;
  double max_relative_state_error = 0.0;
  double max_path_violation = 0.0;      ///< g and state/control bounds, dense grid.
  double max_boundary_violation = 0.0;  ///< b and x(t0)/x(tf) bounds, propagated end state.
  int samples = 0;
};

VerificationReport Verify(const Problem& problem, const Trajectory& trajectory,
                          const VerificationOptions& options = {});

}  // namespace ocplab
