#include "ocplab/transcriptions/multiple_shooting.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_fehlberg78.hpp>

#include "ocplab/core/error.h"
#include "ocplab/core/sparse_assembly.h"

namespace ocplab::transcriptions {

namespace {
using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using OdeState = std::vector<double>;
namespace odeint = boost::numeric::odeint;

/// The mesh's nodes: a constant control on interval k is u_k, guessed at the interval's
/// midpoint; a linear one has u_k at every node.  F is evaluated at every node for g only.
std::vector<PhaseProgram::Node> ShootingNodes(const Mesh& mesh, ShootingControl control,
                                              bool path) {
  const std::vector<double>& tau = mesh.breaks;
  OCPLAB_ASSERT(tau.size() >= 2);
  const int intervals = static_cast<int>(tau.size()) - 1;
  const bool linear = control == ShootingControl::kPiecewiseLinear;
  std::vector<PhaseProgram::Node> nodes(intervals + 1);
  for (int k = 0; k <= intervals; ++k) {
    nodes[k] = {.tau = tau[k],
                .has_control = linear || k < intervals,
                .guess_tau = linear || k == intervals ? tau[k] : 0.5 * (tau[k] + tau[k + 1]),
                .evaluated = path,
                .control_of_point = linear ? k : std::min(k, intervals - 1),
                .path = path};
  }
  return nodes;
}
}  // namespace

void MultipleShootingOptions::Validate() const {
  if (substeps < 1) {
    throw InvalidInput("substeps", std::to_string(substeps), "an integer >= 1");
  }
}

/// Interval maps with their sensitivities, node and boundary functions, and the integrator's
/// scratch.
class MultipleShootingProgram::Workspace final : public PhaseWorkspace {
 public:
  Workspace(const MultipleShootingProgram& program, int variables)
      : PhaseWorkspace(program, variables),
        end_states(program.intervals() * (program.nx_ + 1), 0.0),
        sensitivities(program.intervals()),
        f(program.point_outputs_),
        jacobian(program.point_outputs_, program.point_size_),
        ode((program.nx_ + 1) * (1 + program.ny_), 0.0) {
    for (auto& m : sensitivities) m = Eigen::MatrixXd::Zero(program.nx_ + 1, program.ny_);
  }

