// One solve through ocplab::Solve with its defaults but for the problem, the nodes and the
// solver: Hermite-Simpson on `nodes` uniform intervals, the problem's default parameters and
// the default solver options.
#pragma once

#include <string>

#include "ocplab/solve/solve.h"
#include "ocplab/solvers/registry.h"
#include "tests/support/registered_problems.h"

namespace ocplab::test {

/// The result of ocplab::Solve for the registered `problem` on `nodes` intervals by `solver`.
inline SolveResult SolveThroughPipeline(const std::string& problem, int nodes,
                                        const std::string& solver) {
  SolveOptions options;
  options.intervals = nodes;
  options.solver = solvers::MakeSolver(solver);
  return Solve(MakeRegisteredProblem(problem), options);
}

}  // namespace ocplab::test
