// Must not compile: RunningCost without the parameters' argument p, so that it would never be
// called and J would be 0.
#include "ocplab/core/autodiff_problem.h"
#include "tests/compile_failures/integrator.h"

namespace {

struct RunningCostWithoutParameters : ocplab::test::Integrator {
  template <typename T>
  T RunningCost(const T&, std::span<const T>, std::span<const T> u) const {
    return 0.5 * u[0] * u[0];
  }
};

}  // namespace

template class ocplab::AutoDiffProblem<RunningCostWithoutParameters>;
