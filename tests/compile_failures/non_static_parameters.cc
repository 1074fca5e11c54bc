// Must not compile: Parameters not static, which the registry would not find, so that the
// model's parameters would silently be none.
#include <vector>

#include "ocplab/core/problem_registry.h"
#include "tests/compile_failures/integrator.h"

namespace {

struct NonStaticParameters : ocplab::test::Integrator {
  std::vector<ocplab::ParameterSpec> Parameters() const { return {}; }
};

}  // namespace

void Register(ocplab::ProblemRegistry& registry) {
  registry.Add<NonStaticParameters>("non-static-parameters", "Parameters() is not static");
}
