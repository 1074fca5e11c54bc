// The feasibility warm start (SolveOptions::feasibility_warm_start) of Solve: Ceres'
// feasible point, or its best point when it stops early, starts the final solver.
#pragma once

#include "ocplab/core/nlp.h"
#include "ocplab/solvers/ceres_feasibility_solver.h"
#include "ocplab/solvers/solver.h"

namespace ocplab {

/// Solves for a feasible point of `nlp` with Ceres under `solver_options` less its
/// `specific` options (the final solver's own, not Ceres'), sets it as the NLP's starting
/// point and takes Ceres' time off solver_options.max_seconds; returns Ceres' result.
inline solvers::SolverResult FeasibilityWarmStart(Nlp& nlp, solvers::SolverOptions& solver_options) {
  solvers::SolverOptions feasibility = solver_options;
  feasibility.specific.clear();
  solvers::SolverResult warm = solvers::CeresFeasibilitySolver().Solve(nlp, feasibility);
  nlp.SetInitialPoint(warm.x);
  solver_options.max_seconds -= warm.times.total;
  return warm;
}

}  // namespace ocplab
