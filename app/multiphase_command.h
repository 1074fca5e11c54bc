// The command line's hooks for multi-phase problems (core/multiphase_problem.h): the options
// of `ocplab solve`, `validate` and `bench` turned into MultiPhaseSolveOptions (one method for
// every phase, or one per phase joined by ','), and the phases `ocplab list` shows.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "ocplab/core/multiphase_problem.h"
#include "ocplab/core/problem_registry.h"
#include "ocplab/solve/multiphase_solve.h"
#include "ocplab/solve/solve_options.h"

namespace ocplab::cli {

/// The methods of a `--transcription` value: one, or one per phase separated by ','.
std::vector<std::string> PhaseMethods(const std::string& specification);

/// `options` (method, mesh size, solver, verdict, refinement already set) for `problem`, with
/// `methods` (PhaseMethods) applied per phase when there are several; every option checked
/// (MultiPhaseSolveOptions::Validate, each phase's NLP size).  Throws InvalidInput
/// ("--transcription") for a count of methods that is neither 1 nor the number of phases.
MultiPhaseSolveOptions MultiPhaseOptions(const MultiPhaseProblem& problem,
                                         const std::vector<std::string>& methods,
                                         const SolveOptions& options);

/// One line per phase of a multi-phase entry (built with its default parameters): name,
/// sizes, the linkages into it and their jumps.
void PrintPhases(const ProblemEntry& entry, std::ostream& out);

}  // namespace ocplab::cli
