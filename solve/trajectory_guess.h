// A solution turned into a starting guess: the warm start of every re-solve (mesh refinement,
// multi-phase refinement), sampled by the new NLP as it samples a problem's own guess.
#pragma once

#include "ocplab/core/phase_setup.h"
#include "ocplab/core/trajectory.h"

namespace ocplab {

/// A guess that follows `previous` (states and controls as its interpolation gives them, its
/// times and parameters); it keeps its own copy of the trajectory.
InitialGuess GuessFrom(const Trajectory& previous);

}  // namespace ocplab
