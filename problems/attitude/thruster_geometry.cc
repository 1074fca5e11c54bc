#include "ocplab/problems/attitude/thruster_geometry.h"

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "ocplab/core/angles.h"
#include "ocplab/core/error.h"

namespace ocplab::problems::attitude {

ThrusterSet::ThrusterSet(std::vector<Thruster> thrusters, double thrust_limit)
    : thrusters_(std::move(thrusters)), thrust_limit_(thrust_limit) {
  const int n = size();
  if (n < 4) throw InvalidInput("thrusters", std::to_string(n), "at least 4");
  if (!(thrust_limit_ > 0.0)) {
    throw InvalidInput("thrust_limit", std::to_string(thrust_limit_), "> 0 N");
  }
  torque_matrix_.resize(3, n);
  directions_.resize(3, n);
  for (int i = 0; i < n; ++i) {
    const Thruster& t = thrusters_[i];
    const Eigen::Vector3d e(std::cos(t.latitude) * std::cos(t.longitude),
                            std::cos(t.latitude) * std::sin(t.longitude), std::sin(t.latitude));
    directions_.col(i) = e;
    torque_matrix_.col(i) = t.position.cross(e);
  }
  if (Eigen::FullPivLU<Eigen::MatrixXd>(torque_matrix_).rank() < 3) {
    throw InvalidInput("thrusters", "torque matrix of rank < 3", "a layout with rank D = 3");
  }
  burn_axis_ = directions_.rowwise().sum().normalized();
  axial_thrust_ = directions_.transpose() * burn_axis_;
}

double ThrusterSet::BurnEfficiency(const Eigen::VectorXd& delta) const {
  return axial_thrust_.dot(delta) / (thrust_limit_ * axial_thrust_.sum());
}

ThrusterSet PaperThrusters() {
  const double longitude[4] = {181.0, 0.0, 1.0, 179.0};
  const double latitude[4] = {77.0, 79.0, 78.0, 80.0};
  const double x[4] = {0.13, -0.12, -0.11, 0.10};
  const double y[4] = {0.08, 0.06, -0.09, -0.07};
  const double z[4] = {-0.51, -0.52, -0.49, -0.48};
  std::vector<Thruster> thrusters;
  for (int i = 0; i < 4; ++i) {
    thrusters.push_back(
        {Eigen::Vector3d(x[i], y[i], z[i]), longitude[i] * kDegree, latitude[i] * kDegree});
  }
  return ThrusterSet(std::move(thrusters), 1.0);
}

}  // namespace ocplab::problems::attitude
