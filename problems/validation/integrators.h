// The integrator chains: the single integrator x' = u (state x, control u), the dynamics of the
// scalar LQR (lq_scalar.h), and the double integrator x' = v, v' = u (states x, v; control u),
// the dynamics of Bryson-Denham in one phase (bryson_denham.h) and in three
// (bryson_denham_three_phase.h).  A model derives from one and states its own dimensions,
// cost, bounds and setup.
#pragma once

#include <span>

namespace ocplab::problems::validation {

/// x' = u.
struct SingleIntegrator {
  template <typename T>
  void Dynamics(const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> xdot) const {
    xdot[0] = u[0];
  }
};

/// x' = v, v' = u.
struct DoubleIntegrator {
  template <typename T>
  void Dynamics(const T&, std::span<const T> x, std::span<const T> u, std::span<const T>,
                std::span<T> xdot) const {
    xdot[0] = x[1];
    xdot[1] = u[0];
  }
};

}  // namespace ocplab::problems::validation
