#include "ocplab/transcriptions/collocation_program.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ocplab/core/error.h"
#include "ocplab/core/sparse_assembly.h"

namespace ocplab::transcriptions {

/// Physical point, and the point and boundary functions evaluated at it.
class CollocationProgram::Workspace final : public NlpWorkspace {
 public:
  Workspace(const CollocationProgram& program, int variables)
      : point(variables, 0.0),
        cached(variables, std::numeric_limits<double>::quiet_NaN()),
        values(program.evaluated_nodes_.size() * program.point_outputs_, 0.0),
        jacobians(values.size() * program.point_size_, 0.0),
        boundary_values(program.boundary_outputs_, 0.0),
        boundary_jacobian(program.boundary_outputs_ * program.boundary_size_, 0.0),
        z(program.point_size_),
        w(program.boundary_size_),
        phi_weights(program.point_outputs_),
        psi_weights(program.point_outputs_),
        phi_gradient(program.point_size_),
        psi_gradient(program.point_size_),
        phi_hessian(program.point_size_ * program.point_size_, 0.0),
        psi_hessian(program.point_size_ * program.point_size_, 0.0),
        boundary_weights(program.boundary_outputs_),
        boundary_gradient(program.boundary_size_),
        boundary_hessian(program.boundary_size_ * program.boundary_size_, 0.0),
        lambda(program.num_constraints(), 0.0),
        rho(program.problem().running_residuals(), 0.0),
        rho_jacobian(rho.size() * program.point_size_, 0.0) {}

