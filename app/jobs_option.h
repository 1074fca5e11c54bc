// `--jobs N`, the worker processes of the commands that run independent cases
// (benchmarks/case_pool.h): read once for `sweep`, `reproduce` and `bench` alike.
#pragma once

#include <string>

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

/// Throws InvalidInput (field "mpirun") when the program was started as several MPI ranks:
/// `command` runs its cases on local worker processes (--jobs) only, and every rank would
/// run all of it into the same output.  Under mpirun `sweep` and `reproduce` share their
/// cases out.
void RefuseMpiRanks(const std::string& command);

}  // namespace ocplab::cli
