// Must not compile: an event function without `const`, given to MultiPhaseProblem::AddEvent;
// the error names Event and its signature instead of an unsatisfied constraint.
#include "ocplab/core/multiphase_problem.h"

namespace {

struct NonConstEvent {
  static constexpr ocplab::EventDimensions kDimensions{.states = 1, .constraints = 1};
  template <typename T>
  void Event(const T&, std::span<const T> x, std::span<const T>, std::span<T> c) {
    c[0] = x[0];
  }
};

}  // namespace

void AddEvent(ocplab::MultiPhaseProblem& problem) {
  problem.AddEvent(0, ocplab::PhaseEnd::kEnd, NonConstEvent{}, ocplab::Bounds::Fixed({0.0}));
}
