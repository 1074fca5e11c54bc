#include "ocplab/solve/solution_verification.h"

#include <Eigen/Dense>
#include <algorithm>
#include <boost/numeric/odeint/integrate/integrate_adaptive.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_fehlberg78.hpp>
#include <cmath>

#include "ocplab/core/error.h"

namespace ocplab {
namespace {

using State = std::vector<double>;

constexpr int kGaussNewtonSteps = 20;

/// x(tf) from x(t0) = x under the trajectory's control (see the header comment).
State PropagateToEnd(const Problem& phase, const Trajectory& trajectory, State x,
                     const VerificationOptions& options) {
  namespace odeint = boost::numeric::odeint;
  const PiecewisePolynomial& pieces =
      trajectory.control.num_pieces() > 0 ? trajectory.control : trajectory.state;
  const std::vector<double> breaks = pieces.Breaks();
  const int nu = phase.dimensions().controls;
  int piece = 0;  // each piece with its own control up to its end (core/verification.h)
  const auto system = [&](const State& state, State& rate, double t) {
    State u(nu);
    trajectory.PieceControl(piece, t, u);
    phase.Dynamics(t, state, u, trajectory.parameters, rate);
  };
  for (size_t k = 0; k + 1 < breaks.size(); ++k) {
    piece = static_cast<int>(k);
    const double h = breaks[k + 1] - breaks[k];
    if (!(h > 0.0)) continue;
    auto stepper = odeint::make_controlled<odeint::runge_kutta_fehlberg78<State>>(
        options.absolute_tolerance, options.relative_tolerance);
    odeint::integrate_adaptive(stepper, system, x, breaks[k], breaks[k + 1], h / 16);
    if (!std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); })) break;
  }
  return x;
}

double StateScale(const Problem& phase, int i) {
  const std::vector<double>& scales = phase.setup().scales.states;
  return scales.empty() ? 1.0 : scales[i];
}

/// Endpoint values of the chain: per phase its initial and final state.
struct Chain {
  std::vector<State> start, end;
};

/// The physical arguments of `term` at the chain's endpoints.
std::vector<double> Arguments(const EndpointTerm& term, const std::vector<Trajectory>& trajectories,
                              const Chain& chain, std::span<const double> globals) {
  std::vector<double> w;
  for (const EndpointArgument& a : term.arguments) {
    const bool start = a.end == PhaseEnd::kStart;
    switch (a.kind) {
      case EndpointArgument::Kind::kTime:
        w.push_back(start ? trajectories[a.phase].t0 : trajectories[a.phase].tf);
        break;
      case EndpointArgument::Kind::kState:
        w.push_back(start ? chain.start[a.phase][a.index] : chain.end[a.phase][a.index]);
        break;
      case EndpointArgument::Kind::kParameter:
        w.push_back(trajectories[a.phase].parameters[a.index]);
        break;
      case EndpointArgument::Kind::kGlobal:
        w.push_back(globals[a.index]);
        break;
    }
  }
  return w;
}

/// Largest bound violation of the term's rows at w, in NLP row scaling.
double Violation(const EndpointTerm& term, std::span<const double> w) {
  std::vector<double> c(term.function->outputs());
  term.function->Values(w, c);
  double violation = 0.0;
  for (size_t i = 0; i < c.size(); ++i) {
    const double scale = term.row_scales.empty() ? 1.0 : term.row_scales[i];
    const double excess = std::max({term.bounds.lower[i] - c[i], c[i] - term.bounds.upper[i], 0.0});
    violation = std::max(violation, std::isfinite(c[i]) ? excess * scale : kInfinity);
  }
  return violation;
}

/// The initial state of `record.to` that linkage `record` gives for the chain's end of
/// `record.from` (header comment, item 2).
State ApplyLinkage(const MultiPhaseProblem& problem, const LinkageRecord& record,
                   const std::vector<Trajectory>& trajectories, Chain& chain,
                   std::span<const double> globals) {
  const EndpointTerm& term = problem.terms()[record.term];
  State x = chain.start[record.to];
  if (record.continuity) {
    x = record.from >= 0 ? chain.end[record.from] : record.state_before;
    for (int j : record.jumps) {
      const JumpRecord& jump = problem.jumps()[j];
      for (size_t c = 0; c < jump.jump.components.size(); ++c) {
        x[jump.jump.components[c]] += globals[jump.first_global + c];
      }
    }
    return x;
  }
  // Gauss-Newton on the equality rows over the arguments that are x_b.
  std::vector<int> unknowns, rows;
  for (size_t a = 0; a < term.arguments.size(); ++a) {
    const EndpointArgument& arg = term.arguments[a];
    if (arg.kind == EndpointArgument::Kind::kState && arg.phase == record.to &&
        arg.end == PhaseEnd::kStart) {
      unknowns.push_back(static_cast<int>(a));
    }
  }
  for (int i = 0; i < term.function->outputs(); ++i) {
    if (term.bounds.lower[i] == term.bounds.upper[i]) rows.push_back(i);
  }
  if (rows.empty() || unknowns.empty()) return x;
  const int n = term.function->inputs(), m = term.function->outputs();
  std::vector<double> c(m), jacobian(m * n);
  for (int step = 0; step < kGaussNewtonSteps; ++step) {
    chain.start[record.to] = x;
    const std::vector<double> w = Arguments(term, trajectories, chain, globals);
    term.function->Jacobian(w, c, jacobian);
    Eigen::VectorXd residual(rows.size());
    Eigen::MatrixXd j(rows.size(), unknowns.size());
    for (size_t r = 0; r < rows.size(); ++r) {
      residual[r] = c[rows[r]] - term.bounds.lower[rows[r]];
      for (size_t u = 0; u < unknowns.size(); ++u) j(r, u) = jacobian[rows[r] * n + unknowns[u]];
    }
    const Eigen::VectorXd delta = j.completeOrthogonalDecomposition().solve(-residual);
    for (size_t u = 0; u < unknowns.size(); ++u) {
      x[term.arguments[unknowns[u]].index] += delta[u];
    }
    if (!delta.allFinite()) break;
    if (delta.lpNorm<Eigen::Infinity>() <= 1e-15 * (1.0 + Eigen::Map<Eigen::VectorXd>(
                                                          x.data(), x.size()).lpNorm<Eigen::Infinity>())) {
      break;
    }
  }
  return x;
}

}  // namespace

