// Thruster layout and its torque (Oh 1999, eq. 1-2, Table 1).
//
// Thruster i at r_i = (x_i, y_i, z_i) [m] fires along the unit vector
//   e_i = (cos phi_i cos lambda_i, cos phi_i sin lambda_i, sin phi_i),
// lambda_i the longitude and phi_i the latitude from the body xy plane; its torque per newton
// is d_i = r_i x e_i, which is eq. 1 written out.  u_T = D delta, D = [d_1 ... d_n] (eq. 2),
// delta_i in [0, delta_lim] [N].  The burn axis a is the direction of the all-on thrust
// sum_i e_i; the burn efficiency of a firing vector is a.(E delta) / a.(E delta_lim 1).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace ocplab::problems::attitude {

/// One thruster: position [m] and pointing angles [rad].
struct Thruster {
  Eigen::Vector3d position;
  double longitude = 0.0;  ///< lambda [rad]
  double latitude = 0.0;   ///< phi [rad]
};

/// A set of thrusters with a common thrust limit; immutable.
class ThrusterSet {
 public:
  /// Throws InvalidInput for fewer than 4 thrusters, a non-positive limit or a D of rank < 3.
  ThrusterSet(std::vector<Thruster> thrusters, double thrust_limit);

  int size() const { return static_cast<int>(thrusters_.size()); }
  const std::vector<Thruster>& thrusters() const { return thrusters_; }
  /// delta_lim [N].
  double thrust_limit() const { return thrust_limit_; }
  /// D (3 x n) [N m / N], eq. 1-2.
  const Eigen::MatrixXd& torque_matrix() const { return torque_matrix_; }
  /// E = [e_1 ... e_n] (3 x n), unit thrust directions.
  const Eigen::MatrixXd& directions() const { return directions_; }
  /// Unit burn axis a (direction of the all-on thrust).
  const Eigen::Vector3d& burn_axis() const { return burn_axis_; }
  /// a.e_i: thrust along the burn axis per newton of each thruster.
  const Eigen::VectorXd& axial_thrust() const { return axial_thrust_; }
  /// a.(E delta) / a.(E delta_lim 1).
  double BurnEfficiency(const Eigen::VectorXd& delta) const;

 private:
  std::vector<Thruster> thrusters_;
  double thrust_limit_;
  Eigen::MatrixXd torque_matrix_, directions_;
  Eigen::Vector3d burn_axis_;
  Eigen::VectorXd axial_thrust_;
};

/// The four asymmetric thrusters of Oh (1999), Table 1, delta_lim = 1 N.
ThrusterSet PaperThrusters();

}  // namespace ocplab::problems::attitude
