// Must not compile: kDimensions.path = 1 but the path constraint is misspelt
// ("PathConstraint"), which would otherwise leave the constraint silently out.
#include "ocplab/core/autodiff_problem.h"

namespace {

struct MisspeltPath {
  static constexpr ocplab::Dimensions kDimensions{.states = 1, .controls = 1, .path = 1};
  ocplab::PhaseSetup Setup() const { return {}; }
  template <typename T>
  void Dynamics(const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> xdot) const {
    xdot[0] = u[0];
  }
  template <typename T>
  void PathConstraint(const T&, std::span<const T> x, std::span<const T>, std::span<const T>,
                      std::span<T> g) const {
    g[0] = x[0];
  }
};

}  // namespace

template class ocplab::AutoDiffProblem<MisspeltPath>;
