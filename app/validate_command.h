// `ocplab validate`: every problem with a known optimum solved with one transcription and
// solver, the objective printed beside the reference with the relative error and the
// verification of the solution.
#pragma once

#include <ostream>
#include <string>

#include "ocplab/core/problem_registry.h"
#include "ocplab/solvers/solver.h"

namespace ocplab::cli {

struct ValidateRequest {
  std::string transcription = "hermite-simpson";
  int nodes = 100;
  std::string solver = "ipopt";
  solvers::SolverOptions options;
  bool json = false;
  std::string out_directory;  ///< Empty: write nothing.
};

/// Solves every problem of `registry` that has a reference.  Returns the exit code: 0 when
/// every solve succeeded, 1 otherwise.
int RunValidate(const ProblemRegistry& registry, const ValidateRequest& request,
                std::ostream& out);

}  // namespace ocplab::cli
