// Compile-time checks of a user's model (core/model.h), so that a mistake is a compiler error
// naming the member and its expected signature, not a member silently left out (a running
// cost declared without `const` would otherwise be ignored: J = 0, and the solver converges).
//
// Each function is checked for the scalar types ocplab evaluates it with: double, the
// first-order dual number Dual<n> and the nested Dual2<n> (n the size of the point
// z = [x, u, p, t] or of the boundary point w = [t0, x0, tf, xf, p]).  Checked:
//   - the required members: Setup and Dynamics have their signatures;
//   - every optional member that is declared by name (RunningCost, RunningResiduals,
//     PathConstraints, TerminalCost, BoundaryConstraints, Derived, Parameters) has its
//     signature, so that one that is not const, not a template on T, not static
//     (Parameters) or with other arguments is an error instead of being ignored;
//   - a declared dimension has its function (path: PathConstraints, boundary:
//     BoundaryConstraints) and a function has its dimension;
//   - RunningResiduals comes with kRunningResiduals and without a RunningCost (the cost is
//     derived from the residuals, so the two cannot disagree).
// "Declared by name" (the Names* concepts) is: a member function or data member of that name
// (&M::X), a member function template (&M::template X<double>), or an overload set or generic
// member that a non-const model can call with the expected arguments of type double.  A member
// whose requires-clause is not satisfied counts as absent (a wrapper such as WithIntegrals,
// core/integral_constraints.h, declares its costs only when the model it wraps has them).  Not
// recognised: an overload set of several members, none of which takes the expected arguments.
//
// A body that does not compile with the dual numbers (for instance a constant T built from a
// double) is reported by the compiler inside the body; the fixes are in core/dual_numbers.h
// (integer literals are accepted; write ocplab::Constant<T>(c)).
#pragma once

#include <concepts>
#include <span>
#include <vector>

#include "ocplab/core/dual_numbers.h"
#include "ocplab/core/model.h"
#include "ocplab/core/parameters.h"
#include "ocplab/core/phase_setup.h"
#include "ocplab/core/trajectory.h"

