// `ocplab solve PROBLEM [options]`: one problem transcribed, solved, verified and judged.
// Every option is read and checked, the problem built from its parameters, the NLP's size
// estimated and the --out directory prepared before the solve starts; --max-seconds bounds
// the whole command (app/time_limit.h).
#pragma once

#include <ostream>

#include "ocplab/app/arguments.h"
#include "ocplab/app/command_context.h"
#include "ocplab/core/problem_registry.h"
#include "ocplab/solve/solve_options.h"

namespace ocplab::cli {

/// The grammar and help of `solve` over the problems of `registry`.
CommandSpec SolveCommandSpec();

/// The solve options that `solve`'s arguments give for a problem of `phases` phases
/// (transcription and mesh, app/mesh_options.h; solver and its options, refinement, verdict),
/// read in the command's order; throws InvalidInput naming the first option that cannot be
/// used.
SolveOptions ReadSolveOptions(const ParsedArguments& arguments, int phases = 1);

/// Runs `solve`; returns the exit code (app/exit_codes.h); throws InvalidInput for bad input.
int RunSolveCommand(const ProblemRegistry& registry, const ParsedArguments& arguments,
                    std::ostream& out, std::ostream& err, const CommandContext& context);

}  // namespace ocplab::cli
