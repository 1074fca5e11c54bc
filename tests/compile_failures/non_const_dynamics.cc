// Must not compile: Dynamics without `const`, added as a phase of a multi-phase problem; the
// error is the model check's, not an unsatisfied constraint of AddPhase.
#include "ocplab/core/multiphase_problem.h"

namespace {

struct NonConstDynamics {
  static constexpr ocplab::Dimensions kDimensions{.states = 1, .controls = 1};
  ocplab::PhaseSetup Setup() const { return {}; }
  template <typename T>
  void Dynamics(const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> xdot) {
    xdot[0] = u[0];
  }
};

}  // namespace

int AddPhase(ocplab::MultiPhaseProblem& problem) {
  return problem.AddPhase("phase", NonConstDynamics{});
}
