// The `ocplab` program run as MPI ranks by Debian's Open MPI, as a user runs it on one
// machine: `mpirun --allow-run-as-root --oversubscribe -n N ocplab ...` (root in the CI
// containers; more ranks than cores allowed).
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "ocplab/runs/mpi_world.h"
#include "tests/support/child_process.h"
#include "tests/support/skip.h"

namespace ocplab::test {

/// Whether this build has MPI and /usr/bin/mpirun exists.
inline bool MpirunAvailable() {
  return runs::MpiBuilt() && std::filesystem::exists("/usr/bin/mpirun");
}

/// True, with the running case reported skipped (tests/support/skip.h), when MPI is not
/// available; the case returns at once: `if (SkippedWithoutMpirun()) return;`.
inline bool SkippedWithoutMpirun() {
  if (MpirunAvailable()) return false;
  SkipCase("libopenmpi-dev openmpi-bin",
           runs::MpiBuilt() ? "/usr/bin/mpirun is missing"
                             : "this build has no MPI (CMake found none when it configured it)");
  return true;
}

/// Runs `ranks` copies of the program with `arguments` under mpirun.
inline ChildResult RunUnderMpirun(int ranks, const std::vector<std::string>& arguments) {
  std::vector<std::string> words = {"--allow-run-as-root", "--oversubscribe", "-n",
                                    std::to_string(ranks), ProgramPath()};
  words.insert(words.end(), arguments.begin(), arguments.end());
  ChildLimits limits;
  limits.memory_bytes = 0.0;  // mpirun's daemon reserves address space freely
#if defined(__SANITIZE_ADDRESS__)
  // Open MPI's initialisation leaves allocations of its own (ompi_op_base_op_select, opal_argv,
  // its plugins) unfreed at exit, which LeakSanitizer would turn into a failing exit code; the
  // ranks keep every other check of AddressSanitizer.
  const char* previous = std::getenv("ASAN_OPTIONS");
  const std::string kept = previous ? previous : "";
  setenv("ASAN_OPTIONS", (kept.empty() ? "" : kept + ":").append("detect_leaks=0").c_str(), 1);
#endif
  const ChildResult run = RunChild("/usr/bin/mpirun", words, limits);
#if defined(__SANITIZE_ADDRESS__)
  if (previous) {
    setenv("ASAN_OPTIONS", kept.c_str(), 1);
  } else {
    unsetenv("ASAN_OPTIONS");
  }
#endif
  return run;
}

}  // namespace ocplab::test
