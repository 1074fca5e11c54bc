#include "ocplab/problems/attitude/allocation.h"

#include <Eigen/Dense>
#include <algorithm>
#include <limits>
#include <vector>

#include "ocplab/core/error.h"

namespace ocplab::problems::attitude {

Allocation Allocator::Allocate(const Eigen::Vector3d& u) const {
  Allocation a;
  a.delta = Eigen::VectorXd::Constant(thrusters_.size(), thrusters_.thrust_limit());
  a.solved = DoAllocate(u, a.delta);
  if (!a.solved) a.delta.setConstant(thrusters_.thrust_limit());
  a.torque_error = (thrusters_.torque_matrix() * a.delta - u).norm();
  a.burn_efficiency = thrusters_.BurnEfficiency(a.delta);
  return a;
}

NullSpaceAllocator::NullSpaceAllocator(const ThrusterSet& thrusters, const Eigen::VectorXd& beta)
    : Allocator(thrusters) {
  const Eigen::MatrixXd& d = thrusters.torque_matrix();
  const int n = thrusters.size();
  if (beta.size() != n) {
    throw InvalidInput("beta", std::to_string(beta.size()) + " elements",
                       std::to_string(n) + " elements");
  }
  pseudo_inverse_ = d.transpose() * (d * d.transpose()).inverse();
  const Eigen::MatrixXd projector = Eigen::MatrixXd::Identity(n, n) - pseudo_inverse_ * d;
  null_vector_ = projector * beta;
  if (!(null_vector_.minCoeff() > 0.0)) {
    throw InvalidInput("beta", "P beta not componentwise positive",
                       "beta with (I - D^T (D D^T)^-1 D) beta > 0");
  }
}

Eigen::VectorXd NullSpaceAllocator::PositiveSolution(const Eigen::Vector3d& u) const {
  const Eigen::VectorXd delta_m = pseudo_inverse_ * u;
  const double alpha_1 = (-delta_m.array() / null_vector_.array()).maxCoeff();  // eq. 4
  return delta_m + alpha_1 * null_vector_;
}

bool NullSpaceAllocator::DoAllocate(const Eigen::Vector3d& u, Eigen::VectorXd& delta) const {
  const Eigen::VectorXd positive = PositiveSolution(u);
  const double limit = thrusters().thrust_limit();
  const double alpha_2 =
      ((limit - positive.array()) / null_vector_.array()).minCoeff();  // eq. 6
  delta = (positive + alpha_2 * null_vector_).cwiseMax(0.0).cwiseMin(limit);  // eq. 5
  return true;
}

bool PositiveSolutionAllocator::DoAllocate(const Eigen::Vector3d& u,
                                           Eigen::VectorXd& delta) const {
  delta = null_space_.PositiveSolution(u).cwiseMin(thrusters().thrust_limit());
  return true;
}

bool RedistributedPseudoInverseAllocator::DoAllocate(const Eigen::Vector3d& u,
                                                     Eigen::VectorXd& delta) const {
  const Eigen::MatrixXd& d = thrusters().torque_matrix();
  const int n = thrusters().size();
  const double limit = thrusters().thrust_limit();
  std::vector<bool> saturated(n, false);
  delta.setConstant(limit);  // preferred: all on
  for (int pass = 0; pass < n; ++pass) {
    std::vector<int> free;
    for (int i = 0; i < n; ++i) {
      if (!saturated[i]) free.push_back(i);
    }
    if (free.empty()) break;
    Eigen::MatrixXd d_free(3, static_cast<int>(free.size()));
    Eigen::VectorXd preferred(static_cast<int>(free.size()));
    for (int k = 0; k < static_cast<int>(free.size()); ++k) {
      d_free.col(k) = d.col(free[k]);
      preferred(k) = limit;
    }
    Eigen::Vector3d residual = u;
    for (int i = 0; i < n; ++i) {
      if (saturated[i]) residual -= d.col(i) * delta(i);
    }
    residual -= d_free * preferred;
    const Eigen::VectorXd step =
        d_free.completeOrthogonalDecomposition().pseudoInverse() * residual;
    bool within = true;
    for (int k = 0; k < static_cast<int>(free.size()); ++k) {
      const double value = preferred(k) + step(k);
      delta(free[k]) = std::clamp(value, 0.0, limit);
      if (value < 0.0 || value > limit) {
        saturated[free[k]] = true;
        within = false;
      }
    }
    if (within) break;
  }
  return true;
}

}  // namespace ocplab::problems::attitude
