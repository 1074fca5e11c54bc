// Functions of the endpoint values of phases and of a multi-phase problem's global variables
// (static parameters, jumps): the linkages, events, parameter bindings and jump costs of
// core/multiphase_problem.h.  Each maps an input vector w of fixed size n to m outputs c(w),
// with the dense Jacobian dc/dw (row-major, m x n) and, for weights y, the gradient and the
// full symmetric Hessian (row-major, n x n) of y . c.
//
// A user's function written as a scalar template gets all of this from forward-mode automatic
// differentiation (AutoDiffEndpointFunction): the Jacobian with Dual<n>, the Hessian with the
// nested Dual2<n> seeded w_j = (w_j + e_j) + e_j, exactly as core/autodiff_problem.h does for
// the point and boundary functions.  Two closed forms need no AD: affine functions
// c = A w + b (continuity of time and state, parameter bindings; zero Hessian) and the cost of
// a jump dv of k components,
//   squared norm:  c = weight |dv|^2,                 grad = 2 weight dv,   H = 2 weight I;
//   norm:          c = weight sqrt(|dv|^2 + eps^2),   grad = weight dv / s,
//                  H = weight (I / s - dv dv^T / s^3),  s = sqrt(|dv|^2 + eps^2),
// where eps > 0 keeps the norm twice differentiable at dv = 0; it changes the cost of a jump
// |dv| >> eps by eps^2 / (2 |dv|).
#pragma once

#include <algorithm>
#include <array>
#include <span>
#include <vector>

#include "ocplab/core/dual_numbers.h"

namespace ocplab {

class EndpointFunction {
 public:
  EndpointFunction(int inputs, int outputs) : inputs_(inputs), outputs_(outputs) {}
  virtual ~EndpointFunction() = default;

  int inputs() const { return inputs_; }
  int outputs() const { return outputs_; }
  /// True when the function is affine in w (its Hessian is zero and is never emitted).
  virtual bool affine() const { return false; }
  /// False when output i does not depend on input j for any w (structural zeros of the
  /// Jacobian); true by default.
  virtual bool DependsOn(int output, int input) const;

  /// c(w).
  virtual void Values(std::span<const double> w, std::span<double> c) const = 0;
  /// c(w) and dc/dw (row-major, outputs x inputs).
  virtual void Jacobian(std::span<const double> w, std::span<double> c,
                        std::span<double> jacobian) const = 0;
  /// Gradient and full Hessian (row-major, inputs x inputs) of weights . c at w.
  virtual void Hessian(std::span<const double> w, std::span<const double> weights,
                       std::span<double> gradient, std::span<double> hessian) const = 0;

 private:
  int inputs_, outputs_;
};

/// c = A w + b with A dense (outputs x inputs, row-major).
class AffineEndpointFunction final : public EndpointFunction {
 public:
  AffineEndpointFunction(int inputs, std::vector<double> matrix, std::vector<double> offset);

  bool affine() const override { return true; }
  bool DependsOn(int output, int input) const override;
  void Values(std::span<const double> w, std::span<double> c) const override;
  void Jacobian(std::span<const double> w, std::span<double> c,
                std::span<double> jacobian) const override;
  void Hessian(std::span<const double> w, std::span<const double> weights,
               std::span<double> gradient, std::span<double> hessian) const override;

 private:
  std::vector<double> matrix_, offset_;
};

/// How a jump enters the objective (see the header comment).
enum class JumpCost {
  kNone,         ///< The jump costs nothing (it may still be bounded).
  kSquaredNorm,  ///< weight |dv|^2.
  kNorm,         ///< weight |dv| (smoothed by eps at dv = 0).
};

/// The one-output cost of a jump of `inputs` components.
class JumpCostFunction final : public EndpointFunction {
 public:
  /// `epsilon` > 0 (in the units of dv) is used by kNorm only.
  JumpCostFunction(int inputs, JumpCost cost, double weight, double epsilon);

  void Values(std::span<const double> w, std::span<double> c) const override;
  void Jacobian(std::span<const double> w, std::span<double> c,
                std::span<double> jacobian) const override;
  void Hessian(std::span<const double> w, std::span<const double> weights,
               std::span<double> gradient, std::span<double> hessian) const override;

 private:
  JumpCost cost_;
  double weight_, epsilon_;
};

/// An endpoint function from a callable `f(const T* w, T* c)` that is generic in the scalar
/// type T (double, Dual<N>, Dual2<N>), with N inputs and M outputs known at compile time.
template <int N, int M, typename F>
class AutoDiffEndpointFunction final : public EndpointFunction {
  static_assert(N >= 1 && M >= 1, "an endpoint function has at least one input and one output");

 public:
  explicit AutoDiffEndpointFunction(F function) : EndpointFunction(N, M), f_(std::move(function)) {}

  void Values(std::span<const double> w, std::span<double> c) const override {
    f_(w.data(), c.data());
  }

  void Jacobian(std::span<const double> w, std::span<double> c,
                std::span<double> jacobian) const override {
    std::array<Dual<N>, N> seeded;
    for (int j = 0; j < N; ++j) seeded[j] = Dual<N>(w[j], j);
    std::array<Dual<N>, M> out;
    f_(seeded.data(), out.data());
    for (int i = 0; i < M; ++i) {
      c[i] = out[i].a;
      for (int j = 0; j < N; ++j) jacobian[i * N + j] = out[i].v[j];
    }
  }

  void Hessian(std::span<const double> w, std::span<const double> weights,
               std::span<double> gradient, std::span<double> hessian) const override {
    std::array<Dual2<N>, N> seeded;
    for (int j = 0; j < N; ++j) {
      seeded[j] = Dual2<N>(Dual<N>(w[j], j));
      seeded[j].v[j] = Dual<N>(1.0);
    }
    std::array<Dual2<N>, M> out;
    f_(seeded.data(), out.data());
    std::fill(gradient.begin(), gradient.end(), 0.0);
    std::fill(hessian.begin(), hessian.end(), 0.0);
    for (int i = 0; i < M; ++i) {
      if (weights[i] == 0.0) continue;
      for (int j = 0; j < N; ++j) {
        gradient[j] += weights[i] * out[i].a.v[j];
        for (int k = 0; k < N; ++k) hessian[j * N + k] += weights[i] * out[i].v[j].v[k];
      }
    }
  }

 private:
  F f_;
};

}  // namespace ocplab
