// Must not compile: an integrand whose Integrands is not const, wrapped by WithIntegrals.
#include "ocplab/core/integral_constraints.h"

namespace {

struct Integrator {
  static constexpr ocplab::Dimensions kDimensions{.states = 1, .controls = 1};
  ocplab::PhaseSetup Setup() const { return {}; }
  template <typename T>
  void Dynamics(const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> xdot) const {
    xdot[0] = u[0];
  }
};

struct NonConstIntegrands {
  static constexpr int kIntegrals = 1;
  template <typename T>
  void Integrands(const T&, std::span<const T> x, std::span<const T>, std::span<const T>,
                  std::span<T> h) {
    h[0] = x[0];
  }
};

}  // namespace

template class ocplab::WithIntegrals<Integrator, NonConstIntegrands>;
