// A problem outside the ocplab libraries: the examples' lander (examples/lander.h) in a
// shared library of its own that registers it when loaded, as a researcher's would; the
// Python tests load it with ocplab.load_library and solve it.
#include "lander.h"

#include "ocplab/core/problem_registry.h"

namespace {

const bool registered = ocplab::RegisterProblem<examples::Lander>(
    "python-test-lander", "the examples' minimum-time lander, loaded from a shared library");

}  // namespace
