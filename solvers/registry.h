// Solvers by their command-line names.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ocplab/solvers/solver.h"

namespace ocplab::solvers {

/// Names accepted by MakeSolver, in display order.
std::vector<std::string> SolverNames();

/// The solver called `name`; throws InvalidInput (field "solver") listing the names otherwise.
std::unique_ptr<Solver> MakeSolver(const std::string& name);

}  // namespace ocplab::solvers
