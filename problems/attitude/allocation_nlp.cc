#include "ocplab/problems/attitude/allocation_nlp.h"

#include <algorithm>

#include "ocplab/core/phase_setup.h"

namespace ocplab::problems::attitude {

AllocationNlp::AllocationNlp(const ThrusterSet& thrusters, AllocationObjective objective,
                             const Eigen::Vector3d& u, const Eigen::VectorXd& start,
                             double slack_weight)
    : n_(thrusters.size()),
      objective_(objective),
      limit_(thrusters.thrust_limit()),
      slack_weight_(slack_weight),
      d_(thrusters.torque_matrix()),
      axial_(thrusters.axial_thrust()) {
  burn_scale_ = 1.0 / (limit_ * axial_.sum());
  quadratic_scale_ = 1.0 / (n_ * limit_ * limit_);
  const int nv = n_ + 6;
  variable_lower_ = Eigen::VectorXd::Zero(nv);
  variable_upper_ = Eigen::VectorXd::Constant(nv, kInfinity);
  variable_upper_.head(n_).setConstant(limit_);
  constraint_lower_ = u;
  constraint_upper_ = u;
  initial_point_ = Eigen::VectorXd::Zero(nv);
  initial_point_.head(n_) = start.cwiseMax(0.0).cwiseMin(limit_);
  const Eigen::Vector3d residual = u - d_ * initial_point_.head(n_);
  initial_point_.segment(n_, 3) = residual.cwiseMax(0.0);
  initial_point_.segment(n_ + 3, 3) = (-residual).cwiseMax(0.0);
  for (int r = 0; r < 3; ++r) {
    for (int j = 0; j < n_; ++j) {
      jacobian_pattern_.rows.push_back(r);
      jacobian_pattern_.cols.push_back(j);
    }
    jacobian_pattern_.rows.insert(jacobian_pattern_.rows.end(), {r, r});
    jacobian_pattern_.cols.insert(jacobian_pattern_.cols.end(), {n_ + r, n_ + 3 + r});
  }
  for (int j = 0; j < n_; ++j) {
    hessian_pattern_.rows.push_back(j);
    hessian_pattern_.cols.push_back(j);
  }
}

bool AllocationNlp::DoObjective(std::span<const double> x, NlpWorkspace&, double& f) const {
  f = 0.0;
  for (int j = 0; j < n_; ++j) {
    f += objective_ == AllocationObjective::kMaximumBurn
             ? -burn_scale_ * axial_(j) * x[j]
             : 0.5 * quadratic_scale_ * (x[j] - limit_) * (x[j] - limit_);
  }
  for (int k = n_; k < n_ + 6; ++k) f += slack_weight_ * x[k];
  return true;
}

bool AllocationNlp::DoGradient(std::span<const double> x, NlpWorkspace&,
                               std::span<double> g) const {
  for (int j = 0; j < n_; ++j) {
    g[j] = objective_ == AllocationObjective::kMaximumBurn ? -burn_scale_ * axial_(j)
                                                           : quadratic_scale_ * (x[j] - limit_);
  }
  for (int k = n_; k < n_ + 6; ++k) g[k] = slack_weight_;
  return true;
}

bool AllocationNlp::DoConstraints(std::span<const double> x, NlpWorkspace&,
                                  std::span<double> c) const {
  for (int r = 0; r < 3; ++r) {
    c[r] = x[n_ + r] - x[n_ + 3 + r];
    for (int j = 0; j < n_; ++j) c[r] += d_(r, j) * x[j];
  }
  return true;
}

bool AllocationNlp::DoJacobianValues(std::span<const double>, NlpWorkspace&,
                                     std::span<double> values) const {
  int k = 0;
  for (int r = 0; r < 3; ++r) {
    for (int j = 0; j < n_; ++j) values[k++] = d_(r, j);
    values[k++] = 1.0;
    values[k++] = -1.0;
  }
  return true;
}

bool AllocationNlp::DoHessianValues(std::span<const double>, double sigma,
                                    std::span<const double>, NlpWorkspace&,
                                    std::span<double> values) const {
  const double h = objective_ == AllocationObjective::kMaximumBurn ? 0.0 : quadratic_scale_;
  for (int j = 0; j < n_; ++j) values[j] = sigma * h;
  return true;
}

NlpAllocator::NlpAllocator(const ThrusterSet& thrusters, AllocationObjective objective,
                           NlpSolveFunction solve, const Eigen::VectorXd& beta)
    : Allocator(thrusters), objective_(objective), solve_(std::move(solve)),
      start_(thrusters, beta) {}

bool NlpAllocator::DoAllocate(const Eigen::Vector3d& u, Eigen::VectorXd& delta) const {
  const AllocationNlp nlp(thrusters(), objective_, u, start_.Allocate(u).delta);
  Eigen::VectorXd x;
  if (!solve_(nlp, x) || x.size() != nlp.num_variables()) return false;
  delta = x.head(thrusters().size()).cwiseMax(0.0).cwiseMin(thrusters().thrust_limit());
  return true;
}

}  // namespace ocplab::problems::attitude
