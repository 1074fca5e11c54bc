// Compile-time checks of a user's model (core/model.h), so that a mistake is a compiler error
// naming the member and its expected signature, not a constraint silently left out.  Each
// function is checked for the scalar types ocplab evaluates it with: double, the first-order
// dual number Dual<n> and the nested Dual2<n> (n the size of the point z = [x, u, p, t] or of
// the boundary point w = [t0, x0, tf, xf, p]).  Checked: Dynamics is callable with every
// scalar type; a declared dimension has its function (path: PathConstraints, boundary:
// BoundaryConstraints) and a function has its dimension; RunningResiduals comes with
// kRunningResiduals and without a RunningCost (the cost is derived from the residuals, so the
// two cannot disagree); the optional costs take every scalar type.
//
// A body that does not compile with the dual numbers (for instance `2 * x` with an int, or a
// constant T built from a double) is reported by the compiler inside the body; the fixes are
// in core/dual_numbers.h (integer literals are accepted; write ocplab::Constant<T>(c)).
#pragma once

#include <span>

#include "ocplab/core/dual_numbers.h"
#include "ocplab/core/model.h"

namespace ocplab {
namespace model_checks {

template <typename M, typename T>
concept DynamicsFor = requires(const M& m, const T& t, std::span<const T> in, std::span<T> out) {
  m.Dynamics(t, in, in, in, out);
};
template <typename M, typename T>
concept RunningCostFor = requires(const M& m, const T& t, std::span<const T> in) {
  { m.RunningCost(t, in, in, in) } -> std::convertible_to<T>;
};
template <typename M, typename T>
concept RunningResidualsFor =
    requires(const M& m, const T& t, std::span<const T> in, std::span<T> out) {
      m.RunningResiduals(t, in, in, in, out);
    };
template <typename M, typename T>
concept PathConstraintsFor =
    requires(const M& m, const T& t, std::span<const T> in, std::span<T> out) {
      m.PathConstraints(t, in, in, in, out);
    };
template <typename M, typename T>
concept TerminalCostFor = requires(const M& m, const T& t, std::span<const T> in) {
  { m.TerminalCost(t, in, t, in, in) } -> std::convertible_to<T>;
};
template <typename M, typename T>
concept BoundaryConstraintsFor =
    requires(const M& m, const T& t, std::span<const T> in, std::span<T> out) {
      m.BoundaryConstraints(t, in, t, in, in, out);
    };

/// Any member named `RunningResiduals`, `PathConstraints`, ... whatever its signature.
template <typename M>
concept NamesRunningResiduals = requires { &M::template RunningResiduals<double>; };
template <typename M>
concept NamesPathConstraints = requires { &M::template PathConstraints<double>; };
template <typename M>
concept NamesBoundaryConstraints = requires { &M::template BoundaryConstraints<double>; };

}  // namespace model_checks

/// Static assertions on model M; `true` when they all hold (use: static_assert(CheckModel<M>())).
template <typename M>
consteval bool CheckModel() {
  using namespace model_checks;
  constexpr Dimensions dims = M::kDimensions;
  constexpr int kPoint = dims.states + dims.controls + dims.parameters + 1;
  constexpr int kBoundary = 2 * dims.states + dims.parameters + 2;
  using P1 = Dual<kPoint>;
  using P2 = Dual2<kPoint>;
  using B1 = Dual<kBoundary>;
  using B2 = Dual2<kBoundary>;
  static_assert(dims.states >= 1 && dims.controls >= 0 && dims.parameters >= 0 &&
                    dims.path >= 0 && dims.boundary >= 0,
                "ocplab model: kDimensions needs states >= 1 and no negative size");
  static_assert(DynamicsFor<M, double> && DynamicsFor<M, P1> && DynamicsFor<M, P2>,
                "ocplab model: Dynamics must be `template <typename T> void Dynamics(const T& t, "
                "std::span<const T> x, std::span<const T> u, std::span<const T> p, "
                "std::span<T> xdot) const`");
  static_assert(dims.path == 0 || (PathConstraintsFor<M, double> && PathConstraintsFor<M, P1> &&
                                   PathConstraintsFor<M, P2>),
                "ocplab model: kDimensions.path > 0 but there is no member `template <typename T> "
                "void PathConstraints(const T& t, std::span<const T> x, std::span<const T> u, "
                "std::span<const T> p, std::span<T> g) const` (misspelt, wrong signature or not "
                "const?)");
  static_assert(dims.path > 0 || !(PathConstraintsFor<M, double> || NamesPathConstraints<M>),
                "ocplab model: PathConstraints is defined but kDimensions.path is 0");
  static_assert(dims.boundary == 0 ||
                    (BoundaryConstraintsFor<M, double> && BoundaryConstraintsFor<M, B1> &&
                     BoundaryConstraintsFor<M, B2>),
                "ocplab model: kDimensions.boundary > 0 but there is no member `template "
                "<typename T> void BoundaryConstraints(const T& t0, std::span<const T> x0, "
                "const T& tf, std::span<const T> xf, std::span<const T> p, std::span<T> b) "
                "const` (misspelt, wrong signature or not const?)");
  static_assert(dims.boundary > 0 ||
                    !(BoundaryConstraintsFor<M, double> || NamesBoundaryConstraints<M>),
                "ocplab model: BoundaryConstraints is defined but kDimensions.boundary is 0");
  static_assert(!RunningCostFor<M, double> ||
                    (RunningCostFor<M, P1> && RunningCostFor<M, P2>),
                "ocplab model: RunningCost must be `template <typename T> T RunningCost(const T& "
                "t, std::span<const T> x, std::span<const T> u, std::span<const T> p) const`");
  static_assert(!TerminalCostFor<M, double> || (TerminalCostFor<M, B1> && TerminalCostFor<M, B2>),
                "ocplab model: TerminalCost must be `template <typename T> T TerminalCost(const "
                "T& t0, std::span<const T> x0, const T& tf, std::span<const T> xf, "
                "std::span<const T> p) const`");
  static_assert(!(RunningResidualsFor<M, double> || NamesRunningResiduals<M>) ||
                    (HasRunningResiduals<M> && RunningResidualsFor<M, P1> &&
                     RunningResidualsFor<M, P2>),
                "ocplab model: RunningResiduals needs `static constexpr int kRunningResiduals` "
                "and the signature `template <typename T> void RunningResiduals(const T& t, "
                "std::span<const T> x, std::span<const T> u, std::span<const T> p, "
                "std::span<T> r) const`");
  static_assert(!(HasRunningResiduals<M> && HasRunningCost<M>),
                "ocplab model: give RunningResiduals or RunningCost, not both: with residuals the "
                "running cost is L = 1/2 sum r_i^2");
  return true;
}

}  // namespace ocplab
