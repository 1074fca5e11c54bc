#include "ocplab/app/jobs_option.h"

#include <algorithm>
#include <string>
#include <thread>

#include "ocplab/core/error.h"

namespace ocplab::cli {

int CoreCount() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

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
