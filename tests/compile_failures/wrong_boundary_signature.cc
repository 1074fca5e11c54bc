// Must not compile: BoundaryConstraints takes std::vector instead of std::span, so it would
// never be called although kDimensions.boundary = 1.
#include <vector>

#include "ocplab/core/autodiff_problem.h"

namespace {

struct WrongBoundary {
  static constexpr ocplab::Dimensions kDimensions{.states = 1, .controls = 1, .boundary = 1};
  ocplab::PhaseSetup Setup() const { return {}; }
  template <typename T>
  void Dynamics(const T&, std::span<const T>, std::span<const T> u, std::span<const T>,
                std::span<T> xdot) const {
    xdot[0] = u[0];
  }
  template <typename T>
  void BoundaryConstraints(const T&, const std::vector<T>& x0, const T&, const std::vector<T>&,
                           const std::vector<T>&, std::vector<T>& b) const {
    b[0] = x0[0];
  }
};

}  // namespace

template class ocplab::AutoDiffProblem<WrongBoundary>;
