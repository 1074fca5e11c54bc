#include "ocplab/transcriptions/multiple_shooting.h"

#include <algorithm>
#include <cmath>
#include <limits>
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

/// The nodes that carry a control: the first K for a constant control, all K + 1 for a linear.
std::vector<bool> ControlNodes(int intervals, ShootingControl control) {
  std::vector<bool> nodes(intervals + 1, true);
  if (control == ShootingControl::kPiecewiseConstant) nodes.back() = false;
  return nodes;
}
}  // namespace

void MultipleShootingOptions::Validate() const {
  if (substeps < 1) {
    throw InvalidInput("substeps", std::to_string(substeps), "an integer >= 1");
  }
}

/// Physical point, interval maps with their sensitivities, node and boundary functions, and
/// the integrator's scratch.
class MultipleShootingProgram::Workspace final : public NlpWorkspace {
 public:
  Workspace(const MultipleShootingProgram& program, int variables)
      : point(variables, 0.0),
        cached(variables, std::numeric_limits<double>::quiet_NaN()),
        end_states(program.intervals() * (program.nx_ + 1), 0.0),
        sensitivities(program.intervals()),
        node_values((program.intervals() + 1) * program.point_outputs_, 0.0),
        node_jacobians(node_values.size() * program.point_size_, 0.0),
        boundary_values(program.boundary_outputs_, 0.0),
        boundary_jacobian(program.boundary_outputs_ * program.boundary_size_, 0.0),
        z(program.point_size_),
        w(program.boundary_size_),
        f(program.point_outputs_),
        jacobian(program.point_outputs_, program.point_size_),
        ode((program.nx_ + 1) * (1 + program.ny_), 0.0) {
    for (auto& m : sensitivities) m = Eigen::MatrixXd::Zero(program.nx_ + 1, program.ny_);
  }

  std::vector<double> point;   ///< Physical variables.
  std::vector<double> cached;  ///< NLP point the evaluations below belong to.
  bool have_values = false, have_jacobians = false;
  std::vector<double> end_states;             ///< Per interval: [Phi_k; Q_k].
  std::vector<Eigen::MatrixXd> sensitivities;  ///< Per interval: d [Phi_k; Q_k] / d y_k.
  std::vector<double> node_values, node_jacobians;  ///< Per node: F and dF/dz (path only).
  std::vector<double> boundary_values, boundary_jacobian;
  // Integrator scratch: z = [x, u, p, t], F and dF/dz, the ODE state [s; S] (S column-major)
  // and one stepper per (method, with or without S): odeint sizes its stages once.
  std::vector<double> z, w, f;
  RowMajorMatrix jacobian;
  OdeState ode, ode_values;
  odeint::runge_kutta4<OdeState> rk4, rk4_values;
  odeint::runge_kutta_fehlberg78<OdeState> rkf78, rkf78_values;
};

MultipleShootingProgram::MultipleShootingProgram(const Problem& problem, const Mesh& mesh,
                                                 MultipleShootingOptions options)
    : TranscribedNlp(problem),
      tau_(mesh.breaks),
      options_((options.Validate(), options)),
      layout_(problem, ControlNodes(static_cast<int>(mesh.breaks.size()) - 1, options.control)) {
  OCPLAB_ASSERT(tau_.size() >= 2);
  const Dimensions& dims = problem.dimensions();
  nx_ = dims.states;
  nu_ = dims.controls;
  np_ = dims.parameters;
  ng_ = dims.path;
  nb_ = dims.boundary;
  point_size_ = problem.point_size();
  point_outputs_ = problem.point_outputs();
  boundary_size_ = problem.boundary_size();
  boundary_outputs_ = problem.boundary_outputs();
  y_parameter_ = nx_ + (options_.control == ShootingControl::kPiecewiseLinear ? 2 : 1) * nu_;
  ny_ = y_parameter_ + np_ + 2;
  BuildLayout();
  BuildBounds();
  initial_point_ = MultipleShootingProgram::InitialPointFrom(problem.setup().guess);
  BuildPattern();
}

