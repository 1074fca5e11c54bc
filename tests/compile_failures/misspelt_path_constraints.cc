// Must not compile: kDimensions.path = 1 but the path constraint is misspelt
// ("PathConstraint"), which would otherwise leave the constraint silently out.
#include "ocplab/core/autodiff_problem.h"
#include "tests/compile_failures/integrator.h"

namespace {

struct MisspeltPath : ocplab::test::Integrator {
  static constexpr ocplab::Dimensions kDimensions{.states = 1, .controls = 1, .path = 1};
  template <typename T>
  void PathConstraint(const T&, std::span<const T> x, std::span<const T>, std::span<const T>,
                      std::span<T> g) const {
    g[0] = x[0];
  }
};

}  // namespace

template class ocplab::AutoDiffProblem<MisspeltPath>;
