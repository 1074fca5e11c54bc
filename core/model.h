// What a user writes to state an optimal-control problem: a class whose functions are
// templates on the scalar type T, so that ocplab evaluates them with double and with
// forward-mode dual numbers (core/autodiff_problem.h) for exact derivatives.
//
// Required members:
//   static constexpr Dimensions kDimensions;
//   PhaseSetup Setup() const;                          // bounds, guess, scales, reference
//   template <typename T> void Dynamics(const T& t, std::span<const T> x,
//       std::span<const T> u, std::span<const T> p, std::span<T> xdot) const;
// Optional members (absent means zero / none):
//   static std::vector<ParameterSpec> Parameters();    // named, range-checked parameters
//   explicit Model(const ParameterValues&);            // built from validated values
//                                                     // (else default-constructed)
//   template <typename T> T RunningCost(const T& t, x, u, p) const;              // L
//   static constexpr int kRunningResiduals;  with                                  // m
//   template <typename T> void RunningResiduals(const T& t, x, u, p, std::span<T> r) const;
//       // L in least-squares form, L = 1/2 sum_{i<m} r_i^2, in place of RunningCost (which
//       // is then derived from it); least-squares solvers use it (Ceres,
//       // solvers/ceres_least_squares_solver.h)
//   template <typename T> void PathConstraints(const T& t, x, u, p, std::span<T> g) const;
//   template <typename T> T TerminalCost(const T& t0, x0, const T& tf, xf, p) const;  // Phi
//   template <typename T> void BoundaryConstraints(t0, x0, tf, xf, p, std::span<T> b) const;
//   std::vector<DerivedValue> Derived(const Trajectory&) const;
// Write math calls unqualified after `using std::sin;` etc. so that the dual-number overloads
// are found; T mixes with doubles, integers and parameters (core/dual_numbers.h); write a
// zero of type T as T{} and a constant c as Constant<T>(c); branch only on plain doubles
// (parameters), never on T.  core/model_checks.h turns a required member that is missing or
// misspelt, and any member of these names that is mistyped or not const, into a compiler error
// that names it and its expected signature.
#pragma once

#include <concepts>
#include <span>
#include <vector>

#include "ocplab/core/parameters.h"
#include "ocplab/core/phase_setup.h"
#include "ocplab/core/problem.h"

namespace ocplab {

/// A class meant as a model: it declares `static constexpr Dimensions kDimensions`.  Its
/// members are checked where it is used (CheckModel, core/model_checks.h, asserted by
/// AutoDiffProblem), so that a member with the wrong signature or constness is an error that
/// names the member and its expected signature, not an unsatisfied constraint.
template <typename M>
concept Model = requires {
  { M::kDimensions } -> std::convertible_to<Dimensions>;
};

/// A model that a registry can build from parameter values: M(values), or M{}.
template <typename M>
concept RegistrableModel =
    Model<M> && (std::constructible_from<M, const ParameterValues&> || std::default_initializable<M>);

/// M::Parameters(), or none when M declares no parameters.
template <typename M>
std::vector<ParameterSpec> ModelParameters() {
  if constexpr (requires { { M::Parameters() } -> std::convertible_to<std::vector<ParameterSpec>>; }) {
    return M::Parameters();
  } else {
    return {};
  }
}

/// M(values), or M{} for a model without a constructor from parameter values.
template <typename M>
M ConstructModel(const ParameterValues& values) {
  if constexpr (std::constructible_from<M, const ParameterValues&>) {
    return M(values);
  } else {
    return M{};
  }
}

template <typename M>
concept HasRunningCost = requires(const M& m, double t, std::span<const double> in) {
  { m.RunningCost(t, in, in, in) } -> std::convertible_to<double>;
};

template <typename M>
concept HasRunningResiduals =
    requires(const M& m, double t, std::span<const double> in, std::span<double> out) {
      { M::kRunningResiduals } -> std::convertible_to<int>;
      m.RunningResiduals(t, in, in, in, out);
    };

template <typename M>
concept HasPathConstraints =
    requires(const M& m, double t, std::span<const double> in, std::span<double> out) {
      m.PathConstraints(t, in, in, in, out);
    };

template <typename M>
concept HasTerminalCost = requires(const M& m, double t, std::span<const double> in) {
  { m.TerminalCost(t, in, t, in, in) } -> std::convertible_to<double>;
};

template <typename M>
concept HasBoundaryConstraints =
    requires(const M& m, double t, std::span<const double> in, std::span<double> out) {
      m.BoundaryConstraints(t, in, t, in, in, out);
    };

template <typename M>
concept HasDerived = requires(const M& m, const Trajectory& trajectory) {
  { m.Derived(trajectory) } -> std::convertible_to<std::vector<DerivedValue>>;
};

}  // namespace ocplab
