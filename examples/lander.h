// A vertical landing in minimum time with a descent-speed limit.
//
// Height h and vertical speed v (both normalised: gravity g = 1), thrust acceleration
// a in [0, 2] (so the net acceleration a - g lies in [-1, 1]):
//   minimise  tf
//   subject to  h' = v,  v' = a - 1,
//               h(0) = h0, v(0) = 0,  h(tf) = 0, v(tf) = 0,  tf free,
//               v(t) >= -v_max                                   (path constraint).
//
// Answer (derived in docs/writing-a-problem.md).  Without the limit (v_max >= sqrt(h0)) the
// optimum is bang-bang: free fall (a = 0) for sqrt(h0), full thrust (a = 2) for sqrt(h0),
// tf = 2 sqrt(h0).  With v_max < sqrt(h0): free fall until v = -v_max (time v_max), a descent
// at -v_max with a = 1 for (h0 - v_max^2) / v_max, full thrust for v_max, so
//   tf* = h0 / v_max + v_max,
// and the thrust integral (the fuel, in units of the mass) is
//   F* = 1 (h0 - v_max^2) / v_max + 2 v_max = h0 / v_max + v_max = tf*.
#pragma once

#include <cmath>
#include <span>
#include <vector>

#include <ocplab/core/model.h>
#include <ocplab/core/trajectory.h>

namespace examples {

class Lander {
 public:
  // States h, v; control a; one path constraint; no boundary constraints beyond the bounds.
  static constexpr ocplab::Dimensions kDimensions{.states = 2, .controls = 1, .path = 1};

  static std::vector<ocplab::ParameterSpec> Parameters() {
    return {ocplab::ParameterSpec::Real("h0", 1.0, 0.1, 10.0, "", "initial height"),
            ocplab::ParameterSpec::Real("v_max", 0.5, 0.05, 10.0, "", "descent-speed limit")};
  }

  explicit Lander(const ocplab::ParameterValues& values)
      : h0_(values.Real("h0")), v_max_(values.Real("v_max")) {}

  /// The optimal final time (see the header comment).
  double OptimalTime() const {
    return v_max_ >= std::sqrt(h0_) ? 2.0 * std::sqrt(h0_) : h0_ / v_max_ + v_max_;
  }

  ocplab::PhaseSetup Setup() const {
    ocplab::PhaseSetup setup;
    setup.state_names = {"h", "v"};
    setup.control_names = {"a"};
    setup.path_names = {"descent_speed"};
    const double tf = OptimalTime();
    setup.time = {0.0, 0.0, 0.1 * tf, 10.0 * tf};  // t0 = 0 fixed, tf free in a wide range
    setup.state = {{0.0, -ocplab::kInfinity}, {ocplab::kInfinity, ocplab::kInfinity}};
    setup.initial_state = ocplab::Bounds::Fixed({h0_, 0.0});
    setup.final_state = ocplab::Bounds::Fixed({0.0, 0.0});
    setup.control = {{0.0}, {2.0}};
    setup.path = {{-v_max_}, {ocplab::kInfinity}};  // v >= -v_max
    // A straight line down at half the limit, hovering thrust.
    const double guess_tf = 2.0 * h0_ / v_max_;
    setup.guess = ocplab::InitialGuess::Linear(0.0, guess_tf, {h0_, 0.0}, {0.0, 0.0}, {1.0},
                                               {1.0});
    setup.scales.time = tf;
    setup.reference = ocplab::Reference{
        tf, "accelerate, descend at the limit, brake: tf = h0/v_max + v_max (2 sqrt(h0) "
            "without the limit)"};
    return setup;
  }

  template <typename T>
  void Dynamics(const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> xdot) const {
    xdot[0] = x[1];
    xdot[1] = u[0] - 1;
  }

  template <typename T>
  void PathConstraints(const T&, std::span<const T> x, std::span<const T>, std::span<const T>,
                       std::span<T> g) const {
    g[0] = x[1];
  }

  /// Phi = tf: minimum time.
  template <typename T>
  T TerminalCost(const T&, std::span<const T>, const T& tf, std::span<const T>,
                 std::span<const T>) const {
    return tf;
  }

  /// The fuel F = integral a dt (trapezoidal rule on a fine grid of the solution's control)
  /// and the final time.
  std::vector<ocplab::DerivedValue> Derived(const ocplab::Trajectory& trajectory) const {
    constexpr int kSamples = 4000;
    const double duration = trajectory.tf - trajectory.t0;
    double fuel = 0.0;
    std::vector<double> a(1);
    for (int k = 0; k <= kSamples; ++k) {
      trajectory.Control(trajectory.t0 + duration * k / kSamples, a);
      fuel += (k == 0 || k == kSamples ? 0.5 : 1.0) * a[0] * duration / kSamples;
    }
    return {{"final_time", trajectory.tf}, {"fuel", fuel}};
  }

 private:
  double h0_, v_max_;
};

}  // namespace examples
