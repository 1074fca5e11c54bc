// Must not compile: TerminalCost without `const`, which would leave a minimum-time problem
// without its objective.
#include "ocplab/core/autodiff_problem.h"
#include "tests/compile_failures/integrator.h"

namespace {

struct NonConstTerminalCost : ocplab::test::Integrator {
  template <typename T>
  T TerminalCost(const T&, std::span<const T>, const T& tf, std::span<const T>,
                 std::span<const T>) {
    return tf;
  }
};

}  // namespace

template class ocplab::AutoDiffProblem<NonConstTerminalCost>;
