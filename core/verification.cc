#include "ocplab/core/verification.h"

#include <algorithm>
#include <boost/numeric/odeint/integrate/integrate_times.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_fehlberg78.hpp>
#include <cmath>
#include <exception>
#include <vector>

#include "ocplab/core/error.h"

namespace ocplab {
namespace {

using State = std::vector<double>;

/// Largest excess of v over its bounds, each divided by its normaliser (header comment, 2).
double BoundViolation(const Bounds& bounds, std::span<const double> v,
                      std::span<const double> normalisers) {
  double violation = 0.0;
  for (int i = 0; i < bounds.size(); ++i) {
    if (std::isnan(v[i])) return kInfinity;
    violation = std::max(
        violation, std::max(bounds.lower[i] - v[i], v[i] - bounds.upper[i]) / normalisers[i]);
  }
  return violation;
}

/// Largest excess of the function values `values` (rows `first`... of the dense Jacobian
/// `jacobian`, `inputs` columns) over `bounds`, each divided by its sensitivity
/// max_j |dF_r/dz_j| N_j: the normalised change of the inputs that would remove it, to first
/// order (header comment, 2); an excess of a row that depends on no input stays as it is.
double FunctionViolation(const Bounds& bounds, std::span<const double> values,
                         std::span<const double> jacobian, int first, int inputs,
                         std::span<const double> normalisers) {
  double violation = 0.0;
  for (int k = 0; k < bounds.size(); ++k) {
    const double v = values[first + k];
    if (std::isnan(v)) return kInfinity;
    const double excess = std::max(bounds.lower[k] - v, v - bounds.upper[k]);
    if (!(excess > 0.0)) continue;
    double sensitivity = 0.0;
    for (int j = 0; j < inputs; ++j) {
      sensitivity = std::max(sensitivity, std::abs(jacobian[(first + k) * inputs + j]) * normalisers[j]);
    }
    violation = std::max(violation, sensitivity > 0.0 && std::isfinite(sensitivity)
                                        ? excess / sensitivity
                                        : excess);
  }
  return violation;
}

/// For each of `count` quantities, max(max |values|, the bound width where finite, `scale`):
/// what a control or parameter is judged against (1 where all are 0 or none is known).
std::vector<double> Normalisers(int count, const Eigen::MatrixXd& values, const Bounds& bounds,
                                const std::vector<double>& scales) {
  std::vector<double> normalisers(count, 0.0);
  for (int i = 0; i < count; ++i) {
    double n = values.rows() > 0 && i < values.cols() ? values.col(i).cwiseAbs().maxCoeff() : 0.0;
    if (i < bounds.size() && std::isfinite(bounds.upper[i] - bounds.lower[i])) {
      n = std::max(n, bounds.upper[i] - bounds.lower[i]);
    }
    if (i < static_cast<Eigen::Index>(scales.size())) n = std::max(n, scales[i]);
    normalisers[i] = n > 0.0 && std::isfinite(n) ? n : 1.0;
  }
  return normalisers;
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

  // The reported trajectory on the grid, and the normalisers n_i.
  const SampledStates sampled = SampleStates(trajectory, times, dims.states);
  const std::vector<State>& reported = sampled.states;
  const State& magnitude = sampled.magnitude;
  const std::vector<double>& error_scales =
      setup.scales.state_errors.empty() ? setup.scales.states : setup.scales.state_errors;
  report.state_errors.resize(dims.states);
  for (int i = 0; i < dims.states; ++i) {
    StateError& e = report.state_errors[i];
    e.name = setup.state_names[i];
    e.scale = std::max(magnitude[i], error_scales.empty() ? 1.0 : error_scales[i]);
    e.time = trajectory.t0;
  }

  // The normalisers of the constraints' inputs (header comment, 2): the states' n_i, the
  // controls' and parameters' magnitudes, the duration.
  const NodeValues& nodes = trajectory.nodes;
  std::vector<double> state_normalisers(dims.states);
  for (int i = 0; i < dims.states; ++i) state_normalisers[i] = report.state_errors[i].scale;
  const std::vector<double> control_normalisers =
      Normalisers(dims.controls, nodes.controls, setup.control, setup.scales.controls);
  const std::vector<double> parameter_normalisers = Normalisers(
      dims.parameters,
      Eigen::Map<const Eigen::RowVectorXd>(p.data(), static_cast<Eigen::Index>(p.size())),
      setup.parameter, setup.scales.parameters);
  const double duration = trajectory.tf - trajectory.t0;
  const double time_normaliser = duration > 0.0 ? duration : std::max(setup.scales.time, 1e-300);
  std::vector<double> point_normalisers = state_normalisers;
  point_normalisers.insert(point_normalisers.end(), control_normalisers.begin(),
                           control_normalisers.end());
  point_normalisers.insert(point_normalisers.end(), parameter_normalisers.begin(),
                           parameter_normalisers.end());
  point_normalisers.push_back(time_normaliser);

  // Path constraints and control bounds of one point, normalised.
  State z(problem.point_size()), values(problem.point_outputs()),
      jacobian(problem.point_outputs() * problem.point_size());
  const auto point_violation = [&](double t, std::span<const double> x,
                                   std::span<const double> u) {
    std::copy(x.begin(), x.end(), z.begin());
    std::copy(u.begin(), u.end(), z.begin() + dims.states);
    std::copy(p.begin(), p.end(), z.begin() + dims.states + dims.controls);
    z[problem.point_time_index()] = t;
    problem.PointValues(z, values);
    const std::span<const double> g = std::span<const double>(values).subspan(dims.states + 1);
    double path = 0.0;
    for (int k = 0; k < dims.path; ++k) {
      if (!(g[k] >= setup.path.lower[k] && g[k] <= setup.path.upper[k])) {
        problem.PointJacobian(z, values, jacobian);  // only where a row is violated
        path = FunctionViolation(setup.path, values, jacobian, dims.states + 1,
                                 problem.point_size(), point_normalisers);
        break;
      }
    }
    return std::max(BoundViolation(setup.control, u, control_normalisers), path);
  };
  // At the nodes, where the NLP imposes them.
  State node_x(dims.states), node_u(dims.controls);
  for (size_t j = 0; j < nodes.times.size(); ++j) {
    for (int i = 0; i < dims.states; ++i) node_x[i] = nodes.states(j, i);
    for (int i = 0; i < dims.controls; ++i) node_u[i] = nodes.controls(j, i);
    double violation = BoundViolation(setup.state, node_x, state_normalisers);
    if (nodes.enforced.empty() || nodes.enforced[j]) {
      violation = std::max(violation, point_violation(nodes.times[j], node_x, node_u));
    }
    report.max_path_violation = std::max(report.max_path_violation, violation);
  }
  // On the dense grid of the interpolated solution.
  State u(dims.controls);
  for (size_t s = 0; s < times.size(); ++s) {
    trajectory.Control(times[s], u);
    report.max_interpolation_overshoot =
        std::max({report.max_interpolation_overshoot,
                  BoundViolation(setup.state, reported[s], state_normalisers),
                  point_violation(times[s], reported[s], u)});
  }

  // Re-propagation, one control piece at a time, each with its own control: the stages at
  // the piece's end evaluate that piece's polynomial, not the next one's (a control that
  // jumps at a break would otherwise enter the last stages of every step that ends there,
  // unseen by the 7(8) error estimate, whose c = 1 stages cancel).
  int piece = 0;
  const auto system = [&](const State& x, State& xdot, double t) {
    State control(dims.controls);
    trajectory.PieceControl(piece, t, control);
    problem.Dynamics(t, x, control, p, xdot);
  };
  State x = reported.front();
  report.stopped_at = trajectory.tf;
  for (size_t k = 0; k + 1 < grid.first.size(); ++k) {
    if (options.deadline && std::chrono::steady_clock::now() > *options.deadline) {
      report.complete = false;
      report.stopped_at = times[grid.first[k]];
      break;
    }
    const size_t first = grid.first[k], last = grid.first[k + 1];
    std::vector<double> piece_times(times.begin() + first, times.begin() + last + 1);
    piece = static_cast<int>(k);
    auto stepper = odeint::make_controlled<odeint::runge_kutta_fehlberg78<State>>(
        options.absolute_tolerance, options.relative_tolerance);
    size_t sample = first;
    // The error of each state against the reported trajectory at every sample.
    const auto observe = [&](const State& propagated, double) {
      for (int i = 0; i < dims.states; ++i) {
        StateError& e = report.state_errors[i];
        double d = std::abs(propagated[i] - reported[sample][i]);
        if (!std::isfinite(d)) d = kInfinity;
        e.absolute_error = std::max(e.absolute_error, d);
        if (d / e.scale > e.error) {
          e.error = d / e.scale;
          e.time = times[sample];
        }
      }
      ++sample;
    };
    bool integrated = true;
    try {
      odeint::integrate_times(stepper, system, x, piece_times.begin(), piece_times.end(),
                              (piece_times[1] - piece_times[0]) / 4, observe);
    } catch (const std::exception&) {  // Odeint gives up on a step size it cannot control
      integrated = false;
    }
    if (!integrated ||
        !std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); })) {
      for (StateError& e : report.state_errors) {
        e.time = times[last];
        e.error = e.absolute_error = kInfinity;
      }
      break;
    }
  }
  for (int i = 0; i < dims.states; ++i) {
    if (report.state_errors[i].error > report.max_relative_state_error) {
      report.max_relative_state_error = report.state_errors[i].error;
      report.worst_state = i;
    }
  }
  report.propagated_final_state = x;
  report.samples = static_cast<int>(times.size());

  // Boundary constraints with the propagated end state.
  State w(problem.boundary_size()), boundary(problem.boundary_outputs());
  w[0] = trajectory.t0;
  std::copy(reported.front().begin(), reported.front().end(), w.begin() + 1);
  w[1 + dims.states] = trajectory.tf;
  std::copy(x.begin(), x.end(), w.begin() + 2 + dims.states);
  std::copy(p.begin(), p.end(), w.begin() + 2 + 2 * dims.states);
  std::vector<double> boundary_jacobian(problem.boundary_outputs() * problem.boundary_size());
  problem.BoundaryJacobian(w, boundary, boundary_jacobian);
  std::vector<double> boundary_normalisers{time_normaliser};
  boundary_normalisers.insert(boundary_normalisers.end(), state_normalisers.begin(),
                              state_normalisers.end());
  boundary_normalisers.push_back(time_normaliser);
  boundary_normalisers.insert(boundary_normalisers.end(), state_normalisers.begin(),
                              state_normalisers.end());
  boundary_normalisers.insert(boundary_normalisers.end(), parameter_normalisers.begin(),
                              parameter_normalisers.end());
  const Bounds& initial = setup.initial_state.size() > 0 ? setup.initial_state : setup.state;
  const Bounds& final = setup.final_state.size() > 0 ? setup.final_state : setup.state;
  report.max_boundary_violation =
      std::max({FunctionViolation(setup.boundary, boundary, boundary_jacobian, 1,
                                  problem.boundary_size(), boundary_normalisers),
                BoundViolation(initial, reported.front(), state_normalisers),
                BoundViolation(final, x, state_normalisers)});
  return report;
}

}  // namespace ocplab
