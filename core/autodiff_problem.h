// Turns a user Model (core/model.h) into a Problem with exact derivatives by forward-mode
// automatic differentiation with ceres::Jet.
//
// Jacobian: one pass with Jet<double, n>, n = size of z (or w): dF_i/dz_j = F_i.v[j].
// Hessian of s = w . F: one pass with nested Jet<Jet<double, n>, n> (forward over forward),
// seeded z_j = (z_j + e_j) + e_j: s.a.v[j] = ds/dz_j and s.v[j].v[k] = d2s/dz_j dz_k.
// The sizes are compile-time constants of the model, so every dual number lives on the stack
// and evaluation allocates nothing.
//
// Patterns (core/derivative_pattern.h): traced once, at construction, by evaluating the same
// functions with the dependency tracer of core/dependency_tracer.h at the initial guess at
// t0, the middle of the horizon and tf (the union of the three, should a model branch on a
// value); dF/dz and the Hessian of w . F can be non-zero only there.
//
// The Hessian pass is compiled as one function in optimised builds ([[gnu::flatten]], GCC and
// Clang): GCC otherwise leaves the nested Jet's vector arithmetic as out-of-line calls, and
// the pass takes 2.2 times as long (a 10-day leo-altitude cycle, LGR 319 x 6: 1.77 s against
// 0.81 s over 214 evaluations, the same bits; docs/performance.md). It lengthens the
// compilation of a file that instantiates many models (the unity batch of problems/validation:
// 63 s against 17 s), hence the point Hessian alone, and not in debug and sanitizer builds.
//
// Why Jet: it is maintained as part of Ceres (already a dependency), fixed-size, covers the
// cmath functions a model uses and nests for second derivatives (core/dual_numbers.h adds the
// mixed double arithmetic nesting needs); Eigen's AutoDiffScalar is in Eigen's unsupported
// modules and allocates with dynamic sizes.
#pragma once

#include <algorithm>
#include <array>
#include <type_traits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "ocplab/core/dependency_tracer.h"
#include "ocplab/core/dual_numbers.h"
#include "ocplab/core/model.h"
#include "ocplab/core/model_checks.h"
#include "ocplab/core/problem.h"

#if defined(NDEBUG)
#define OCPLAB_INLINE_WHOLE_PASS [[gnu::flatten]]
#else
#define OCPLAB_INLINE_WHOLE_PASS
#endif

namespace ocplab {

namespace autodiff_internal {

template <int N>
Dual<N> SeedFirst(double value, int index) {
  return Dual<N>(value, index);
}

template <int N>
Dual2<N> SeedSecond(double value, int index) {
  Dual2<N> seeded(Dual<N>(value, index));
  seeded.v[index] = Dual<N>(1.0);
  return seeded;
}

}  // namespace autodiff_internal

template <Model M>
class AutoDiffProblem final : public Problem {
  static_assert(CheckModel<M>());
  static constexpr Dimensions kDims = M::kDimensions;
  static constexpr int kNx = kDims.states, kNu = kDims.controls, kNp = kDims.parameters;
  static constexpr int kPointSize = kNx + kNu + kNp + 1;
  static constexpr int kPointOutputs = kNx + 1 + kDims.path;
  static constexpr int kBoundarySize = 2 * kNx + kNp + 2;
  static constexpr int kBoundaryOutputs = 1 + kDims.boundary;

 public:
  AutoDiffProblem(std::string name, M model, ParameterValues values)
      : Problem(std::move(name), kDims, model.Setup(), std::move(values)),
        model_(std::move(model)) {
    SetDerivativePatterns(TracePointPattern(), TraceBoundaryPattern());
  }

  const M& model() const { return model_; }

  bool has_running_cost() const override { return HasRunningCost<M> || HasRunningResiduals<M>; }
  bool has_terminal_cost() const override { return HasTerminalCost<M>; }

  void PointValues(std::span<const double> z, std::span<double> values) const override {
    EvaluatePoint<double>(z.data(), values.data());
  }

  void PointJacobian(std::span<const double> z, std::span<double> values,
                     std::span<double> jacobian) const override {
    FirstOrder<kPointSize, kPointOutputs>(z, PointFunction(), values, jacobian);
  }

  OCPLAB_INLINE_WHOLE_PASS void PointHessian(std::span<const double> z,
                                             std::span<const double> weights,
                                             std::span<double> gradient,
                                             std::span<double> hessian) const override {
    SecondOrder<kPointSize, kPointOutputs>(z, weights, PointFunction(), gradient, hessian);
  }

  void BoundaryValues(std::span<const double> w, std::span<double> values) const override {
    EvaluateBoundary<double>(w.data(), values.data());
  }

  void BoundaryJacobian(std::span<const double> w, std::span<double> values,
                        std::span<double> jacobian) const override {
    FirstOrder<kBoundarySize, kBoundaryOutputs>(w, BoundaryFunction(), values, jacobian);
  }

