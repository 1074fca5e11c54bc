// Hock-Schittkowski problem 71 (W. Hock and K. Schittkowski, "Test Examples for Nonlinear
// Programming Codes", Lecture Notes in Economics and Mathematical Systems 187, Springer 1981):
//
//   minimise   f(x) = x1 x4 (x1 + x2 + x3) + x3
//   subject to c1(x) = x1 x2 x3 x4         >= 25,
//              c2(x) = x1^2 + x2^2 + x3^2 + x4^2 = 40,
//              1 <= x_i <= 5,   starting from x0 = (1, 5, 5, 1),
//
// with optimum f* = 17.0140173 at x* = (1, 4.7429994, 3.8211503, 1.3794082).  Dense exact
// Jacobian (row-major) and lower triangle of the Hessian of L = sigma f + lambda^T c.
#pragma once

#include <limits>
#include <span>

#include "ocplab/core/nlp.h"

namespace ocplab::test {

/// HS71 as an Nlp with exact first and second derivatives.
class HockSchittkowski71 : public Nlp {
 public:
  static constexpr double kOptimalObjective = 17.0140173;
  static Eigen::Vector4d OptimalPoint() { return {1.0, 4.7429994, 3.8211503, 1.3794082}; }

  HockSchittkowski71() {
    variable_lower_ = Eigen::Vector4d::Constant(1.0);
    variable_upper_ = Eigen::Vector4d::Constant(5.0);
    constraint_lower_ = Eigen::Vector2d(25.0, 40.0);
    constraint_upper_ = Eigen::Vector2d(std::numeric_limits<double>::infinity(), 40.0);
    initial_point_ = Eigen::Vector4d(1.0, 5.0, 5.0, 1.0);
    for (int row = 0; row < 2; ++row) {
      for (int col = 0; col < 4; ++col) {
        jacobian_pattern_.rows.push_back(row);
        jacobian_pattern_.cols.push_back(col);
      }
    }
    for (int row = 0; row < 4; ++row) {
      for (int col = 0; col <= row; ++col) {
        hessian_pattern_.rows.push_back(row);
        hessian_pattern_.cols.push_back(col);
      }
    }
  }

 protected:
  bool DoObjective(std::span<const double> x, NlpWorkspace&, double& f) const override {
    f = x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
    return true;
  }

  bool DoGradient(std::span<const double> x, NlpWorkspace&,
                  std::span<double> gradient) const override {
    gradient[0] = x[3] * (2.0 * x[0] + x[1] + x[2]);
    gradient[1] = x[0] * x[3];
    gradient[2] = x[0] * x[3] + 1.0;
    gradient[3] = x[0] * (x[0] + x[1] + x[2]);
    return true;
  }

  bool DoConstraints(std::span<const double> x, NlpWorkspace&,
                     std::span<double> c) const override {
    c[0] = x[0] * x[1] * x[2] * x[3];
    c[1] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
    return true;
  }

  bool DoJacobianValues(std::span<const double> x, NlpWorkspace&,
                        std::span<double> values) const override {
    values[0] = x[1] * x[2] * x[3];
    values[1] = x[0] * x[2] * x[3];
    values[2] = x[0] * x[1] * x[3];
    values[3] = x[0] * x[1] * x[2];
    for (int i = 0; i < 4; ++i) values[4 + i] = 2.0 * x[i];
    return true;
  }

  /// Entries in the order (0,0) (1,0) (1,1) (2,0) (2,1) (2,2) (3,0) (3,1) (3,2) (3,3).
  bool DoHessianValues(std::span<const double> x, double sigma, std::span<const double> lambda,
                       NlpWorkspace&, std::span<double> values) const override {
    const double diagonal = 2.0 * lambda[1];
    values[0] = sigma * 2.0 * x[3] + diagonal;
    values[1] = sigma * x[3] + lambda[0] * x[2] * x[3];
    values[2] = diagonal;
    values[3] = sigma * x[3] + lambda[0] * x[1] * x[3];
    values[4] = lambda[0] * x[0] * x[3];
    values[5] = diagonal;
    values[6] = sigma * (2.0 * x[0] + x[1] + x[2]) + lambda[0] * x[1] * x[2];
    values[7] = sigma * x[0] + lambda[0] * x[0] * x[2];
    values[8] = sigma * x[0] + lambda[0] * x[0] * x[1];
    values[9] = diagonal;
    return true;
  }
};

}  // namespace ocplab::test
