// Must not compile: BoundaryConstraints takes std::vector instead of std::span, so it would
// never be called although kDimensions.boundary = 1.
#include <vector>

#include "ocplab/core/autodiff_problem.h"
#include "tests/compile_failures/integrator.h"

namespace {

struct WrongBoundary : ocplab::test::Integrator {
  static constexpr ocplab::Dimensions kDimensions{.states = 1, .controls = 1, .boundary = 1};
  template <typename T>
  void BoundaryConstraints(const T&, const std::vector<T>& x0, const T&, const std::vector<T>&,
                           const std::vector<T>&, std::vector<T>& b) const {
    b[0] = x0[0];
  }
};

}  // namespace

template class ocplab::AutoDiffProblem<WrongBoundary>;
