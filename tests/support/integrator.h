// The single integrator, the model several tests are built on: x' = u (one state, one
// control; problems/validation/integrators.h), its energy L = u^2 / 2 and the area under x,
// h = x, as an integral constraint's integrand (core/integral_constraints.h).  A test's model
// derives from the pieces it needs and states only its setup and what its test is about.
#pragma once

#include <span>

#include "ocplab/core/phase_setup.h"
#include "ocplab/problems/validation/integrators.h"

namespace ocplab::test {

/// x' = u, with its dimensions.
struct IntegratorDynamics : problems::validation::SingleIntegrator {
  static constexpr Dimensions kDimensions{.states = 1, .controls = 1};
};

/// L = u^2 / 2.
struct EnergyCost {
  template <typename T>
  T RunningCost(const T&, std::span<const T>, std::span<const T> u, std::span<const T>) const {
    return 0.5 * u[0] * u[0];
  }
};

/// h = x: the area under x.
struct AreaUnderX {
  static constexpr int kIntegrals = 1;
  template <typename T>
  void Integrands(const T&, std::span<const T> x, std::span<const T>, std::span<const T>,
                  std::span<T> h) const {
    h[0] = x[0];
  }
};

}  // namespace ocplab::test
