#include "ocplab/app/jobs_option.h"

#include <algorithm>
#include <string>
#include <thread>

#include "ocplab/runs/mpi_world.h"
#include "ocplab/core/error.h"

namespace ocplab::cli {

int CoreCount() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

runs::MpiWorld JoinRanks(const ParsedArguments& arguments, bool has_out, int jobs) {
  if (runs::LaunchedWorldSize() > 1) {
    if (!has_out) {
      throw InvalidInput("--out", "", "a directory every rank can write under mpirun (the "
                         "ranks share the cases through its files)");
    }
    if (jobs > 1 && arguments.Has("--jobs")) {
      throw InvalidInput("--jobs", std::to_string(jobs), "1 under mpirun (the ranks are the workers)");
    }
  }
  return runs::JoinMpiWorld();
}

int JobsOption(const ParsedArguments& arguments, const CommandContext& context, int fallback) {
  const int jobs = IntegerOption(arguments, "--jobs", context.owns_process ? fallback : 1, kJobsRange);
  if (jobs > 1 && !context.owns_process) {
    throw InvalidInput("--jobs", std::to_string(jobs),
                       "1 when the command line runs inside another program (workers are "
                       "copies of the `ocplab` program)");
  }
  return jobs;
}

}  // namespace ocplab::cli