  std::vector<double> point;   ///< Physical variables.
  std::vector<double> cached;  ///< NLP point the evaluations below belong to.
  bool have_values = false, have_jacobians = false;
  std::vector<double> values, jacobians;  ///< Per evaluated node: F and dF/dz.
  std::vector<double> boundary_values, boundary_jacobian;
  // Scratch for the Hessian.
  std::vector<double> z, w, phi_weights, psi_weights, phi_gradient, psi_gradient;
  std::vector<double> phi_hessian, psi_hessian;
  std::vector<double> boundary_weights, boundary_gradient, boundary_hessian;
  std::vector<double> lambda;  ///< Physical multipliers.
  // Scratch for the residual form: r(z) and dr/dz at one node.
  std::vector<double> rho, rho_jacobian;
};

CollocationProgram::CollocationProgram(const Problem& problem, CollocationScheme scheme)
    : TranscribedNlp(problem),
      scheme_(std::move(scheme)),
      layout_(problem, std::vector<bool>(scheme_.evaluated.begin(), scheme_.evaluated.end())) {
  scheme_.CheckConsistency();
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
  BuildLayout();
  BuildBounds();
  initial_point_ = CollocationProgram::InitialPointFrom(problem.setup().guess);
  BuildPatterns();
  BuildResiduals();
}

void CollocationProgram::BuildLayout() {
  const int n = scheme_.num_nodes();
  const PhaseSetup& setup = problem().setup();
  evaluated_index_.assign(n, -1);
  rates_by_node_.assign(n, {});
  for (int j = 0; j < n; ++j) {
    if (scheme_.evaluated[j]) {
      evaluated_index_[j] = static_cast<int>(evaluated_nodes_.size());
      evaluated_nodes_.push_back(j);
    }
  }
  for (const auto& c : scheme_.rate_coefficients) rates_by_node_[c.node].push_back({c.row, c.value});

  int row = scheme_.num_defect_rows * nx_;
  path_row_.assign(n, -1);
  for (int j = 0; j < n; ++j) {
    if (scheme_.path[j] && ng_ > 0) {
      path_row_[j] = row;
      row += ng_;
    }
  }
  boundary_row_ = row;
  row += nb_;

  variable_lower_ = layout_.lower();
  variable_upper_ = layout_.upper();
  constraint_lower_.resize(row);
  constraint_upper_.resize(row);
  constraint_scale_ = Eigen::VectorXd::Ones(row);
  const Scales& scales = setup.scales;
  for (int r = 0; r < scheme_.num_defect_rows && !scales.states.empty(); ++r) {
    for (int i = 0; i < nx_; ++i) constraint_scale_[r * nx_ + i] = 1.0 / scales.states[i];
  }
  objective_scale_ = scales.objective;
}

void CollocationProgram::BuildBounds() {
  const PhaseSetup& setup = problem().setup();
  const int n = scheme_.num_nodes();
  constraint_lower_.setZero();
  constraint_upper_.setZero();
  for (int j = 0; j < n; ++j) {
    for (int k = 0; k < ng_ && path_row_[j] >= 0; ++k) {
      constraint_lower_[path_row_[j] + k] = setup.path.lower[k];
      constraint_upper_[path_row_[j] + k] = setup.path.upper[k];
    }
  }
  for (int k = 0; k < nb_; ++k) {
    constraint_lower_[boundary_row_ + k] = setup.boundary.lower[k];
    constraint_upper_[boundary_row_ + k] = setup.boundary.upper[k];
  }
}

Eigen::VectorXd CollocationProgram::InitialPointFrom(const InitialGuess& guess) const {
  Eigen::VectorXd point(num_variables());
  std::vector<double> x(nx_), u(nu_);
  for (int j = 0; j < scheme_.num_nodes(); ++j) {
    guess.at(guess.t0 + scheme_.tau[j] * (guess.tf - guess.t0), x, u);
    for (int i = 0; i < nx_; ++i) point[layout_.state_column(j) + i] = x[i];
    for (int i = 0; i < nu_ && layout_.control_column(j) >= 0; ++i) {
      point[layout_.control_column(j) + i] = u[i];
    }
  }
  for (int i = 0; i < np_; ++i) point[layout_.parameter_column() + i] = guess.parameters[i];
  if (layout_.t0_column() >= 0) point[layout_.t0_column()] = guess.t0;
  if (layout_.tf_column() >= 0) point[layout_.tf_column()] = guess.tf;
  return point.cwiseQuotient(layout_.scale());
}

void CollocationProgram::BuildPatterns() {
  Workspace work(*this, num_variables());
  PatternRecorder jacobian;
  EmitJacobian(work, jacobian);
  jacobian_pattern_ = jacobian.Finish(jacobian_slots_);
  PatternRecorder hessian;
  EmitHessian(work, 1.0, /*structural=*/true, hessian);
  hessian_pattern_ = hessian.Finish(hessian_slots_);

  jacobian_factor_.resize(jacobian_pattern_.nonzeros());
  for (int k = 0; k < jacobian_pattern_.nonzeros(); ++k) {
    jacobian_factor_[k] = constraint_scale_[jacobian_pattern_.rows[k]] *
                          layout_.scale()[jacobian_pattern_.cols[k]];
  }
  hessian_factor_.resize(hessian_pattern_.nonzeros());
  for (int k = 0; k < hessian_pattern_.nonzeros(); ++k) {
    hessian_factor_[k] =
        layout_.scale()[hessian_pattern_.rows[k]] * layout_.scale()[hessian_pattern_.cols[k]];
  }
}

std::unique_ptr<NlpWorkspace> CollocationProgram::MakeWorkspace() const {
  return std::make_unique<Workspace>(*this, num_variables());
}

double CollocationProgram::Duration(const Workspace& work) const {
  return layout_.Tf(work.point) - layout_.T0(work.point);
}

double CollocationProgram::NodeTime(int node, const Workspace& work) const {
  return layout_.T0(work.point) + scheme_.tau[node] * Duration(work);
}

void CollocationProgram::Prepare(std::span<const double> x, bool jacobians,
                                 Workspace& work) const {
  const bool same = std::equal(x.begin(), x.end(), work.cached.begin());
  if (same && work.have_values && (!jacobians || work.have_jacobians)) return;
  if (!same) {
    std::copy(x.begin(), x.end(), work.cached.begin());
    for (int c = 0; c < num_variables(); ++c) work.point[c] = layout_.scale()[c] * x[c];
    work.have_values = work.have_jacobians = false;
  }
  const std::vector<double>& y = work.point;
  for (size_t k = 0; k < evaluated_nodes_.size(); ++k) {
    const int j = evaluated_nodes_[k];
    std::copy_n(y.begin() + layout_.state_column(j), nx_, work.z.begin());
    std::copy_n(y.begin() + layout_.control_column(j), nu_, work.z.begin() + nx_);
    std::copy_n(y.begin() + layout_.parameter_column(), np_, work.z.begin() + nx_ + nu_);
    work.z[point_size_ - 1] = NodeTime(j, work);
    const std::span<double> values(work.values.data() + k * point_outputs_, point_outputs_);
    if (jacobians) {
      problem().PointJacobian(
          work.z, values,
          std::span<double>(work.jacobians.data() + k * point_outputs_ * point_size_,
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
void CollocationProgram::ForPointColumns(int node, int a, Visit&& visit) const {
  if (a < nx_) {
    visit(layout_.state_column(node) + a, 1.0);
  } else if (a < nx_ + nu_) {
    visit(layout_.control_column(node) + a - nx_, 1.0);
  } else if (a < nx_ + nu_ + np_) {
    visit(layout_.parameter_column() + a - nx_ - nu_, 1.0);
  } else {
    if (layout_.t0_column() >= 0) visit(layout_.t0_column(), 1.0 - scheme_.tau[node]);
    if (layout_.tf_column() >= 0) visit(layout_.tf_column(), scheme_.tau[node]);
  }
}

template <typename Sink>
void CollocationProgram::EmitJacobian(const Workspace& work, Sink& sink) const {
  const double duration = Duration(work);
  for (const auto& c : scheme_.state_coefficients) {
    for (int i = 0; i < nx_; ++i) sink.Add(c.row * nx_ + i, layout_.state_column(c.node) + i, c.value);
  }
  // Rate terms -T B_rj f_i(z_j) and, at path nodes, g(z_j).
  for (int j = 0; j < scheme_.num_nodes(); ++j) {
    const int k = evaluated_index_[j];
    if (k < 0) continue;
    const double* f = work.values.data() + k * point_outputs_;
    const double* jac = work.jacobians.data() + k * point_outputs_ * point_size_;
    for (const auto& [row, b] : rates_by_node_[j]) {
      for (int i = 0; i < nx_; ++i) {
        const int r = row * nx_ + i;
        for (int a = 0; a < point_size_; ++a) {
          ForPointColumns(j, a, [&](int column, double m) {
            sink.Add(r, column, -duration * b * jac[i * point_size_ + a] * m);
          });
        }
        if (layout_.t0_column() >= 0) sink.Add(r, layout_.t0_column(), b * f[i]);
        if (layout_.tf_column() >= 0) sink.Add(r, layout_.tf_column(), -b * f[i]);
      }
    }
    for (int g = 0; g < ng_ && path_row_[j] >= 0; ++g) {
      const double* row = jac + (nx_ + 1 + g) * point_size_;
      for (int a = 0; a < point_size_; ++a) {
        ForPointColumns(j, a, [&](int column, double m) {
          sink.Add(path_row_[j] + g, column, row[a] * m);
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

template <typename Sink>
void CollocationProgram::EmitHessian(Workspace& work, double sigma, bool structural,
                                     Sink& sink) const {
  const double duration = Duration(work);
  const auto add_lower = [&](int row, int column, double value) {
    if (row >= column) sink.Add(row, column, value);
  };
  const std::vector<double>& y = work.point;
  for (int j = 0; j < scheme_.num_nodes(); ++j) {
    if (evaluated_index_[j] < 0) continue;
    if (!structural) {
      // phi = -sum_r lambda_r B_rj . f + sigma q_j L;  psi = mu_j . g.
      std::fill(work.phi_weights.begin(), work.phi_weights.end(), 0.0);
      std::fill(work.psi_weights.begin(), work.psi_weights.end(), 0.0);
      for (const auto& [row, b] : rates_by_node_[j]) {
        for (int i = 0; i < nx_; ++i) work.phi_weights[i] -= work.lambda[row * nx_ + i] * b;
      }
      work.phi_weights[nx_] = sigma * scheme_.quadrature[j];
      bool has_psi = false;
      for (int g = 0; g < ng_ && path_row_[j] >= 0; ++g) {
        work.psi_weights[nx_ + 1 + g] = work.lambda[path_row_[j] + g];
        has_psi = has_psi || work.lambda[path_row_[j] + g] != 0.0;
      }
      std::copy_n(y.begin() + layout_.state_column(j), nx_, work.z.begin());
      std::copy_n(y.begin() + layout_.control_column(j), nu_, work.z.begin() + nx_);
      std::copy_n(y.begin() + layout_.parameter_column(), np_, work.z.begin() + nx_ + nu_);
      work.z[point_size_ - 1] = NodeTime(j, work);
      problem().PointHessian(work.z, work.phi_weights, work.phi_gradient, work.phi_hessian);
      if (has_psi) {
        problem().PointHessian(work.z, work.psi_weights, work.psi_gradient, work.psi_hessian);
      } else {
        std::fill(work.psi_hessian.begin(), work.psi_hessian.end(), 0.0);
      }
    }
    // M^T (T H_phi + H_psi) M, lower triangle.
    for (int a = 0; a < point_size_; ++a) {
      for (int b = 0; b < point_size_; ++b) {
        const double h = duration * work.phi_hessian[a * point_size_ + b] +
                         work.psi_hessian[a * point_size_ + b];
        ForPointColumns(j, a, [&](int row, double ma) {
          ForPointColumns(j, b, [&](int column, double mb) { add_lower(row, column, ma * mb * h); });
        });
      }
    }
    // e (M^T grad phi)^T + (M^T grad phi) e^T, with e = dT/dy: -1 at t0, +1 at tf.
    for (const auto& [time_column, e] : {std::pair{layout_.t0_column(), -1.0}, std::pair{layout_.tf_column(), 1.0}}) {
      if (time_column < 0) continue;
      for (int a = 0; a < point_size_; ++a) {
        ForPointColumns(j, a, [&](int column, double m) {
          const double value = e * m * work.phi_gradient[a];
          add_lower(time_column, column, value);
          add_lower(column, time_column, value);
        });
      }
    }
  }
  // Boundary: sigma Phi + lambda_b . b.
  if (!structural) {
    work.boundary_weights[0] = sigma;
    for (int g = 0; g < nb_; ++g) work.boundary_weights[1 + g] = work.lambda[boundary_row_ + g];
    problem().BoundaryHessian(work.w, work.boundary_weights, work.boundary_gradient,
                              work.boundary_hessian);
  }
  for (int a = 0; a < boundary_size_; ++a) {
    for (int b = 0; b < boundary_size_; ++b) {
      const double h = work.boundary_hessian[a * boundary_size_ + b];
      layout_.ForBoundaryColumn(a, [&](int row) {
        layout_.ForBoundaryColumn(b, [&](int column) { add_lower(row, column, h); });
      });
    }
  }
}

void CollocationProgram::BuildResiduals() {
  const int m = problem().running_residuals();
  if (m == 0 || problem().has_terminal_cost() || layout_.t0_column() >= 0 || layout_.tf_column() >= 0 ||
      !(objective_scale_ > 0.0)) {
    return;  // no least-squares form: num_residuals_ stays 0
  }
  const TimeBounds& time = problem().setup().time;
  const double duration = time.tf_lower - time.t0_lower;
  for (size_t k = 0; k < evaluated_nodes_.size(); ++k) {
    const double q = scheme_.quadrature[evaluated_nodes_[k]];
    if (q < 0.0) return;  // a negative weight has no square root: no least-squares form
  }
  residual_nodes_.clear();
  residual_weights_.clear();
  for (size_t k = 0; k < evaluated_nodes_.size(); ++k) {
    const double q = scheme_.quadrature[evaluated_nodes_[k]];
    if (q == 0.0) continue;
    residual_nodes_.push_back(static_cast<int>(k));
    residual_weights_.push_back(std::sqrt(duration * q / objective_scale_));
  }
  SparsityPattern pattern;
  int row = 0;
  for (const int k : residual_nodes_) {
    for (int i = 0; i < m; ++i, ++row) {
      for (int a = 0; a < point_size_; ++a) {
        ForPointColumns(evaluated_nodes_[k], a, [&](int column, double) {
          pattern.rows.push_back(row);
          pattern.cols.push_back(column);
        });
      }
    }
  }
  num_residuals_ = row;
  residual_pattern_ = std::move(pattern);
}

bool CollocationProgram::EvaluateResiduals(std::span<const double> x, Workspace& work,
                                           std::span<double> r,
                                           std::span<double> values) const {
  Prepare(x, false, work);
  const std::vector<double>& y = work.point;
  const int m = problem().running_residuals();
  int row = 0, value = 0;
  for (size_t n = 0; n < residual_nodes_.size(); ++n) {
    const int j = evaluated_nodes_[residual_nodes_[n]];
    std::copy_n(y.begin() + layout_.state_column(j), nx_, work.z.begin());
    std::copy_n(y.begin() + layout_.control_column(j), nu_, work.z.begin() + nx_);
    std::copy_n(y.begin() + layout_.parameter_column(), np_, work.z.begin() + nx_ + nu_);
    work.z[point_size_ - 1] = NodeTime(j, work);
    problem().RunningResidualJacobian(work.z, work.rho, work.rho_jacobian);
    const double weight = residual_weights_[n];
    for (int i = 0; i < m; ++i, ++row) {
      if (!r.empty()) r[row] = weight * work.rho[i];
      if (values.empty()) continue;
      for (int a = 0; a < point_size_; ++a) {
        ForPointColumns(j, a, [&](int column, double coefficient) {
          values[value++] = weight * work.rho_jacobian[i * point_size_ + a] * coefficient *
                            layout_.scale()[column];
        });
      }
    }
  }
  return true;
}

bool CollocationProgram::DoResiduals(std::span<const double> x, NlpWorkspace& base,
                                     std::span<double> r) const {
  return EvaluateResiduals(x, static_cast<Workspace&>(base), r, {});
}

bool CollocationProgram::DoResidualJacobianValues(std::span<const double> x, NlpWorkspace& base,
                                                  std::span<double> values) const {
  return EvaluateResiduals(x, static_cast<Workspace&>(base), {}, values);
}

bool CollocationProgram::DoObjective(std::span<const double> x, NlpWorkspace& base,
                                     double& f) const {
  auto& work = static_cast<Workspace&>(base);
  Prepare(x, false, work);
  double integral = 0.0;
  for (size_t k = 0; k < evaluated_nodes_.size(); ++k) {
    integral += scheme_.quadrature[evaluated_nodes_[k]] * work.values[k * point_outputs_ + nx_];
  }
  f = (work.boundary_values[0] + Duration(work) * integral) / objective_scale_;
  return true;
}

bool CollocationProgram::DoGradient(std::span<const double> x, NlpWorkspace& base,
                                    std::span<double> gradient) const {
  auto& work = static_cast<Workspace&>(base);
  Prepare(x, true, work);
  std::fill(gradient.begin(), gradient.end(), 0.0);
  const double duration = Duration(work);
  for (int a = 0; a < boundary_size_; ++a) {
    layout_.ForBoundaryColumn(a, [&](int column) { gradient[column] += work.boundary_jacobian[a]; });
  }
  for (size_t k = 0; k < evaluated_nodes_.size(); ++k) {
    const int j = evaluated_nodes_[k];
    const double q = scheme_.quadrature[j];
    if (q == 0.0) continue;
    const double* dl = work.jacobians.data() + (k * point_outputs_ + nx_) * point_size_;
    for (int a = 0; a < point_size_; ++a) {
      ForPointColumns(j, a, [&](int column, double m) { gradient[column] += duration * q * dl[a] * m; });
    }
    const double l = work.values[k * point_outputs_ + nx_];
    if (layout_.t0_column() >= 0) gradient[layout_.t0_column()] -= q * l;
    if (layout_.tf_column() >= 0) gradient[layout_.tf_column()] += q * l;
  }
  for (int c = 0; c < num_variables(); ++c) gradient[c] *= layout_.scale()[c] / objective_scale_;
  return true;
}

bool CollocationProgram::DoConstraints(std::span<const double> x, NlpWorkspace& base,
                                       std::span<double> c) const {
  auto& work = static_cast<Workspace&>(base);
  Prepare(x, false, work);
  std::fill(c.begin(), c.end(), 0.0);
  const double duration = Duration(work);
  for (const auto& coefficient : scheme_.state_coefficients) {
    for (int i = 0; i < nx_; ++i) {
      c[coefficient.row * nx_ + i] +=
          coefficient.value * work.point[layout_.state_column(coefficient.node) + i];
    }
  }
  for (const auto& coefficient : scheme_.rate_coefficients) {
    const double* f = work.values.data() + evaluated_index_[coefficient.node] * point_outputs_;
    for (int i = 0; i < nx_; ++i) c[coefficient.row * nx_ + i] -= duration * coefficient.value * f[i];
  }
  for (int j = 0; j < scheme_.num_nodes(); ++j) {
    if (path_row_[j] < 0) continue;
    const double* g = work.values.data() + evaluated_index_[j] * point_outputs_ + nx_ + 1;
    std::copy_n(g, ng_, c.begin() + path_row_[j]);
  }
  std::copy_n(work.boundary_values.begin() + 1, nb_, c.begin() + boundary_row_);
  for (int r = 0; r < num_constraints(); ++r) c[r] *= constraint_scale_[r];
  return true;
}

bool CollocationProgram::DoJacobianValues(std::span<const double> x, NlpWorkspace& base,
                                          std::span<double> values) const {
  auto& work = static_cast<Workspace&>(base);
  Prepare(x, true, work);
  ValueAccumulator sink(jacobian_slots_, values);
  EmitJacobian(work, sink);
  sink.Finish();
  for (int k = 0; k < jacobian_pattern_.nonzeros(); ++k) values[k] *= jacobian_factor_[k];
  return true;
}

bool CollocationProgram::DoHessianValues(std::span<const double> x, double sigma,
                                         std::span<const double> lambda, NlpWorkspace& base,
                                         std::span<double> values) const {
  auto& work = static_cast<Workspace&>(base);
  Prepare(x, false, work);
  for (int r = 0; r < num_constraints(); ++r) work.lambda[r] = lambda[r] * constraint_scale_[r];
  ValueAccumulator sink(hessian_slots_, values);
  EmitHessian(work, sigma / objective_scale_, /*structural=*/false, sink);
  sink.Finish();
  for (int k = 0; k < hessian_pattern_.nonzeros(); ++k) values[k] *= hessian_factor_[k];
  return true;
}

Trajectory CollocationProgram::Recover(std::span<const double> x,
                                       std::span<const double> multipliers) const {
  Workspace work(*this, num_variables());
  Prepare(x, false, work);
  const int n = scheme_.num_nodes();
  CollocationSolution solution;
  solution.states.resize(n, nx_);
  solution.controls = Eigen::MatrixXd::Zero(n, nu_);
  solution.rates = Eigen::MatrixXd::Zero(n, nx_);
  for (int j = 0; j < n; ++j) {
    solution.times.push_back(NodeTime(j, work));
    for (int i = 0; i < nx_; ++i) solution.states(j, i) = work.point[layout_.state_column(j) + i];
    const int k = evaluated_index_[j];
    if (k < 0) continue;
    for (int i = 0; i < nu_; ++i) solution.controls(j, i) = work.point[layout_.control_column(j) + i];
    for (int i = 0; i < nx_; ++i) solution.rates(j, i) = work.values[k * point_outputs_ + i];
  }
  Trajectory trajectory;
  trajectory.t0 = solution.times.front();
  trajectory.tf = solution.times.back();
  trajectory.state = PiecewisePolynomial(nx_);
  trajectory.control = PiecewisePolynomial(nu_);
  trajectory.parameters.assign(work.point.begin() + layout_.parameter_column(),
                               work.point.begin() + layout_.parameter_column() + np_);
  trajectory.nodes.times = solution.times;
  trajectory.nodes.states = solution.states;
  trajectory.nodes.controls = solution.controls;
  trajectory.nodes.enforced = scheme_.path;
  scheme_.interpolate(scheme_, solution, trajectory);
  if (static_cast<int>(multipliers.size()) == num_constraints()) {
    trajectory.nodes.costates = Eigen::MatrixXd::Zero(n, nx_);
    for (const auto& c : scheme_.rate_coefficients) {
      for (int i = 0; i < nx_; ++i) {
        const int row = c.row * nx_ + i;
        trajectory.nodes.costates(c.node, i) -=
            c.value * multipliers[row] * constraint_scale_[row] * objective_scale_;
      }
    }
    for (int j = 0; j < n; ++j) {
      const double q = scheme_.quadrature[j];
      trajectory.nodes.costates.row(j) =
          q > 0.0 ? Eigen::VectorXd(trajectory.nodes.costates.row(j).transpose() / q)
                  : Eigen::VectorXd::Constant(nx_, std::numeric_limits<double>::quiet_NaN());
    }
  }
  return trajectory;
}

}  // namespace ocplab::transcriptions