SolutionVerification VerifySolution(const MultiPhaseProblem& problem,
                                    const std::vector<Trajectory>& trajectories,
                                    std::span<const double> globals,
                                    const VerificationOptions& options) {
  const int count = problem.num_phases();
  OCPLAB_ASSERT(static_cast<int>(trajectories.size()) == count);
  SolutionVerification report;
  for (int k = 0; k < count; ++k) {
    report.phases.push_back(Verify(problem.phase(k), trajectories[k], options));
  }

  // The chain: a phase without an incoming linkage is its own re-propagation.
  Chain chain;
  std::vector<int> entered_by(count, -1);
  for (size_t l = 0; l < problem.linkages().size(); ++l) {
    int& first = entered_by[problem.linkages()[l].to];
    if (first < 0) first = static_cast<int>(l);  // the first linkage sets the initial state
  }
  for (int k = 0; k < count; ++k) {
    State x(problem.phase(k).dimensions().states);
    trajectories[k].State(trajectories[k].t0, x);
    chain.start.push_back(x);
    chain.end.push_back(report.phases[k].propagated_final_state);
  }
  std::vector<double> junction(problem.linkages().size(), 0.0);
  for (int k = 0; k < count; ++k) {
    if (entered_by[k] < 0) continue;
    const LinkageRecord& record = problem.linkages()[entered_by[k]];
    const State reported = chain.start[k];
    const State linked = ApplyLinkage(problem, record, trajectories, chain, globals);
    for (size_t i = 0; i < linked.size(); ++i) {
      const double magnitude = std::max(std::abs(reported[i]), StateScale(problem.phase(k), i));
      const double error = std::abs(linked[i] - reported[i]) / magnitude;
      double& worst = junction[entered_by[k]];
      worst = std::max(worst, std::isfinite(error) ? error : kInfinity);
    }
    chain.start[k] = linked;
    chain.end[k] = PropagateToEnd(problem.phase(k), trajectories[k], chain.start[k], options);
  }

  // The whole solution in the form of one phase's report.
  report.integrator = report.phases.front().integrator;
  report.worst_state = -1;
  for (int k = 0; k < count; ++k) {
    const VerificationReport& phase = report.phases[k];
    for (StateError error : phase.state_errors) {
      if (count > 1) error.name = problem.phase_name(k) + "." + error.name;
      report.state_errors.push_back(error);
    }
    report.max_path_violation = std::max(report.max_path_violation, phase.max_path_violation);
    report.max_interpolation_overshoot =
        std::max(report.max_interpolation_overshoot, phase.max_interpolation_overshoot);
    report.max_boundary_violation =
        std::max(report.max_boundary_violation, phase.max_boundary_violation);
    report.samples += phase.samples;
    if (!phase.complete && report.complete) {
      report.complete = false;
      report.stopped_at = phase.stopped_at;
    }
  }
  for (size_t l = 0; l < problem.linkages().size(); ++l) {
    const LinkageRecord& record = problem.linkages()[l];
    const EndpointTerm& term = problem.terms()[record.term];
    const double violation = Violation(term, Arguments(term, trajectories, chain, globals));
    report.linkages.push_back({record.name, junction[l], violation});
    StateError state;
    state.name = "junction " + record.name;
    state.error = junction[l];
    state.time = trajectories[record.to].t0;
    report.state_errors.push_back(state);
    report.max_boundary_violation = std::max(report.max_boundary_violation, violation);
  }
  for (const EndpointTerm& term : problem.terms()) {
    if (term.objective || term.kind == EndpointTerm::Kind::kLinkage) continue;
    const double violation = Violation(term, Arguments(term, trajectories, chain, globals));
    report.max_event_violation = std::max(report.max_event_violation, violation);
    report.max_boundary_violation = std::max(report.max_boundary_violation, violation);
  }
  // The largest state error: the first of the largest, as a phase's report picks it.
  for (size_t i = 0; i < report.state_errors.size(); ++i) {
    if (report.worst_state < 0 ||
        report.state_errors[i].error > report.state_errors[report.worst_state].error) {
      report.worst_state = static_cast<int>(i);
    }
  }
  report.worst_state = std::max(report.worst_state, 0);
  if (!report.state_errors.empty()) {
    report.max_relative_state_error = report.state_errors[report.worst_state].error;
  }
  // The phase or linkage it belongs to.
  int owner = report.worst_state;
  report.worst = "phase " + problem.phase_name(0);
  for (int k = 0; k < count; ++k) {
    const int states = static_cast<int>(report.phases[k].state_errors.size());
    if (owner < states) {
      report.worst = "phase " + problem.phase_name(k);
      owner = -1;
      break;
    }
    owner -= states;
  }
  if (owner >= 0 && owner < static_cast<int>(report.linkages.size())) {
    report.worst = report.linkages[owner].name;
  }
  report.propagated_final_state = chain.end.back();
  return report;
}

}  // namespace ocplab
