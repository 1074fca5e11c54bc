// A hanging chain of given length between two points: the catenary, with the length as an
// integral constraint carried by an extra state.
//
// The chain y(x), x in [0, 1] (x plays the role of time), hangs from y(0) = a to y(1) = b and
// has length L; its potential energy (per unit weight) is minimal:
//   minimise  integral_0^1 y sqrt(1 + y'^2) dx
//   subject to  integral_0^1 sqrt(1 + y'^2) dx = L.
// As an optimal-control problem: control u = y', states y and the arc length s,
//   y' = u,  s' = sqrt(1 + u^2),  y(0) = a, y(1) = b, s(0) = 0,
//   boundary constraint  s(1) - L = 0  (the integral constraint).
// This is problem 1 of COPS 3.0 (Dolan, More, Munson 2004), with a = 1, b = 3, L = 4 there.
//
// Answer (derived in docs/writing-a-problem.md): the catenary y = C + c cosh((x - x0)/c).
// With k = (1 - 2 x0) / (2c) the length and height conditions become
//   2 c sinh(1/(2c)) cosh(k) = L,   2 c sinh(1/(2c)) sinh(k) = b - a,
// so 2 c sinh(1/(2c)) = sqrt(L^2 - (b - a)^2) fixes c (the left side falls from infinity to 1
// as c grows: one root when L^2 > 1 + (b - a)^2), tanh(k) = (b - a)/L fixes x0 = 1/2 - c k,
// and C = a - c cosh(x0/c).  The energy is
//   J* = C L + c/2 + (c^2/4) (sinh(2 (1 - x0)/c) + sinh(2 x0/c)).
// For COPS' data: c = 0.16370, x0 = 0.41008, C = -0.0089124, J* = 5.0684801.
#pragma once

#include <cmath>
#include <span>
#include <vector>

#include <ocplab/core/error.h>
#include <ocplab/core/model.h>
#include <ocplab/core/trajectory.h>

namespace examples {

/// The catenary through (0, a) and (1, b) with length L (see the header comment).
struct Catenary {
  double c = 0.0, x0 = 0.0, C = 0.0;

  /// Throws ocplab::InvalidInput (field "--set length") unless L > sqrt(1 + (b - a)^2).
  Catenary(double a, double b, double length) {
    const double chord = std::sqrt(1.0 + (b - a) * (b - a));
    if (!(length > chord * (1.0 + 1e-9))) {
      throw ocplab::InvalidInput("--set length", ocplab::FormatNumber(length),
                                 "more than the distance between the ends, " +
                                     ocplab::FormatNumber(chord));
    }
    // 2 c sinh(1/(2c)) = target, in q = 1/(2c): sinh(q)/q = target, by Newton from above.
    const double target = std::sqrt(length * length - (b - a) * (b - a));
    double q = std::asinh(target) + 1.0;  // sinh(q)/q > target there
    for (int i = 0; i < 100; ++i) {
      const double f = std::sinh(q) / q - target;
      const double df = (q * std::cosh(q) - std::sinh(q)) / (q * q);
      const double step = f / df;
      q -= step;
      if (std::abs(step) < 1e-15 * q) break;
    }
    c = 1.0 / (2.0 * q);
    x0 = 0.5 - c * std::atanh((b - a) / length);
    C = a - c * std::cosh(x0 / c);
  }

  double Height(double x) const { return C + c * std::cosh((x - x0) / c); }
  double Energy(double length) const {
    return C * length + c / 2.0 +
           c * c / 4.0 * (std::sinh(2.0 * (1.0 - x0) / c) + std::sinh(2.0 * x0 / c));
  }
};

class HangingChain {
 public:
  // States y, s; control u = y'; one boundary constraint (the length).
  static constexpr ocplab::Dimensions kDimensions{.states = 2, .controls = 1, .boundary = 1};

  static std::vector<ocplab::ParameterSpec> Parameters() {
    return {ocplab::ParameterSpec::Real("a", 1.0, -10.0, 10.0, "", "height of the left end"),
            ocplab::ParameterSpec::Real("b", 3.0, -10.0, 10.0, "", "height of the right end"),
            ocplab::ParameterSpec::Real("length", 4.0, 1.0, 20.0, "",
                                        "length of the chain (more than the ends' distance)")};
  }

  explicit HangingChain(const ocplab::ParameterValues& values)
      : a_(values.Real("a")),
        b_(values.Real("b")),
        length_(values.Real("length")),
        catenary_(a_, b_, length_) {}

  ocplab::PhaseSetup Setup() const {
    ocplab::PhaseSetup setup;
    setup.state_names = {"y", "s"};
    setup.control_names = {"u"};
    setup.boundary_names = {"length"};
    setup.time = {0.0, 0.0, 1.0, 1.0};
    setup.state = ocplab::Bounds::Free(2);
    setup.initial_state = ocplab::Bounds::Fixed({a_, 0.0});
    setup.final_state = {{b_, -ocplab::kInfinity}, {b_, ocplab::kInfinity}};
    setup.control = ocplab::Bounds::Free(1);
    setup.boundary = ocplab::Bounds::Fixed({0.0});
    // A sagging parabola of about the right length: y = a + (b - a) x - d x (1 - x).
    const double a = a_, b = b_, sag = length_;
    setup.guess.t0 = 0.0;
    setup.guess.tf = 1.0;
    setup.guess.at = [a, b, sag](double x, std::span<double> state, std::span<double> u) {
      state[0] = a + (b - a) * x - sag * x * (1.0 - x);
      state[1] = sag * x;
      u[0] = (b - a) - sag * (1.0 - 2.0 * x);
    };
    setup.reference = ocplab::Reference{
        catenary_.Energy(length_),
        "the catenary y = C + c cosh((x - x0)/c) through the ends with the given length"};
    return setup;
  }

  template <typename T>
  void Dynamics(const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> xdot) const {
    using std::sqrt;
    xdot[0] = u[0];
    xdot[1] = sqrt(1 + u[0] * u[0]);
  }

  /// L = y sqrt(1 + u^2): the potential energy of the element ds.
  template <typename T>
  T RunningCost(const T&, std::span<const T> x, std::span<const T> u, std::span<const T>) const {
    using std::sqrt;
    return x[0] * sqrt(1 + u[0] * u[0]);
  }

  /// b = s(1) - L: the integral constraint.
  template <typename T>
  void BoundaryConstraints(const T&, std::span<const T>, const T&, std::span<const T> xf,
                           std::span<const T>, std::span<T> b) const {
    b[0] = xf[1] - length_;
  }

  /// The lowest point of the solution at its nodes, beside the catenary's, and the length.
  std::vector<ocplab::DerivedValue> Derived(const ocplab::Trajectory& trajectory) const {
    double lowest = trajectory.nodes.states(0, 0);
    for (int j = 0; j < trajectory.nodes.states.rows(); ++j) {
      lowest = std::min(lowest, trajectory.nodes.states(j, 0));
    }
    const double exact_lowest =
        catenary_.x0 > 0.0 && catenary_.x0 < 1.0 ? catenary_.C + catenary_.c : std::min(a_, b_);
    const auto& last = trajectory.nodes.states.row(trajectory.nodes.states.rows() - 1);
    return {{"lowest_point", lowest},
            {"catenary_lowest_point", exact_lowest},
            {"length", last(1)}};
  }

 private:
  double a_, b_, length_;
  Catenary catenary_;
};

}  // namespace examples
