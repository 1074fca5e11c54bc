// `--jobs N`, the worker processes of the commands that run independent cases
// (runs/case_pool.h), and the MPI ranks that replace them under mpirun
// (runs/mpi_world.h): read once for `sweep`, `reproduce` and `bench` alike.
#pragma once

#include <string>

#include "ocplab/app/arguments.h"
#include "ocplab/app/command_context.h"
#include "ocplab/app/option_values.h"
#include "ocplab/runs/mpi_world.h"

namespace ocplab::cli {

/// The range of --jobs, and the text the help and the errors show.
inline const IntegerRange kJobsRange{1, 1024};

/// The number of cores of the machine (std::thread::hardware_concurrency, at least 1).
int CoreCount();

/// --jobs read in kJobsRange; `fallback` when not given, and 1 when the command line runs
/// inside another program.  Throws InvalidInput for a value out of range and, inside another
/// program, for more than 1 (the workers are copies of the `ocplab` program).
int JobsOption(const ParsedArguments& arguments, const CommandContext& context, int fallback);

/// The MPI world of a command whose ranks share its cases through the files of its --out
/// (`sweep`, `reproduce`, `bench`): under mpirun (runs::LaunchedWorldSize() > 1) throws
/// InvalidInput without --out (`has_out` false) and for an --jobs above 1 given (the ranks
/// are the workers), then joins the world; outside mpirun rank 0 of 1.
runs::MpiWorld JoinRanks(const ParsedArguments& arguments, bool has_out, int jobs);

}  // namespace ocplab::cli
