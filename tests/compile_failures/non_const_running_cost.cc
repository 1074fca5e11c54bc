// Must not compile: RunningCost without `const`, which the const model never calls, so that
// J would be 0 and the solver would report a converged solve of a problem without its cost.
#include "ocplab/core/autodiff_problem.h"
#include "tests/compile_failures/integrator.h"

namespace {

struct NonConstRunningCost : ocplab::test::Integrator {
  template <typename T>
  T RunningCost(const T&, std::span<const T>, std::span<const T> u, std::span<const T>) {
    return 0.5 * u[0] * u[0];
  }
};

}  // namespace

template class ocplab::AutoDiffProblem<NonConstRunningCost>;
