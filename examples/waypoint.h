// A multi-phase problem of a researcher's own: a cart (double integrator) that leaves rest at
// x = 0, passes the waypoint x = d at t = 1 and is back at rest at x = 0 at t = 2, with the
// least control energy.  Two phases, joined by continuity of time and state:
//   minimise  1/2 int_0^2 u^2 dt
//   subject to  x' = v,  v' = u,
//               x(0) = 0, v(0) = 0,  x(1) = d (the end of phase 1),  x(2) = 0, v(2) = 0.
//
// Answer: by symmetry v(1) = 0, so each leg is the rest-to-rest transfer over a distance d in
// unit time, the cubic x = d (3 t^2 - 2 t^3) with u = d (6 - 12 t), whose 1/2 int u^2 is 6 d^2;
// the two legs together J* = 12 d^2.  Hermite-Simpson and LGR represent the cubic arcs exactly.
#pragma once

#include <span>
#include <vector>

#include <ocplab/core/multiphase_problem.h>

namespace examples {

/// One leg: from (x0, 0) at t0 to the final position `xf` (its speed free, or 0 when `stop`)
/// at t0 + 1.
class Leg {
 public:
  static constexpr ocplab::Dimensions kDimensions{.states = 2, .controls = 1};

  Leg(double t0, double x0, double xf, bool stop) : t0_(t0), x0_(x0), xf_(xf), stop_(stop) {}

  ocplab::PhaseSetup Setup() const {
    ocplab::PhaseSetup setup;
    setup.state_names = {"x", "v"};
    setup.control_names = {"u"};
    setup.time = {t0_, t0_, t0_ + 1.0, t0_ + 1.0};  // both ends fixed
    setup.state = ocplab::Bounds::Free(2);
    setup.control = ocplab::Bounds::Free(1);
    setup.initial_state = {{x0_, stop_ ? -ocplab::kInfinity : 0.0},
                           {x0_, stop_ ? ocplab::kInfinity : 0.0}};
    setup.final_state = {{xf_, stop_ ? 0.0 : -ocplab::kInfinity},
                         {xf_, stop_ ? 0.0 : ocplab::kInfinity}};
    setup.guess = ocplab::InitialGuess::Linear(t0_, t0_ + 1.0, {x0_, 0.0}, {xf_, 0.0}, {0.0},
                                               {0.0});
    return setup;
  }

  template <typename T>
  void Dynamics(const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> xdot) const {
    xdot[0] = x[1];
    xdot[1] = u[0];
  }

  template <typename T>
  T RunningCost(const T&, std::span<const T>, std::span<const T> u, std::span<const T>) const {
    return 0.5 * u[0] * u[0];
  }

 private:
  double t0_, x0_, xf_;
  bool stop_;  ///< The leg that ends at rest (the second); the first starts at rest.
};

/// The two legs joined at the waypoint.
class Waypoint {
 public:
  static std::vector<ocplab::ParameterSpec> Parameters() {
    return {ocplab::ParameterSpec::Real("d", 1.0, 0.1, 10.0, "", "the waypoint's position")};
  }

  explicit Waypoint(const ocplab::ParameterValues& values) : d_(values.Real("d")) {}

  ocplab::MultiPhaseProblem Setup() const {
    ocplab::MultiPhaseProblem problem;
    problem.AddPhase("out", Leg(0.0, 0.0, d_, false));
    problem.AddPhase("back", Leg(1.0, d_, 0.0, true));
    problem.Link("out", "back");  // t and (x, v) continuous at the waypoint
    problem.reference = ocplab::Reference{12.0 * d_ * d_, "two rest-to-rest cubics: 12 d^2"};
    return problem;
  }

 private:
  double d_;
};

}  // namespace examples
