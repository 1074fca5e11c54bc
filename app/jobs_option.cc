#include "ocplab/app/jobs_option.h"

#include <algorithm>
#include <string>
#include <thread>

#include "ocplab/benchmarks/mpi_world.h"
#include "ocplab/core/error.h"

namespace ocplab::cli {

int CoreCount() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

void RefuseMpiRanks(const std::string& command) {
  const int ranks = bench::LaunchedWorldSize();
  if (ranks > 1) {
    throw InvalidInput("mpirun", "-n " + std::to_string(ranks),
                       "one process for `" + command + "` (its cases run on local workers: "
                       "--jobs N); under mpirun only `sweep` and `reproduce` share their cases over the ranks");
  }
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
