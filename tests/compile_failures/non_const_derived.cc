// Must not compile: Derived without `const`, whose results would silently be missing from
// every solve.
#include <vector>

#include "ocplab/core/autodiff_problem.h"
#include "tests/compile_failures/integrator.h"

namespace {

struct NonConstDerived : ocplab::test::Integrator {
  std::vector<ocplab::DerivedValue> Derived(const ocplab::Trajectory&) { return {{"one", 1.0}}; }
};

}  // namespace

template class ocplab::AutoDiffProblem<NonConstDerived>;
