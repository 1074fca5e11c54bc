// `ocplab sweep PROBLEM --grid NAME=... | --cases FILE.csv --out DIR [solve options]`: a
// parameter study (runs/sweep.h) run serially or on `--jobs N` worker processes of
// this program (runs/case_pool.h), every finished case journaled in DIR
// (runs/sweep_journal.h) so that `--resume` continues an interrupted or killed run,
// and the journal merged into DIR/results.csv and DIR/results.json in case order.  Every
// argument, every case's parameters, every mesh size and DIR are checked before the first
// solve.  SIGINT stops after the running cases, keeping them.
#pragma once

#include <ostream>

#include "ocplab/app/arguments.h"
#include "ocplab/app/command_context.h"
#include "ocplab/app/interrupt_guard.h"
#include "ocplab/core/problem_registry.h"

namespace ocplab::cli {

/// The grammar and help of `sweep` (the options of `solve`, then the sweep's own).
CommandSpec SweepCommandSpec();

/// Runs `sweep` (or, with the internal --worker, one worker of a parallel sweep); returns
/// the exit code: 0 when every case is verified, else 1 when some case did not converge,
/// else 3; 130 when interrupted.  Throws InvalidInput for bad input.
int RunSweepCommand(const ProblemRegistry& registry, const ParsedArguments& arguments,
                    std::ostream& out, std::ostream& err, const CommandContext& context);

}  // namespace ocplab::cli