namespace ocplab {
namespace model_checks {

// The expected signatures: callable on a const model with arguments of scalar type T.
template <typename M>
concept SetupFor = requires(const M& m) {
  { m.Setup() } -> std::convertible_to<PhaseSetup>;
};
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
/// The static Parameters() that ModelParameters (core/model.h) reads.
template <typename M>
concept ParametersFor = requires {
  { M::Parameters() } -> std::convertible_to<std::vector<ParameterSpec>>;
};

// Declared by name, whatever the signature (see the header comment).
template <typename M>
concept NamesRunningCost =
    requires { &M::RunningCost; } || requires { &M::template RunningCost<double>; } ||
    requires(M& m, const double& t, std::span<const double> in) { m.RunningCost(t, in, in, in); };
template <typename M>
concept NamesRunningResiduals =
    requires { &M::RunningResiduals; } || requires { &M::template RunningResiduals<double>; } ||
    requires(M& m, const double& t, std::span<const double> in, std::span<double> out) {
      m.RunningResiduals(t, in, in, in, out);
    };
template <typename M>
concept NamesPathConstraints =
    requires { &M::PathConstraints; } || requires { &M::template PathConstraints<double>; } ||
    requires(M& m, const double& t, std::span<const double> in, std::span<double> out) {
      m.PathConstraints(t, in, in, in, out);
    };
template <typename M>
concept NamesTerminalCost =
    requires { &M::TerminalCost; } || requires { &M::template TerminalCost<double>; } ||
    requires(M& m, const double& t, std::span<const double> in) {
      m.TerminalCost(t, in, t, in, in);
    };
template <typename M>
concept NamesBoundaryConstraints =
    requires { &M::BoundaryConstraints; } ||
    requires { &M::template BoundaryConstraints<double>; } ||
    requires(M& m, const double& t, std::span<const double> in, std::span<double> out) {
      m.BoundaryConstraints(t, in, t, in, in, out);
    };
template <typename M>
concept NamesDerived = requires { &M::Derived; } ||
                       requires(M& m, const Trajectory& trajectory) { m.Derived(trajectory); };
template <typename M>
concept NamesParameters = requires { &M::Parameters; } || requires(M& m) { m.Parameters(); };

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
  static_assert(SetupFor<M>,
                "ocplab model: Setup must be `ocplab::PhaseSetup Setup() const` (missing, "
                "misspelt, not const or with arguments?)");
  static_assert(DynamicsFor<M, double> && DynamicsFor<M, P1> && DynamicsFor<M, P2>,
                "ocplab model: Dynamics must be `template <typename T> void Dynamics(const T& t, "
                "std::span<const T> x, std::span<const T> u, std::span<const T> p, "
                "std::span<T> xdot) const` (missing, misspelt, not const, not a template on T "
                "or with other arguments?)");
  static_assert(!NamesRunningCost<M> ||
                    (RunningCostFor<M, double> && RunningCostFor<M, P1> && RunningCostFor<M, P2>),
                "ocplab model: RunningCost must be `template <typename T> T RunningCost(const T& "
                "t, std::span<const T> x, std::span<const T> u, std::span<const T> p) const` "
                "(declared, but not const, not a template on T or with other arguments)");
  static_assert(!NamesRunningResiduals<M> ||
                    (HasRunningResiduals<M> && RunningResidualsFor<M, P1> &&
                     RunningResidualsFor<M, P2>),
                "ocplab model: RunningResiduals needs `static constexpr int kRunningResiduals` "
                "and the signature `template <typename T> void RunningResiduals(const T& t, "
                "std::span<const T> x, std::span<const T> u, std::span<const T> p, "
                "std::span<T> r) const` (declared, but not const, not a template on T or with "
                "other arguments?)");
  static_assert(!requires { M::kRunningResiduals; } || NamesRunningResiduals<M>,
                "ocplab model: kRunningResiduals is declared but there is no member `template "
                "<typename T> void RunningResiduals(const T& t, std::span<const T> x, "
                "std::span<const T> u, std::span<const T> p, std::span<T> r) const`");
  static_assert(!(HasRunningResiduals<M> && HasRunningCost<M>),
                "ocplab model: give RunningResiduals or RunningCost, not both: with residuals the "
                "running cost is L = 1/2 sum r_i^2");
  // With a declared dimension, the message that says so; without, the signature's.
  static_assert(dims.path == 0 || (PathConstraintsFor<M, double> && PathConstraintsFor<M, P1> &&
                                   PathConstraintsFor<M, P2>),
                "ocplab model: kDimensions.path > 0 but there is no member `template <typename T> "
                "void PathConstraints(const T& t, std::span<const T> x, std::span<const T> u, "
                "std::span<const T> p, std::span<T> g) const` (misspelt, wrong signature or not "
                "const?)");
  static_assert(dims.path > 0 || !NamesPathConstraints<M> || PathConstraintsFor<M, double>,
                "ocplab model: PathConstraints must be `template <typename T> void "
                "PathConstraints(const T& t, std::span<const T> x, std::span<const T> u, "
                "std::span<const T> p, std::span<T> g) const` (declared, but not const or with "
                "other arguments), with kDimensions.path its number of outputs");
  static_assert(dims.path > 0 || !PathConstraintsFor<M, double>,
                "ocplab model: PathConstraints is defined but kDimensions.path is 0");
  static_assert(dims.boundary == 0 ||
                    (BoundaryConstraintsFor<M, double> && BoundaryConstraintsFor<M, B1> &&
                     BoundaryConstraintsFor<M, B2>),
                "ocplab model: kDimensions.boundary > 0 but there is no member `template "
                "<typename T> void BoundaryConstraints(const T& t0, std::span<const T> x0, "
                "const T& tf, std::span<const T> xf, std::span<const T> p, std::span<T> b) "
                "const` (misspelt, wrong signature or not const?)");
  static_assert(dims.boundary > 0 || !NamesBoundaryConstraints<M> ||
                    BoundaryConstraintsFor<M, double>,
                "ocplab model: BoundaryConstraints must be `template <typename T> void "
                "BoundaryConstraints(const T& t0, std::span<const T> x0, const T& tf, "
                "std::span<const T> xf, std::span<const T> p, std::span<T> b) const` (declared, "
                "but not const or with other arguments), with kDimensions.boundary its number of "
                "outputs");
  static_assert(dims.boundary > 0 || !BoundaryConstraintsFor<M, double>,
                "ocplab model: BoundaryConstraints is defined but kDimensions.boundary is 0");
  static_assert(!NamesTerminalCost<M> || (TerminalCostFor<M, double> &&
                                          TerminalCostFor<M, B1> && TerminalCostFor<M, B2>),
                "ocplab model: TerminalCost must be `template <typename T> T TerminalCost(const "
                "T& t0, std::span<const T> x0, const T& tf, std::span<const T> xf, "
                "std::span<const T> p) const` (declared, but not const, not a template on T or "
                "with other arguments)");
  static_assert(!NamesDerived<M> || HasDerived<M>,
                "ocplab model: Derived must be `std::vector<ocplab::DerivedValue> Derived(const "
                "ocplab::Trajectory& trajectory) const` (declared, but not const or with another "
                "signature)");
  static_assert(!NamesParameters<M> || ParametersFor<M>,
                "ocplab model: Parameters must be `static std::vector<ocplab::ParameterSpec> "
                "Parameters()` (declared, but not static or with another signature)");
  return true;
}

}  // namespace ocplab
