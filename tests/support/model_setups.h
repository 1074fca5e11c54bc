// Phase setups (core/phase_setup.h) for the tests' small models, so that a model states only
// what its test depends on:
//   FreeSetup       named states and controls, all unbounded, the given time bounds and guess;
//   EveryKindSetup  kEveryKindDimensions, one of every kind of variable and function (states
//                   x0, x1, control u, parameter p, path constraint g, boundary constraint b),
//                   t0 in [0, 0.5] and tf in [1, 3] free, x, u and p unbounded.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "ocplab/core/phase_setup.h"

namespace ocplab::test {

/// States and controls named by the lists, unbounded; `time` and `guess` as given.
inline PhaseSetup FreeSetup(std::vector<std::string> state_names,
                            std::vector<std::string> control_names, TimeBounds time,
                            InitialGuess guess) {
  PhaseSetup setup;
  setup.state_names = std::move(state_names);
  setup.control_names = std::move(control_names);
  setup.time = time;
  setup.state = Bounds::Free(static_cast<int>(setup.state_names.size()));
  setup.control = Bounds::Free(static_cast<int>(setup.control_names.size()));
  setup.guess = std::move(guess);
  return setup;
}

/// Two states, a control, a parameter, a path and a boundary constraint.
inline constexpr Dimensions kEveryKindDimensions{
    .states = 2, .controls = 1, .parameters = 1, .path = 1, .boundary = 1};

/// The setup of a kEveryKindDimensions model with path bounds g_L <= g <= g_U = `path`,
/// boundary bounds `boundary` and the initial guess `guess` (which gives p).
inline PhaseSetup EveryKindSetup(Bounds path, Bounds boundary, InitialGuess guess) {
  PhaseSetup setup = FreeSetup({"x0", "x1"}, {"u"}, {0.0, 0.5, 1.0, 3.0}, std::move(guess));
  setup.parameter_names = {"p"};
  setup.path_names = {"g"};
  setup.boundary_names = {"b"};
  setup.parameter = Bounds::Free(1);
  setup.path = std::move(path);
  setup.boundary = std::move(boundary);
  return setup;
}

}  // namespace ocplab::test