  void BoundaryHessian(std::span<const double> w, std::span<const double> weights,
                       std::span<double> gradient, std::span<double> hessian) const override {
    SecondOrder<kBoundarySize, kBoundaryOutputs>(w, weights, BoundaryFunction(), gradient, hessian);
  }

  int running_residuals() const override {
    if constexpr (HasRunningResiduals<M>) {
      return M::kRunningResiduals;
    } else {
      return 0;
    }
  }

  void RunningResidualJacobian(std::span<const double> z, std::span<double> r,
                               std::span<double> jacobian) const override {
    if constexpr (HasRunningResiduals<M>) {
      const auto residuals = [this](const auto* zj, auto* out) {
        using J = std::remove_cvref_t<decltype(*zj)>;
        const std::span<const J> x(zj, kNx), u(zj + kNx, kNu), p(zj + kNx + kNu, kNp);
        model_.RunningResiduals(zj[kPointSize - 1], x, u, p,
                                std::span<J>(out, M::kRunningResiduals));
      };
      FirstOrder<kPointSize, M::kRunningResiduals>(z, residuals, r, jacobian);
    } else {
      Problem::RunningResidualJacobian(z, r, jacobian);
    }
  }

  std::vector<DerivedValue> Derived(const Trajectory& trajectory) const override {
    if constexpr (HasDerived<M>) {
      return model_.Derived(trajectory);
    } else {
      return {};
    }
  }

 private:
  /// Accumulates the traced outputs of one evaluation into row-major masks.
  template <int Inputs, size_t Outputs>
  static void Accumulate(const std::array<sparsity::Tracer<Inputs>, Outputs>& out,
                         std::vector<char>& jacobian, std::vector<char>& hessian) {
    for (size_t i = 0; i < Outputs; ++i) {
      for (int j = 0; j < Inputs; ++j) {
        if (out[i].depends[j]) jacobian[i * Inputs + j] = 1;
        for (int k = 0; k < Inputs; ++k) {
          if (out[i].couples[j][k]) hessian[j * Inputs + k] = 1;
        }
      }
    }
  }

  /// The guess at t0, mid-horizon and tf: the points the patterns are traced at.
  std::array<std::vector<double>, 3> TracePoints() const {
    const InitialGuess& guess = setup().guess;
    std::array<std::vector<double>, 3> points;
    for (int s = 0; s < 3; ++s) {
      const double t = guess.t0 + 0.5 * s * (guess.tf - guess.t0);
      std::vector<double>& z = points[s];
      z.assign(kPointSize, 0.0);
      guess.at(t, std::span<double>(z.data(), kNx), std::span<double>(z.data() + kNx, kNu));
      std::copy(guess.parameters.begin(), guess.parameters.end(), z.begin() + kNx + kNu);
      z[kPointSize - 1] = t;
    }
    return points;
  }

  DerivativePattern TracePointPattern() const {
    using Tr = sparsity::Tracer<kPointSize>;
    std::vector<char> jacobian(kPointOutputs * kPointSize, 0), hessian(kPointSize * kPointSize, 0);
    for (const std::vector<double>& z : TracePoints()) {
      std::array<Tr, kPointSize> zt;
      for (int j = 0; j < kPointSize; ++j) zt[j] = Tr::Input(z[j], j);
      std::array<Tr, kPointOutputs> out;
      EvaluatePoint<Tr>(zt.data(), out.data());
      Accumulate(out, jacobian, hessian);
    }
    return DerivativePattern(kPointOutputs, kPointSize, std::move(jacobian), std::move(hessian));
  }

  /// w = [t0, x(t0), tf, x(tf), p] from the guess.
  DerivativePattern TraceBoundaryPattern() const {
    using Tr = sparsity::Tracer<kBoundarySize>;
    const std::array<std::vector<double>, 3> points = TracePoints();
    std::array<Tr, kBoundarySize> wt;
    wt[0] = Tr::Input(points[0][kPointSize - 1], 0);
    wt[1 + kNx] = Tr::Input(points[2][kPointSize - 1], 1 + kNx);
    for (int i = 0; i < kNx; ++i) {
      wt[1 + i] = Tr::Input(points[0][i], 1 + i);
      wt[2 + kNx + i] = Tr::Input(points[2][i], 2 + kNx + i);
    }
    for (int i = 0; i < kNp; ++i) wt[2 + 2 * kNx + i] = Tr::Input(points[0][kNx + kNu + i], 2 + 2 * kNx + i);
    std::array<Tr, kBoundaryOutputs> out;
    EvaluateBoundary<Tr>(wt.data(), out.data());
    std::vector<char> jacobian(kBoundaryOutputs * kBoundarySize, 0),
        hessian(kBoundarySize * kBoundarySize, 0);
    Accumulate(out, jacobian, hessian);
    return DerivativePattern(kBoundaryOutputs, kBoundarySize, std::move(jacobian),
                             std::move(hessian));
  }

