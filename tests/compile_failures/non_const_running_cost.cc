// Must not compile: RunningCost without `const`, which the const model never calls, so that
// J would be 0 and the solver would report a converged solve of a problem without its cost.
#include "ocplab/core/autodiff_problem.h"

namespace {

struct NonConstRunningCost {
  static constexpr ocplab::Dimensions kDimensions{.states = 1, .controls = 1};
  ocplab::PhaseSetup Setup() const { return {}; }
  template <typename T>
  void Dynamics(const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> xdot) const {
    xdot[0] = u[0];
  }
  template <typename T>
  T RunningCost(const T&, std::span<const T>, std::span<const T> u, std::span<const T>) {
    return 0.5 * u[0] * u[0];
  }
};

}  // namespace

template class ocplab::AutoDiffProblem<NonConstRunningCost>;