void MultipleShootingProgram::BuildLayout() {
  const int intervals = this->intervals();
  const PhaseSetup& setup = problem().setup();
  int row = intervals * nx_;
  path_row_.assign(intervals + 1, -1);
  for (int k = 0; k <= intervals && ng_ > 0; ++k) {
    path_row_[k] = row;
    row += ng_;
  }
  boundary_row_ = row;
  row += nb_;

  variable_lower_ = layout_.lower();
  variable_upper_ = layout_.upper();
  constraint_lower_.resize(row);
  constraint_upper_.resize(row);
  constraint_scale_ = Eigen::VectorXd::Ones(row);
  const Scales& scales = setup.scales;
  for (int k = 0; k < intervals && !scales.states.empty(); ++k) {
    for (int i = 0; i < nx_; ++i) constraint_scale_[k * nx_ + i] = 1.0 / scales.states[i];
  }
  objective_scale_ = scales.objective;
}

void MultipleShootingProgram::BuildBounds() {
  const PhaseSetup& setup = problem().setup();
  const int intervals = this->intervals();
  constraint_lower_.setZero();
  constraint_upper_.setZero();
  for (int k = 0; k <= intervals; ++k) {
    for (int g = 0; g < ng_ && path_row_[k] >= 0; ++g) {
      constraint_lower_[path_row_[k] + g] = setup.path.lower[g];
      constraint_upper_[path_row_[k] + g] = setup.path.upper[g];
    }
  }
  for (int g = 0; g < nb_; ++g) {
    constraint_lower_[boundary_row_ + g] = setup.boundary.lower[g];
    constraint_upper_[boundary_row_ + g] = setup.boundary.upper[g];
  }
}

Eigen::VectorXd MultipleShootingProgram::InitialPointFrom(const InitialGuess& guess) const {
  Eigen::VectorXd point(num_variables());
  std::vector<double> x(nx_), u(nu_);
  const auto time = [&](double tau) { return guess.t0 + tau * (guess.tf - guess.t0); };
  for (int k = 0; k <= intervals(); ++k) {
    guess.at(time(tau_[k]), x, u);
    for (int i = 0; i < nx_; ++i) point[layout_.state_column(k) + i] = x[i];
    if (linear_control()) {
      for (int i = 0; i < nu_; ++i) point[layout_.control_column(k) + i] = u[i];
      continue;
    }
    if (k == intervals()) continue;
    // The control of an interval from the guess at its midpoint.
    guess.at(time(0.5 * (tau_[k] + tau_[k + 1])), x, u);
    for (int i = 0; i < nu_; ++i) point[layout_.control_column(k) + i] = u[i];
  }
  for (int i = 0; i < np_; ++i) point[layout_.parameter_column() + i] = guess.parameters[i];
  if (layout_.t0_column() >= 0) point[layout_.t0_column()] = guess.t0;
  if (layout_.tf_column() >= 0) point[layout_.tf_column()] = guess.tf;
  return point.cwiseQuotient(layout_.scale());
}

void MultipleShootingProgram::BuildPattern() {
  Workspace work(*this, num_variables());
  PatternRecorder jacobian;
  EmitJacobian(work, jacobian);
  jacobian_pattern_ = jacobian.Finish(jacobian_slots_);
  jacobian_factor_.resize(jacobian_pattern_.nonzeros());
  for (int k = 0; k < jacobian_pattern_.nonzeros(); ++k) {
    jacobian_factor_[k] = constraint_scale_[jacobian_pattern_.rows[k]] *
                          layout_.scale()[jacobian_pattern_.cols[k]];
  }
  // No Hessian: hessian_pattern_ stays empty (has_hessian() is false).
}

std::unique_ptr<NlpWorkspace> MultipleShootingProgram::MakeWorkspace() const {
  return std::make_unique<Workspace>(*this, num_variables());
}

double MultipleShootingProgram::T0(const Workspace& work) const { return layout_.T0(work.point); }

double MultipleShootingProgram::Tf(const Workspace& work) const { return layout_.Tf(work.point); }

