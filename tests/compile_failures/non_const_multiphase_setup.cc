// Must not compile: a multi-phase model whose Setup is not const, given to a registry; the
// error names Setup and its signature instead of an unsatisfied constraint of Add.
#include "ocplab/core/problem_registry.h"

namespace {

struct NonConstMultiPhaseSetup {
  ocplab::MultiPhaseProblem Setup() { return {}; }
};

}  // namespace

void Register(ocplab::ProblemRegistry& registry) {
  registry.Add<NonConstMultiPhaseSetup>("non-const-setup", "Setup() is not const");
}
