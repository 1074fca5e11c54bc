// The model every compile-failure case starts from: x' = u, one state and one control, each
// member as core/model.h asks; a case derives from it and adds (or hides) the member it gets
// wrong, so that the compiler's message is about that member alone.
#pragma once

#include <span>

#include "ocplab/core/phase_setup.h"

namespace ocplab::test {

struct Integrator {
  static constexpr Dimensions kDimensions{.states = 1, .controls = 1};
  PhaseSetup Setup() const { return {}; }
  template <typename T>
  void Dynamics(const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> xdot) const {
    xdot[0] = u[0];
  }
};

}  // namespace ocplab::test
