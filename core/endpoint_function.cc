#include "ocplab/core/endpoint_function.h"

#include <cmath>

#include "ocplab/core/error.h"

namespace ocplab {

bool EndpointFunction::DependsOn(int, int) const { return true; }

AffineEndpointFunction::AffineEndpointFunction(int inputs, std::vector<double> matrix,
                                               std::vector<double> offset)
    : EndpointFunction(inputs, static_cast<int>(offset.size())),
      matrix_(std::move(matrix)),
      offset_(std::move(offset)) {
  OCPLAB_ASSERT(matrix_.size() == offset_.size() * static_cast<size_t>(inputs));
}

bool AffineEndpointFunction::DependsOn(int output, int input) const {
  return matrix_[output * inputs() + input] != 0.0;
}

void AffineEndpointFunction::Values(std::span<const double> w, std::span<double> c) const {
  for (int i = 0; i < outputs(); ++i) {
    c[i] = offset_[i];
    for (int j = 0; j < inputs(); ++j) c[i] += matrix_[i * inputs() + j] * w[j];
  }
}

void AffineEndpointFunction::Jacobian(std::span<const double> w, std::span<double> c,
                                      std::span<double> jacobian) const {
  Values(w, c);
  std::copy(matrix_.begin(), matrix_.end(), jacobian.begin());
}

void AffineEndpointFunction::Hessian(std::span<const double>, std::span<const double> weights,
                                     std::span<double> gradient,
                                     std::span<double> hessian) const {
  for (int j = 0; j < inputs(); ++j) {
    gradient[j] = 0.0;
    for (int i = 0; i < outputs(); ++i) gradient[j] += weights[i] * matrix_[i * inputs() + j];
  }
  std::fill(hessian.begin(), hessian.end(), 0.0);
}

JumpCostFunction::JumpCostFunction(int inputs, JumpCost cost, double weight, double epsilon)
    : EndpointFunction(inputs, 1), cost_(cost), weight_(weight), epsilon_(epsilon) {
  OCPLAB_ASSERT(cost != JumpCost::kNone && epsilon > 0.0);
}

void JumpCostFunction::Values(std::span<const double> w, std::span<double> c) const {
  double squared = 0.0;
  for (int j = 0; j < inputs(); ++j) squared += w[j] * w[j];
  c[0] = cost_ == JumpCost::kSquaredNorm ? weight_ * squared
                                         : weight_ * std::sqrt(squared + epsilon_ * epsilon_);
}

void JumpCostFunction::Jacobian(std::span<const double> w, std::span<double> c,
                                std::span<double> jacobian) const {
  Values(w, c);
  double squared = epsilon_ * epsilon_;
  for (int j = 0; j < inputs(); ++j) squared += w[j] * w[j];
  const double factor =
      cost_ == JumpCost::kSquaredNorm ? 2.0 * weight_ : weight_ / std::sqrt(squared);
  for (int j = 0; j < inputs(); ++j) jacobian[j] = factor * w[j];
}

void JumpCostFunction::Hessian(std::span<const double> w, std::span<const double> weights,
                               std::span<double> gradient, std::span<double> hessian) const {
  const int n = inputs();
  std::fill(hessian.begin(), hessian.end(), 0.0);
  if (cost_ == JumpCost::kSquaredNorm) {
    for (int j = 0; j < n; ++j) {
      gradient[j] = weights[0] * 2.0 * weight_ * w[j];
      hessian[j * n + j] = weights[0] * 2.0 * weight_;
    }
    return;
  }
  double squared = epsilon_ * epsilon_;
  for (int j = 0; j < n; ++j) squared += w[j] * w[j];
  const double s = std::sqrt(squared);
  const double scale = weights[0] * weight_;
  for (int j = 0; j < n; ++j) {
    gradient[j] = scale * w[j] / s;
    for (int k = 0; k < n; ++k) {
      hessian[j * n + k] = scale * ((j == k ? 1.0 / s : 0.0) - w[j] * w[k] / (s * s * s));
    }
  }
}

}  // namespace ocplab
