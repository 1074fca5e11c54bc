// Must not compile: Parameters not static, which the registry would not find, so that the
// model's parameters would silently be none.
#include <vector>

#include "ocplab/core/problem_registry.h"

namespace {

struct NonStaticParameters {
  static constexpr ocplab::Dimensions kDimensions{.states = 1, .controls = 1};
  std::vector<ocplab::ParameterSpec> Parameters() const { return {}; }
  ocplab::PhaseSetup Setup() const { return {}; }
  template <typename T>
  void Dynamics(const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> xdot) const {
    xdot[0] = u[0];
  }
};

}  // namespace

void Register(ocplab::ProblemRegistry& registry) {
  registry.Add<NonStaticParameters>("non-static-parameters", "Parameters() is not static");
}
