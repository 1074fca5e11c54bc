#include "ocplab/core/verification.h"

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <vector>

#include "ocplab/core/error.h"

namespace ocplab {
namespace {

using State = std::vector<double>;

double BoundViolation(const Bounds& bounds, std::span<const double> v) {
  double violation = 0.0;
  for (int i = 0; i < bounds.size(); ++i) {
    violation = std::max({violation, bounds.lower[i] - v[i], v[i] - bounds.upper[i]});
  }
  return violation;
}

/// Sample times, piece by piece: `first[k]` is the index of piece k's first sample, and
/// first.back() that of the final time.
struct SampleGrid {
  std::vector<double> times;
  std::vector<size_t> first;
};

SampleGrid Samples(const Trajectory& trajectory, int least_parts) {
  const PiecewisePolynomial& pieces =
      trajectory.control.num_pieces() > 0 ? trajectory.control : trajectory.state;
  const std::vector<double> breaks = pieces.Breaks();
  SampleGrid grid;
  for (size_t k = 0; k + 1 < breaks.size(); ++k) {
    int samples = pieces.piece_samples(static_cast<int>(k));
    if (trajectory.state.num_pieces() == pieces.num_pieces()) {
      samples = std::max(samples, trajectory.state.piece_samples(static_cast<int>(k)));
    }
    const int parts = std::max(least_parts, 2 * samples);
    grid.first.push_back(grid.times.size());
    for (int i = 0; i < parts; ++i) {
      grid.times.push_back(breaks[k] + (breaks[k + 1] - breaks[k]) * i / parts);
    }
  }
  grid.first.push_back(grid.times.size());
  grid.times.push_back(breaks.back());
  return grid;
}

}  // namespace

VerificationReport Verify(const Problem& problem, const Trajectory& trajectory,
                          const VerificationOptions& options) {
  namespace odeint = boost::numeric::odeint;
  const Dimensions& dims = problem.dimensions();
  const PhaseSetup& setup = problem.setup();
  const std::vector<double>& p = trajectory.parameters;
  VerificationReport report;
  report.integrator = "runge_kutta_fehlberg78 adaptive, rtol " +
                      FormatNumber(options.relative_tolerance) + ", atol " +
                      FormatNumber(options.absolute_tolerance);
  const SampleGrid grid = Samples(trajectory, options.samples_per_piece);
  const std::vector<double>& times = grid.times;

  // The reported trajectory on the grid, and its component magnitudes.
  std::vector<State> reported(times.size(), State(dims.states));
  State magnitude(dims.states, 0.0);
  for (size_t s = 0; s < times.size(); ++s) {
    trajectory.State(times[s], reported[s]);
    for (int i = 0; i < dims.states; ++i) {
      magnitude[i] = std::max(magnitude[i], std::abs(reported[s][i]));
    }
  }
  for (int i = 0; i < dims.states; ++i) {
    const double scale = setup.scales.states.empty() ? 1.0 : setup.scales.states[i];
    magnitude[i] = std::max(magnitude[i], scale);
  }

  // Dense-grid constraint check on the interpolated solution.
  State u(dims.controls), z(problem.point_size()), values(problem.point_outputs());
  for (size_t s = 0; s < times.size(); ++s) {
    trajectory.Control(times[s], u);
    std::copy(reported[s].begin(), reported[s].end(), z.begin());
    std::copy(u.begin(), u.end(), z.begin() + dims.states);
    std::copy(p.begin(), p.end(), z.begin() + dims.states + dims.controls);
    z[problem.point_time_index()] = times[s];
    problem.PointValues(z, values);
    report.max_path_violation = std::max(
        {report.max_path_violation, BoundViolation(setup.state, reported[s]),
         BoundViolation(setup.control, u),
         BoundViolation(setup.path, std::span<const double>(values).subspan(dims.states + 1))});
  }

  // Re-propagation, one control piece at a time.
  const auto system = [&](const State& x, State& xdot, double t) {
    State control(dims.controls);
    trajectory.Control(t, control);
    problem.Dynamics(t, x, control, p, xdot);
  };
  State x = reported.front();
  double error = 0.0;
  for (size_t k = 0; k + 1 < grid.first.size(); ++k) {
    const size_t first = grid.first[k], last = grid.first[k + 1];
    std::vector<double> piece_times(times.begin() + first, times.begin() + last + 1);
    auto stepper = odeint::make_controlled<odeint::runge_kutta_fehlberg78<State>>(
        options.absolute_tolerance, options.relative_tolerance);
    size_t sample = first;
    odeint::integrate_times(stepper, system, x, piece_times.begin(), piece_times.end(),
                            (piece_times[1] - piece_times[0]) / 4,
                            [&](const State& propagated, double) {
                              for (int i = 0; i < dims.states; ++i) {
                                error = std::max(error, std::abs(propagated[i] - reported[sample][i]) /
                                                            magnitude[i]);
                              }
                              ++sample;
                            });
    if (!std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); })) {
      error = std::numeric_limits<double>::infinity();
      break;
    }
  }
  report.max_relative_state_error = error;
  report.samples = static_cast<int>(times.size());

  // Boundary constraints with the propagated end state.
  State w(problem.boundary_size()), boundary(problem.boundary_outputs());
  w[0] = trajectory.t0;
  std::copy(reported.front().begin(), reported.front().end(), w.begin() + 1);
  w[1 + dims.states] = trajectory.tf;
  std::copy(x.begin(), x.end(), w.begin() + 2 + dims.states);
  std::copy(p.begin(), p.end(), w.begin() + 2 + 2 * dims.states);
  problem.BoundaryValues(w, boundary);
  const Bounds& initial = setup.initial_state.size() > 0 ? setup.initial_state : setup.state;
  const Bounds& final = setup.final_state.size() > 0 ? setup.final_state : setup.state;
  report.max_boundary_violation =
      std::max({BoundViolation(setup.boundary, std::span<const double>(boundary).subspan(1)),
                BoundViolation(initial, reported.front()), BoundViolation(final, x)});
  return report;
}

}  // namespace ocplab
