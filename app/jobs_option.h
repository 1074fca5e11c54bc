// `--jobs N`, the worker processes of the commands that run independent cases
// (benchmarks/case_pool.h): read once for `sweep`, `reproduce` and `bench` alike.
#pragma once

#include "ocplab/app/arguments.h"
#include "ocplab/app/command_context.h"
#include "ocplab/app/option_values.h"

namespace ocplab::cli {

/// The range of --jobs, and the text the help and the errors show.
inline const IntegerRange kJobsRange{1, 1024};

/// The number of cores of the machine (std::thread::hardware_concurrency, at least 1).
int CoreCount();

/// --jobs read in kJobsRange; `fallback` when not given, and 1 when the command line runs
/// inside another program.  Throws InvalidInput for a value out of range and, inside another
/// program, for more than 1 (the workers are copies of the `ocplab` program).
int JobsOption(const ParsedArguments& arguments, const CommandContext& context, int fallback);

}  // namespace ocplab::cli
