// Must not compile: Derived without `const`, whose results would silently be missing from
// every solve.
#include <vector>

#include "ocplab/core/autodiff_problem.h"

namespace {

struct NonConstDerived {
  static constexpr ocplab::Dimensions kDimensions{.states = 1, .controls = 1};
  ocplab::PhaseSetup Setup() const { return {}; }
  template <typename T>
  void Dynamics(const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> xdot) const {
    xdot[0] = u[0];
  }
  std::vector<ocplab::DerivedValue> Derived(const ocplab::Trajectory&) { return {{"one", 1.0}}; }
};

}  // namespace

template class ocplab::AutoDiffProblem<NonConstDerived>;
