// The command line's hooks for multi-phase problems (core/multiphase_problem.h): `ocplab solve`
// on a multi-phase entry, and the phases `ocplab list` shows under it.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "ocplab/core/problem_registry.h"
#include "ocplab/solve/solve_options.h"

namespace ocplab::cli {

/// `ocplab solve`'s names and numbers for a multi-phase problem.
struct MultiPhaseCommand {
  std::vector<std::string> assignments;  ///< "name=value" parameter settings.
  /// One specification for every phase, or one per phase joined by ','.
  std::string transcription = "hermite-simpson";
  int nodes = 100;    ///< For every phase.
  int segments = 1;   ///< For every phase with a pseudospectral method.
  std::string solver = "ipopt";
  std::string warm_start;  ///< "ceres" or empty.
};

/// Solves the multi-phase `entry` with `options` (solver options and refinement already set)
/// and the methods, meshes, solver and warm start of `command`; prints the summary or
/// (json) the JSON object, writes the outputs to `out_directory` when not empty.  Returns
/// the exit code; throws InvalidInput for a bad name or a count of methods that is neither 1
/// nor the number of phases.
int RunSolveMultiPhase(const ProblemEntry& entry, const MultiPhaseCommand& command,
                       SolveOptions options, bool json, const std::string& out_directory,
                       std::ostream& out);

/// One line per phase of a multi-phase entry (built with its default parameters): name,
/// sizes, the linkages into it.
void PrintPhases(const ProblemEntry& entry, std::ostream& out);

}  // namespace ocplab::cli
