// Must not compile: RunningCost without the parameters' argument p, so that it would never be
// called and J would be 0.
#include "ocplab/core/autodiff_problem.h"

namespace {

struct RunningCostWithoutParameters {
  static constexpr ocplab::Dimensions kDimensions{.states = 1, .controls = 1};
  ocplab::PhaseSetup Setup() const { return {}; }
  template <typename T>
  void Dynamics(const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> xdot) const {
    xdot[0] = u[0];
  }
  template <typename T>
  T RunningCost(const T&, std::span<const T>, std::span<const T> u) const {
    return 0.5 * u[0] * u[0];
  }
};

}  // namespace

template class ocplab::AutoDiffProblem<RunningCostWithoutParameters>;