  /// F = [f; L; g] at z = [x, u, p, t].
  template <typename T>
  void EvaluatePoint(const T* z, T* out) const {
    const std::span<const T> x(z, kNx), u(z + kNx, kNu), p(z + kNx + kNu, kNp);
    const T& t = z[kNx + kNu + kNp];
    model_.Dynamics(t, x, u, p, std::span<T>(out, kNx));
    if constexpr (HasRunningCost<M>) {
      out[kNx] = model_.RunningCost(t, x, u, p);
    } else if constexpr (HasRunningResiduals<M>) {
      // L = 1/2 sum_i r_i^2 (core/model.h).
      std::array<T, M::kRunningResiduals> r;
      model_.RunningResiduals(t, x, u, p, std::span<T>(r));
      out[kNx] = T{};
      for (const T& ri : r) out[kNx] += 0.5 * ri * ri;
    } else {
      out[kNx] = T{};
    }
    if constexpr (HasPathConstraints<M>) {
      model_.PathConstraints(t, x, u, p, std::span<T>(out + kNx + 1, kDims.path));
    }
  }

  /// B = [Phi; b] at w = [t0, x0, tf, xf, p].
  template <typename T>
  void EvaluateBoundary(const T* w, T* out) const {
    const T& t0 = w[0];
    const std::span<const T> x0(w + 1, kNx);
    const T& tf = w[1 + kNx];
    const std::span<const T> xf(w + 2 + kNx, kNx), p(w + 2 + 2 * kNx, kNp);
    if constexpr (HasTerminalCost<M>) {
      out[0] = model_.TerminalCost(t0, x0, tf, xf, p);
    } else {
      out[0] = T{};
    }
    if constexpr (HasBoundaryConstraints<M>) {
      model_.BoundaryConstraints(t0, x0, tf, xf, p, std::span<T>(out + 1, kDims.boundary));
    }
  }

  /// F and B as functions of an array of inputs of any scalar type, for FirstOrder and
  /// SecondOrder.
  auto PointFunction() const {
    return [this](const auto* z, auto* out) { EvaluatePoint(z, out); };
  }
  auto BoundaryFunction() const {
    return [this](const auto* w, auto* out) { EvaluateBoundary(w, out); };
  }

  /// The values and Jacobian of `evaluate` (Inputs -> Outputs) at x, by first-order duals.
  template <int Inputs, int Outputs, typename Evaluate>
  static void FirstOrder(std::span<const double> x, Evaluate&& evaluate,
                         std::span<double> values, std::span<double> jacobian) {
    using J = Dual<Inputs>;
    std::array<J, Inputs> xj;
    for (int j = 0; j < Inputs; ++j) xj[j] = autodiff_internal::SeedFirst<Inputs>(x[j], j);
    std::array<J, Outputs> out;
    evaluate(xj.data(), out.data());
    Unpack(out, values, jacobian);
  }

  /// The gradient and Hessian of weights . evaluate at x, by second-order duals.
  template <int Inputs, int Outputs, typename Evaluate>
  static void SecondOrder(std::span<const double> x, std::span<const double> weights,
                          Evaluate&& evaluate, std::span<double> gradient,
                          std::span<double> hessian) {
    using J2 = Dual2<Inputs>;
    std::array<J2, Inputs> xj;
    for (int j = 0; j < Inputs; ++j) xj[j] = autodiff_internal::SeedSecond<Inputs>(x[j], j);
    std::array<J2, Outputs> out;
    evaluate(xj.data(), out.data());
    Contract(out, weights, gradient, hessian);
  }

  template <typename J, size_t Outputs>
  static void Unpack(const std::array<J, Outputs>& out, std::span<double> values,
                     std::span<double> jacobian) {
    constexpr int n = J::DIMENSION;
    for (size_t i = 0; i < Outputs; ++i) {
      values[i] = out[i].a;
      for (int j = 0; j < n; ++j) jacobian[i * n + j] = out[i].v[j];
    }
  }

  template <typename J2, size_t Outputs>
  static void Contract(const std::array<J2, Outputs>& out, std::span<const double> weights,
                       std::span<double> gradient, std::span<double> hessian) {
    constexpr int n = J2::DIMENSION;
    std::fill(gradient.begin(), gradient.end(), 0.0);
    std::fill(hessian.begin(), hessian.end(), 0.0);
    for (size_t i = 0; i < Outputs; ++i) {
      const double weight = weights[i];
      if (weight == 0.0) continue;
      for (int j = 0; j < n; ++j) {
        gradient[j] += weight * out[i].a.v[j];
        for (int k = 0; k < n; ++k) hessian[j * n + k] += weight * out[i].v[j].v[k];
      }
    }
  }

  M model_;
};

}  // namespace ocplab

#undef OCPLAB_INLINE_WHOLE_PASS  // a spelling of this header, not of the files that include it
