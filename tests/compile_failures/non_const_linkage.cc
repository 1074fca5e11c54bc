// Must not compile: a linkage function without `const`, given to MultiPhaseProblem::Link; the
// error names Linkage and its signature instead of an unsatisfied constraint.
#include "ocplab/core/multiphase_problem.h"

namespace {

struct NonConstLinkage {
  static constexpr ocplab::LinkageDimensions kDimensions{
      .states_before = 1, .states_after = 1, .constraints = 1};
  template <typename T>
  void Linkage(const T&, std::span<const T> x_a, const T&, std::span<const T> x_b,
               std::span<const T>, std::span<const T>, std::span<T> c) {
    c[0] = x_b[0] - x_a[0];
  }
};

}  // namespace

int Link(ocplab::MultiPhaseProblem& problem) {
  return problem.Link(0, 1, NonConstLinkage{}, ocplab::Bounds::Fixed({0.0}));
}
