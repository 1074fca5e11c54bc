#include "ocplab/solve/trajectory_guess.h"

#include <memory>

namespace ocplab {

InitialGuess GuessFrom(const Trajectory& previous) {
  auto trajectory = std::make_shared<const Trajectory>(previous);
  InitialGuess guess;
  guess.t0 = previous.t0;
  guess.tf = previous.tf;
  guess.parameters = previous.parameters;
  guess.at = [trajectory](double t, std::span<double> x, std::span<double> u) {
    trajectory->State(t, x);
    trajectory->Control(t, u);
  };
  return guess;
}

}  // namespace ocplab
