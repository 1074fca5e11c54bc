// Comparison of derivatives with finite differences, for the tests of core/ and transcriptions/
// (the estimates themselves come from core/finite_difference.h):
//   RelativeError(A, B, s) = max_ij |A_ij - B_ij| / max(s, |B_ij|),
// entrywise, so independent of the matrix size; s >= 1 is the magnitude of the differenced
// function, which sets the rounding error of its differences (s = 1: relative to max(1, |B_ij|)).
// At the NLP level, the gradient of f, the Jacobian of c and the Hessian of the Lagrangian
// L = sigma f + lambda^T c side by side with their finite-difference estimates, at a point
// near the NLP's start (PerturbedInitialPoint).
#pragma once

#include <catch2/catch.hpp>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <random>
#include <span>
#include <vector>

#include "ocplab/core/finite_difference.h"
#include "ocplab/core/nlp.h"

namespace ocplab::test {

/// Largest entrywise |a - b| / max(scale, |b|); a and b must have the same shape (REQUIREd).
inline double RelativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                            double scale = 1.0) {
  REQUIRE(a.rows() == b.rows());
  REQUIRE(a.cols() == b.cols());
  return ((a - b).array().abs() / b.array().abs().max(scale)).maxCoeff();
}

/// The rows x cols matrix stored row by row in v (the layout of Problem's Jacobians and
/// Hessians).
inline Eigen::MatrixXd AsMatrix(const std::vector<double>& v, int rows, int cols) {
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  return Eigen::Map<const RowMajor>(v.data(), rows, cols);
}

/// The NLP's initial point with each x_i moved by up to `fraction` of max(1, |x_i|) (uniform
/// draws of a generator seeded with `seed`) and put back inside its bounds.
inline Eigen::VectorXd PerturbedInitialPoint(const Nlp& nlp, unsigned seed, double fraction) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd x = nlp.initial_point();
  for (int i = 0; i < x.size(); ++i) {
    x[i] += fraction * std::max(1.0, std::abs(x[i])) * unit(rng);
    x[i] = std::clamp(x[i], nlp.variable_lower()[i], nlp.variable_upper()[i]);
  }
  return x;
}

/// An NLP's derivatives at one point, each next to its finite-difference estimate (dense).
struct NlpDerivatives {
  Eigen::VectorXd gradient, fd_gradient;  ///< Of f, n entries.
  Eigen::MatrixXd jacobian, fd_jacobian;  ///< Of c, m x n.
  Eigen::MatrixXd hessian, fd_hessian;    ///< Of L = sigma f + lambda^T c, n x n.
};

/// The NLP's gradient, Jacobian and Hessian at x and their central-difference estimates
/// (FiniteDifferenceGradient, FiniteDifferenceJacobian, FiniteDifferenceHessian), evaluated in
/// that order with `work`; every evaluation is REQUIREd to succeed.
inline NlpDerivatives EvaluateWithFiniteDifferences(const Nlp& nlp, std::span<const double> x,
                                                    double sigma,
                                                    std::span<const double> lambda,
                                                    NlpWorkspace& work) {
  NlpDerivatives d;
  d.gradient.resize(nlp.num_variables());
  REQUIRE(nlp.Gradient(x, work, AsSpan(d.gradient)));
  REQUIRE(FiniteDifferenceGradient(nlp, x, work, d.fd_gradient));
  REQUIRE(EvaluateDenseJacobian(nlp, x, work, d.jacobian));
  REQUIRE(FiniteDifferenceJacobian(nlp, x, work, d.fd_jacobian));
  REQUIRE(EvaluateDenseHessian(nlp, x, sigma, lambda, work, d.hessian));
  REQUIRE(FiniteDifferenceHessian(nlp, x, sigma, lambda, work, d.fd_hessian));
  return d;
}

}  // namespace ocplab::test
