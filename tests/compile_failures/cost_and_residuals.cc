// Must not compile: both RunningCost and RunningResiduals, which could disagree; the cost is
// derived from the residuals.
#include "ocplab/core/autodiff_problem.h"
#include "tests/compile_failures/integrator.h"

namespace {

struct CostAndResiduals : ocplab::test::Integrator {
  template <typename T>
  T RunningCost(const T&, std::span<const T>, std::span<const T> u, std::span<const T>) const {
    return 0.5 * u[0] * u[0];
  }
  static constexpr int kRunningResiduals = 1;
  template <typename T>
  void RunningResiduals(const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                        std::span<T> r) const {
    r[0] = u[0];
  }
};

}  // namespace

template class ocplab::AutoDiffProblem<CostAndResiduals>;
