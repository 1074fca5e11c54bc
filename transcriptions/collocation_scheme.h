// A collocation method reduced to tables on the normalised horizon tau in [0, 1].
//
// Nodes tau_j carry state variables x_j; "evaluated" nodes also carry controls u_j and the
// point functions F(z_j) = [f; L; g] at z_j = [x_j, u_j, p, t0 + tau_j (tf - t0)].  Every
// method treated here writes its defects as one linear form in the states and one in the
// rates, applied to each state component:
//
//   sum_j A_rj x_j  -  (tf - t0) sum_j B_rj f(z_j)  =  0        (defect row r),
//
// and its running-cost quadrature as  integral L dt = (tf - t0) sum_j q_j L(z_j).
// Trapezoidal:  A = [-1, 1], B = [h/2, h/2].  Hermite-Simpson (separated): the midpoint row
// A = [-1/2, 1, -1/2], B = [h/8, 0, -h/8] and the Simpson row A = [-1, 0, 1],
// B = [h/6, 4h/6, h/6].  Pseudospectral: A = D, B = diag of the interval length fraction / 2.
// Intervals share their end nodes, so state continuity needs no extra constraint.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "ocplab/core/trajectory.h"

namespace ocplab::transcriptions {

/// One coefficient of a defect row.
struct DefectCoefficient {
  int row;
  int node;
  double value;
};

/// The discrete solution handed to a scheme's interpolation.
struct CollocationSolution {
  std::vector<double> times;  ///< t_j.
  Eigen::MatrixXd states;     ///< x_j, one row per node.
  Eigen::MatrixXd controls;   ///< u_j at evaluated nodes; other rows are zero.
  Eigen::MatrixXd rates;      ///< f(z_j) at evaluated nodes; other rows are zero.
};

struct CollocationScheme {
  std::vector<double> tau;     ///< Strictly increasing, tau.front() = 0, tau.back() = 1.
  std::vector<char> evaluated; ///< Node carries u_j and F(z_j).
  std::vector<char> path;      ///< Path constraints enforced at node (evaluated nodes only).
  std::vector<double> quadrature;  ///< q_j.
  int num_defect_rows = 0;
  std::vector<DefectCoefficient> state_coefficients;  ///< A.
  std::vector<DefectCoefficient> rate_coefficients;   ///< B, on evaluated nodes only.
  /// First and last node of each mesh interval.
  std::vector<std::pair<int, int>> intervals;
  /// Builds the trajectory pieces (and node controls of non-evaluated nodes) that the method
  /// implies from the discrete solution.
  std::function<void(const CollocationScheme&, const CollocationSolution&, Trajectory&)>
      interpolate;

  int num_nodes() const { return static_cast<int>(tau.size()); }
  /// Checks the tables' internal consistency (always on).
  void CheckConsistency() const;
};

}  // namespace ocplab::transcriptions