  std::vector<double> end_states;             ///< Per interval: [Phi_k; Q_k].
  std::vector<Eigen::MatrixXd> sensitivities;  ///< Per interval: d [Phi_k; Q_k] / d y_k.
  // Integrator scratch: z = [x, u, p, t] (PhaseWorkspace::z), F and dF/dz, the ODE state
  // [s; S] (S column-major) and one stepper per (method, with or without S): odeint sizes its
  // stages once.
  std::vector<double> f;
  RowMajorMatrix jacobian;
  OdeState ode, ode_values;
  odeint::runge_kutta4<OdeState> rk4, rk4_values;
  odeint::runge_kutta_fehlberg78<OdeState> rkf78, rkf78_values;
};

MultipleShootingProgram::MultipleShootingProgram(const Problem& problem, const Mesh& mesh,
                                                 MultipleShootingOptions options)
    : PhaseProgram(problem,
                   ShootingNodes(mesh, (options.Validate(), options.control),
                                 problem.dimensions().path > 0),
                   static_cast<int>(mesh.breaks.size()) - 1),
      options_(options) {
  y_parameter_ = nx_ + (linear_control() ? 2 : 1) * nu_;
  ny_ = y_parameter_ + np_ + 2;
  BuildFlowPattern();
  Workspace work(*this, num_variables());
  PatternRecorder jacobian;
  EmitJacobian(work, jacobian);
  SetJacobianPattern(jacobian);
  // No Hessian: hessian_pattern_ stays empty (has_hessian() is false).
}

void MultipleShootingProgram::BuildFlowPattern() {
  const DerivativePattern& point = problem().point_pattern();
  // reach[i * nx + j]: x_i(t) can depend on x_j(t_k), the reflexive-transitive closure of
  // the graph i -> j for df_i/dx_j != 0 (Warshall).
  std::vector<char> reach(nx_ * nx_, 0);
  for (int i = 0; i < nx_; ++i) {
    reach[i * nx_ + i] = 1;
    for (int j = 0; j < nx_; ++j) reach[i * nx_ + j] |= point.jacobian(i, j) ? 1 : 0;
  }
  for (int m = 0; m < nx_; ++m) {
    for (int i = 0; i < nx_; ++i) {
      if (!reach[i * nx_ + m]) continue;
      for (int j = 0; j < nx_; ++j) reach[i * nx_ + j] |= reach[m * nx_ + j];
    }
  }
  // Entry a of y_k reaches state i through some reachable state j whose f_j depends on it.
  const auto through = [&](int i, int z_index) {
    for (int j = 0; j < nx_; ++j) {
      if (reach[i * nx_ + j] && point.jacobian(j, z_index)) return true;
    }
    return false;
  };
  flow_inputs_.assign(nx_, {});
  for (int i = 0; i < nx_; ++i) {
    for (int a = 0; a < ny_; ++a) {
      bool depends = true;  // t0 and tf scale every rate: kept
      if (a < nx_) {
        depends = reach[i * nx_ + a] != 0;
      } else if (a < y_parameter_) {
        depends = through(i, nx_ + (a - nx_) % nu_);
      } else if (a < y_parameter_ + np_) {
        depends = through(i, nx_ + nu_ + a - y_parameter_);
      }
      if (depends) flow_inputs_[i].push_back(a);
    }
  }
}

std::unique_ptr<NlpWorkspace> MultipleShootingProgram::MakeWorkspace() const {
  return std::make_unique<Workspace>(*this, num_variables());
}

void MultipleShootingProgram::SetControl(int k, double sigma, Workspace& work) const {
  const std::vector<double>& y = work.point;
  for (int i = 0; i < nu_; ++i) {
    work.z[nx_ + i] = linear_control()
                          ? (1.0 - sigma) * y[layout_.control_column(k) + i] +
                                sigma * y[layout_.control_column(k + 1) + i]
                          : y[layout_.control_column(k) + i];
  }
}

void MultipleShootingProgram::Integrate(int k, bool sensitivities, Workspace& work,
                                        std::vector<double>* samples) const {
  const int m_steps = options_.substeps;
  const double t0 = T0(work), duration = Tf(work) - t0;
  const double dtau = node(k + 1).tau - node(k).tau;
  const double scale = dtau * duration;  // T = dt / dsigma
  const int n = nx_ + 1, c_t0 = ny_ - 2, c_tf = ny_ - 1, c_time = point_size_ - 1;
  const std::vector<double>& y = work.point;
  std::copy_n(y.begin() + layout_.parameter_column(), np_, work.z.begin() + nx_ + nu_);
  const std::span<double> jacobian_span(work.jacobian.data(), work.jacobian.size());

  // ds/dsigma = T F and, with sensitivities, the variational equation (header comment).
  const auto system = [&](const OdeState& state, OdeState& rate, double sigma) {
    for (int i = 0; i < nx_; ++i) work.z[i] = state[i];
    SetControl(k, sigma, work);
    const double theta = node(k).tau + sigma * dtau;
    work.z[c_time] = t0 + theta * duration;
    if (!sensitivities) {
      problem().PointValues(work.z, work.f);
      for (int i = 0; i < n; ++i) rate[i] = scale * work.f[i];
      return;
    }
    problem().PointJacobian(work.z, work.f, jacobian_span);
    const Eigen::Map<const Eigen::MatrixXd> s_y(state.data() + n, n, ny_);
    Eigen::Map<Eigen::MatrixXd> rate_y(rate.data() + n, n, ny_);
    const auto f_x = work.jacobian.topLeftCorner(n, nx_);
    const auto f_u = work.jacobian.block(0, nx_, n, nu_);
    rate_y.noalias() = f_x * s_y.topRows(nx_);
    if (linear_control()) {
      rate_y.middleCols(nx_, nu_) += (1.0 - sigma) * f_u;
      rate_y.middleCols(nx_ + nu_, nu_) += sigma * f_u;
    } else {
      rate_y.middleCols(nx_, nu_) += f_u;
    }
    rate_y.middleCols(y_parameter_, np_) += work.jacobian.block(0, nx_ + nu_, n, np_);
    rate_y.col(c_t0) += (1.0 - theta) * work.jacobian.col(c_time).head(n);
    rate_y.col(c_tf) += theta * work.jacobian.col(c_time).head(n);
    rate_y *= scale;
    for (int i = 0; i < n; ++i) {
      rate[i] = scale * work.f[i];
      rate_y(i, c_t0) -= dtau * work.f[i];
      rate_y(i, c_tf) += dtau * work.f[i];
    }
  };

  OdeState& state = sensitivities ? work.ode : work.ode_values;
  state.assign(sensitivities ? n * (1 + ny_) : n, 0.0);
  for (int i = 0; i < nx_; ++i) state[i] = y[layout_.state_column(k) + i];
  for (int i = 0; sensitivities && i < nx_; ++i) state[n + i * n + i] = 1.0;
  const auto sample = [&] {
    if (samples) samples->insert(samples->end(), state.begin(), state.begin() + n);
  };
  sample();
  const double step = 1.0 / m_steps;
  for (int m = 0; m < m_steps; ++m) {
    const double sigma = m * step;
    if (options_.stepper == ShootingStepper::kRk4) {
      (sensitivities ? work.rk4 : work.rk4_values).do_step(system, state, sigma, step);
    } else {
      (sensitivities ? work.rkf78 : work.rkf78_values).do_step(system, state, sigma, step);
    }
    sample();
  }
  std::copy_n(state.begin(), n, work.end_states.begin() + k * n);
  if (sensitivities) {
    work.sensitivities[k] = Eigen::Map<const Eigen::MatrixXd>(state.data() + n, n, ny_);
  }
}

void MultipleShootingProgram::PrepareMethod(bool jacobians, PhaseWorkspace& work) const {
  for (int k = 0; k < intervals(); ++k) Integrate(k, jacobians, static_cast<Workspace&>(work));
}

template <typename Visit>
void MultipleShootingProgram::ForIntervalColumn(int k, int a, Visit&& visit) const {
  if (a < nx_) {
    visit(layout_.state_column(k) + a);
  } else if (a < nx_ + nu_) {
    visit(layout_.control_column(k) + a - nx_);
  } else if (a < y_parameter_) {
    visit(layout_.control_column(k + 1) + a - nx_ - nu_);
  } else if (a < y_parameter_ + np_) {
    visit(layout_.parameter_column() + a - y_parameter_);
  } else if (a == ny_ - 2) {
    if (layout_.t0_column() >= 0) visit(layout_.t0_column());
  } else if (layout_.tf_column() >= 0) {
    visit(layout_.tf_column());
  }
}

template <typename Sink>
void MultipleShootingProgram::EmitJacobian(const PhaseWorkspace& base, Sink& sink) const {
  const auto& work = static_cast<const Workspace&>(base);
  // Continuity x_{k+1} - Phi_k: the entries of the sensitivity block the flow can reach.
  for (int k = 0; k < intervals(); ++k) {
    const Eigen::MatrixXd& ds = work.sensitivities[k];
    for (int i = 0; i < nx_; ++i) {
      const int row = k * nx_ + i;
      sink.Add(row, layout_.state_column(k + 1) + i, 1.0);
      for (const int a : flow_inputs_[i]) {
        ForIntervalColumn(k, a, [&](int column) { sink.Add(row, column, -ds(i, a)); });
      }
    }
  }
  EmitPathAndBoundaryJacobian(work, sink);
}

void MultipleShootingProgram::EmitJacobianValues(const PhaseWorkspace& work,
                                                 ValueAccumulator& sink) const {
  EmitJacobian(work, sink);
}

double MultipleShootingProgram::RunningCostIntegral(const PhaseWorkspace& base) const {
  const auto& work = static_cast<const Workspace&>(base);
  double integral = 0.0;
  for (int k = 0; k < intervals(); ++k) integral += work.end_states[k * (nx_ + 1) + nx_];
  return integral;
}

void MultipleShootingProgram::AddIntegralGradient(const PhaseWorkspace& base,
                                                  std::span<double> gradient) const {
  const auto& work = static_cast<const Workspace&>(base);
  for (int k = 0; k < intervals(); ++k) {
    const Eigen::MatrixXd& ds = work.sensitivities[k];
    for (int a = 0; a < ny_; ++a) {
      ForIntervalColumn(k, a, [&](int column) { gradient[column] += ds(nx_, a); });
    }
  }
}

void MultipleShootingProgram::AddDefects(const PhaseWorkspace& base, std::span<double> c) const {
  const auto& work = static_cast<const Workspace&>(base);
  for (int k = 0; k < intervals(); ++k) {
    for (int i = 0; i < nx_; ++i) {
      c[k * nx_ + i] = work.point[layout_.state_column(k + 1) + i] - work.end_states[k * (nx_ + 1) + i];
    }
  }
}

Trajectory MultipleShootingProgram::Recover(std::span<const double> x,
                                            std::span<const double> /*multipliers*/) const {
  Workspace work(*this, num_variables());
  Prepare(x, false, work);
  const int intervals = this->intervals();
  const double t0 = T0(work), duration = Tf(work) - t0;
  const auto time = [&](double tau) { return t0 + tau * duration; };
  Trajectory trajectory = StartTrajectory(work);
  trajectory.t0 = t0;
  trajectory.tf = Tf(work);
  NodeValues& nodes = trajectory.nodes;
  nodes.states.resize(intervals + 1, nx_);
  nodes.controls.resize(intervals + 1, nu_);
  for (int j = 0; j <= intervals; ++j) {
    nodes.times.push_back(time(node(j).tau));
    for (int i = 0; i < nx_; ++i) nodes.states(j, i) = work.point[layout_.state_column(j) + i];
    for (int i = 0; i < nu_; ++i) {
      nodes.controls(j, i) = work.point[layout_.control_column(node(j).control_of_point) + i];
    }
  }

  const int m_steps = options_.substeps;
  std::vector<double> samples;
  std::vector<double> rate_a(nx_), rate_b(nx_);
  for (int k = 0; k < intervals; ++k) {
    Eigen::MatrixXd control(2, nu_);  // The interval's end values (equal if constant).
    for (int i = 0; i < nu_; ++i) {
      control(0, i) = work.point[layout_.control_column(k) + i];
      control(1, i) = work.point[layout_.control_column(linear_control() ? k + 1 : k) + i];
    }
    trajectory.control.AddPiece({time(node(k).tau), time(node(k + 1).tau)}, control);
    samples.clear();
    Integrate(k, false, work, &samples);
    const auto substep_time = [&](int m) {
      return m == m_steps ? time(node(k + 1).tau)
                          : time(node(k).tau + (node(k + 1).tau - node(k).tau) * m / m_steps);
    };
    const auto rate = [&](int m, double t, std::vector<double>& out) {
      for (int i = 0; i < nx_; ++i) work.z[i] = samples[m * (nx_ + 1) + i];
      SetControl(k, static_cast<double>(m) / m_steps, work);
      work.z[point_size_ - 1] = t;  // p is still in z from Integrate.
      problem().PointValues(work.z, work.f);
      std::copy_n(work.f.begin(), nx_, out.begin());
    };
    for (int m = 0; m < m_steps; ++m) {
      const double ta = substep_time(m), tb = substep_time(m + 1);
      rate(m, ta, rate_a);
      rate(m + 1, tb, rate_b);
      // The Hermite cubic through (x_a, f_a), (x_b, f_b), sampled at theta = 0, 1/3, 2/3, 1.
      Eigen::MatrixXd values(4, nx_);
      std::vector<double> times(4);
      for (int j = 0; j < 4; ++j) {
        const double theta = j / 3.0;
        const double t2 = theta * theta, t3 = t2 * theta;
        const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + theta;
        const double h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
        times[j] = j == 3 ? tb : ta + theta * (tb - ta);
        for (int i = 0; i < nx_; ++i) {
          values(j, i) = h00 * samples[m * (nx_ + 1) + i] + h10 * (tb - ta) * rate_a[i] +
                         h01 * samples[(m + 1) * (nx_ + 1) + i] + h11 * (tb - ta) * rate_b[i];
        }
      }
      trajectory.state.AddPiece(std::move(times), std::move(values));
    }
  }
  return trajectory;
}

MultipleShooting::MultipleShooting(MultipleShootingOptions options) : options_(options) {
  options_.Validate();
}

std::string MultipleShooting::specification() const {
  return std::string(name()) +
         (options_.stepper == ShootingStepper::kRk4 ? ":stepper=rk4" : ":stepper=rkf78") +
         ":substeps=" + std::to_string(options_.substeps) +
         (options_.control == ShootingControl::kPiecewiseConstant ? ":control=constant"
                                                                  : ":control=linear");
}

NlpSizeEstimate MultipleShooting::EstimateSize(const Dimensions& dims, const Mesh& mesh) const {
  const double k = mesh.intervals(), nx = dims.states, nu = dims.controls, np = dims.parameters;
  const double controls = options_.control == ShootingControl::kPiecewiseLinear ? k + 1 : k;
  NlpSizeEstimate size;
  size.variables = (k + 1) * nx + controls * nu + np + 2;
  size.constraints = k * nx + (k + 1) * dims.path + dims.boundary;
  // Each continuity row depends on its interval's states, controls, parameters and times.
  size.jacobian_nonzeros = k * nx * (2 * nx + 2 * nu + np + 2) +
                           (k + 1) * dims.path * (nx + nu + np + 2) +
                           dims.boundary * (2 * nx + np + 2);
  size.factor_bytes = 8.0 * 20.0 * (2 * nx + nu) * (size.variables + size.constraints);
  return size;
}

std::unique_ptr<TranscribedNlp> MultipleShooting::DoTranscribe(const Problem& problem,
                                                               const Mesh& mesh) const {
  return std::make_unique<MultipleShootingProgram>(problem, mesh, options_);
}

}  // namespace ocplab::transcriptions