int MultipleShootingProgram::NodeControl(int node) const {
  return linear_control() ? node : std::min(node, intervals() - 1);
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
  const double dtau = tau_[k + 1] - tau_[k];
  const double scale = dtau * duration;  // T = dt / dsigma
  const int n = nx_ + 1, c_t0 = ny_ - 2, c_tf = ny_ - 1, c_time = point_size_ - 1;
  const std::vector<double>& y = work.point;
  std::copy_n(y.begin() + layout_.parameter_column(), np_, work.z.begin() + nx_ + nu_);
  const std::span<double> jacobian_span(work.jacobian.data(), work.jacobian.size());

  // ds/dsigma = T F and, with sensitivities, the variational equation (header comment).
  const auto system = [&](const OdeState& state, OdeState& rate, double sigma) {
    for (int i = 0; i < nx_; ++i) work.z[i] = state[i];
    SetControl(k, sigma, work);
    const double theta = tau_[k] + sigma * dtau;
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

void MultipleShootingProgram::Prepare(std::span<const double> x, bool jacobians,
                                      Workspace& work) const {
  const bool same = std::equal(x.begin(), x.end(), work.cached.begin());
  if (same && work.have_values && (!jacobians || work.have_jacobians)) return;
  if (!same) {
    std::copy(x.begin(), x.end(), work.cached.begin());
    for (int c = 0; c < num_variables(); ++c) work.point[c] = layout_.scale()[c] * x[c];
    work.have_values = work.have_jacobians = false;
  }
  for (int k = 0; k < intervals(); ++k) Integrate(k, jacobians, work);
  const std::vector<double>& y = work.point;
  const double t0 = T0(work), duration = Tf(work) - t0;
  for (int node = 0; node <= intervals() && ng_ > 0; ++node) {
    std::copy_n(y.begin() + layout_.state_column(node), nx_, work.z.begin());
    std::copy_n(y.begin() + layout_.control_column(NodeControl(node)), nu_, work.z.begin() + nx_);
    std::copy_n(y.begin() + layout_.parameter_column(), np_, work.z.begin() + nx_ + nu_);
    work.z[point_size_ - 1] = t0 + tau_[node] * duration;
    const std::span<double> values(work.node_values.data() + node * point_outputs_,
                                   point_outputs_);
    if (jacobians) {
      problem().PointJacobian(
          work.z, values,
          std::span<double>(work.node_jacobians.data() + node * point_outputs_ * point_size_,
                            point_outputs_ * point_size_));
    } else {
      problem().PointValues(work.z, values);
    }
  }
  layout_.BoundaryPoint(y, work.w);
  if (jacobians) {
    problem().BoundaryJacobian(work.w, work.boundary_values, work.boundary_jacobian);
  } else {
    problem().BoundaryValues(work.w, work.boundary_values);
  }
  work.have_values = true;
  work.have_jacobians = work.have_jacobians || jacobians;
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

template <typename Visit>
void MultipleShootingProgram::ForNodeColumns(int node, int a, Visit&& visit) const {
  if (a < nx_) {
    visit(layout_.state_column(node) + a, 1.0);
  } else if (a < nx_ + nu_) {
    visit(layout_.control_column(NodeControl(node)) + a - nx_, 1.0);
  } else if (a < nx_ + nu_ + np_) {
    visit(layout_.parameter_column() + a - nx_ - nu_, 1.0);
  } else {
    if (layout_.t0_column() >= 0) visit(layout_.t0_column(), 1.0 - tau_[node]);
    if (layout_.tf_column() >= 0) visit(layout_.tf_column(), tau_[node]);
  }
}

template <typename Sink>
void MultipleShootingProgram::EmitJacobian(const Workspace& work, Sink& sink) const {
  // Continuity x_{k+1} - Phi_k: every entry of the dense sensitivity block.
  for (int k = 0; k < intervals(); ++k) {
    const Eigen::MatrixXd& ds = work.sensitivities[k];
    for (int i = 0; i < nx_; ++i) {
      const int row = k * nx_ + i;
      sink.Add(row, layout_.state_column(k + 1) + i, 1.0);
      for (int a = 0; a < ny_; ++a) {
        ForIntervalColumn(k, a, [&](int column) { sink.Add(row, column, -ds(i, a)); });
      }
    }
  }
  for (int node = 0; node <= intervals() && ng_ > 0; ++node) {
    const double* jac = work.node_jacobians.data() + node * point_outputs_ * point_size_;
    for (int g = 0; g < ng_; ++g) {
      const double* row = jac + (nx_ + 1 + g) * point_size_;
      for (int a = 0; a < point_size_; ++a) {
        ForNodeColumns(node, a, [&](int column, double m) {
          sink.Add(path_row_[node] + g, column, row[a] * m);
        });
      }
    }
  }
  for (int g = 0; g < nb_; ++g) {
    const double* row = work.boundary_jacobian.data() + (1 + g) * boundary_size_;
    for (int a = 0; a < boundary_size_; ++a) {
      layout_.ForBoundaryColumn(a, [&](int column) { sink.Add(boundary_row_ + g, column, row[a]); });
    }
  }
}

bool MultipleShootingProgram::DoObjective(std::span<const double> x, NlpWorkspace& base,
                                          double& f) const {
  auto& work = static_cast<Workspace&>(base);
  Prepare(x, false, work);
  double integral = 0.0;
  for (int k = 0; k < intervals(); ++k) integral += work.end_states[k * (nx_ + 1) + nx_];
  f = (work.boundary_values[0] + integral) / objective_scale_;
  return true;
}

bool MultipleShootingProgram::DoGradient(std::span<const double> x, NlpWorkspace& base,
                                         std::span<double> gradient) const {
  auto& work = static_cast<Workspace&>(base);
  Prepare(x, true, work);
  std::fill(gradient.begin(), gradient.end(), 0.0);
  for (int a = 0; a < boundary_size_; ++a) {
    layout_.ForBoundaryColumn(a, [&](int column) { gradient[column] += work.boundary_jacobian[a]; });
  }
  for (int k = 0; k < intervals(); ++k) {
    const Eigen::MatrixXd& ds = work.sensitivities[k];
    for (int a = 0; a < ny_; ++a) {
      ForIntervalColumn(k, a, [&](int column) { gradient[column] += ds(nx_, a); });
    }
  }
  for (int c = 0; c < num_variables(); ++c) gradient[c] *= layout_.scale()[c] / objective_scale_;
  return true;
}

bool MultipleShootingProgram::DoConstraints(std::span<const double> x, NlpWorkspace& base,
                                            std::span<double> c) const {
  auto& work = static_cast<Workspace&>(base);
  Prepare(x, false, work);
  for (int k = 0; k < intervals(); ++k) {
    for (int i = 0; i < nx_; ++i) {
      c[k * nx_ + i] = work.point[layout_.state_column(k + 1) + i] - work.end_states[k * (nx_ + 1) + i];
    }
  }
  for (int node = 0; node <= intervals() && ng_ > 0; ++node) {
    const double* g = work.node_values.data() + node * point_outputs_ + nx_ + 1;
    std::copy_n(g, ng_, c.begin() + path_row_[node]);
  }
  std::copy_n(work.boundary_values.begin() + 1, nb_, c.begin() + boundary_row_);
  for (int r = 0; r < num_constraints(); ++r) c[r] *= constraint_scale_[r];
  return true;
}

bool MultipleShootingProgram::DoJacobianValues(std::span<const double> x, NlpWorkspace& base,
                                               std::span<double> values) const {
  auto& work = static_cast<Workspace&>(base);
  Prepare(x, true, work);
  ValueAccumulator sink(jacobian_slots_, values);
  EmitJacobian(work, sink);
  sink.Finish();
  for (int k = 0; k < jacobian_pattern_.nonzeros(); ++k) values[k] *= jacobian_factor_[k];
  return true;
}

Trajectory MultipleShootingProgram::Recover(std::span<const double> x,
                                            std::span<const double> /*multipliers*/) const {
  Workspace work(*this, num_variables());
  Prepare(x, false, work);
  const int intervals = this->intervals();
  const double t0 = T0(work), duration = Tf(work) - t0;
  const auto time = [&](double tau) { return t0 + tau * duration; };
  Trajectory trajectory;
  trajectory.t0 = t0;
  trajectory.tf = Tf(work);
  trajectory.state = PiecewisePolynomial(nx_);
  trajectory.control = PiecewisePolynomial(nu_);
  trajectory.parameters.assign(work.point.begin() + layout_.parameter_column(),
                               work.point.begin() + layout_.parameter_column() + np_);
  NodeValues& nodes = trajectory.nodes;
  nodes.states.resize(intervals + 1, nx_);
  nodes.controls.resize(intervals + 1, nu_);
  for (int node = 0; node <= intervals; ++node) {
    nodes.times.push_back(time(tau_[node]));
    for (int i = 0; i < nx_; ++i) nodes.states(node, i) = work.point[layout_.state_column(node) + i];
    for (int i = 0; i < nu_; ++i) {
      nodes.controls(node, i) = work.point[layout_.control_column(NodeControl(node)) + i];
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
    trajectory.control.AddPiece({time(tau_[k]), time(tau_[k + 1])}, control);
    samples.clear();
    Integrate(k, false, work, &samples);
    const auto substep_time = [&](int m) {
      return m == m_steps ? time(tau_[k + 1])
                          : time(tau_[k] + (tau_[k + 1] - tau_[k]) * m / m_steps);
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
