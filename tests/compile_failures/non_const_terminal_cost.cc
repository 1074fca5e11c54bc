// Must not compile: TerminalCost without `const`, which would leave a minimum-time problem
// without its objective.
#include "ocplab/core/autodiff_problem.h"

namespace {

struct NonConstTerminalCost {
  static constexpr ocplab::Dimensions kDimensions{.states = 1, .controls = 1};
  ocplab::PhaseSetup Setup() const { return {}; }
  template <typename T>
  void Dynamics(const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> xdot) const {
    xdot[0] = u[0];
  }
  template <typename T>
  T TerminalCost(const T&, std::span<const T>, const T& tf, std::span<const T>,
                 std::span<const T>) {
    return tf;
  }
};

}  // namespace

template class ocplab::AutoDiffProblem<NonConstTerminalCost>;
