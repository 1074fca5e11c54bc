#include "ocplab/core/lagrange_interpolation.h"

#include <cmath>
#include <string>

#include "ocplab/core/error.h"

namespace ocplab {

Eigen::VectorXd BarycentricWeights(std::span<const double> points) {
  const int m = static_cast<int>(points.size());
  if (m == 0) throw InvalidInput("interpolation points", "none", "at least one point");
  // prod_{k != j} (x_j - x_k) = mantissa_j * 2^exponent_j, renormalised at each factor.
  Eigen::VectorXd mantissa(m);
  Eigen::VectorXi exponent(m);
  for (int j = 0; j < m; ++j) {
    double product = 1.0;
    int total_exponent = 0;
    for (int k = 0; k < m; ++k) {
      if (k == j) continue;
      const double difference = points[j] - points[k];
      if (difference == 0.0) {
        throw InvalidInput("interpolation points[" + std::to_string(j) + "]",
                           FormatNumber(points[j]),
                           "distinct values (equals points[" + std::to_string(k) + "])");
      }
      int e = 0;
      product = std::frexp(product * difference, &e);
      total_exponent += e;
    }
    mantissa[j] = product;
    exponent[j] = total_exponent;
  }
  const int min_exponent = exponent.minCoeff();
  Eigen::VectorXd weights(m);
  for (int j = 0; j < m; ++j) {
    weights[j] = std::ldexp(1.0 / mantissa[j], min_exponent - exponent[j]);
  }
  return weights / weights.cwiseAbs().maxCoeff();
}

Eigen::VectorXd LagrangeBasis(std::span<const double> points, const Eigen::VectorXd& weights,
                              double x) {
  const int m = static_cast<int>(points.size());
  if (m == 0 || weights.size() != m) {
    throw InvalidInput("barycentric weights", std::to_string(weights.size()) + " weights",
                       "one per interpolation point (" + std::to_string(m) + "), at least one");
  }
  Eigen::VectorXd basis(m);
  for (int j = 0; j < m; ++j) {
    if (x == points[j]) return Eigen::VectorXd::Unit(m, j);
    basis[j] = weights[j] / (x - points[j]);
  }
  return basis / basis.sum();
}

Eigen::MatrixXd DifferentiationMatrix(std::span<const double> points) {
  const Eigen::VectorXd w = BarycentricWeights(points);
  const int m = static_cast<int>(points.size());
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(m, m);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) {
      if (j != i) d(i, j) = (w[j] / w[i]) / (points[i] - points[j]);
    }
    d(i, i) = -d.row(i).sum();
  }
  return d;
}

}  // namespace ocplab
