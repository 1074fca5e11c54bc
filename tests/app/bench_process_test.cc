// `ocplab bench --jobs N` and `mpirun -n 2 ocplab bench` as a user runs them (the program as
// a child process, its workers copies of it): the cells' results are those of `--jobs 1` but
// for timings, and the report says that timings taken at once mislead; a worker killed
// mid-run loses nothing (its cell runs again).
#include <signal.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "ocplab/app/exit_codes.h"
#include "tests/support/background_child.h"
#include "tests/support/child_process.h"
#include "tests/support/mpirun.h"
#include "tests/support/scratch_directory.h"
#include "tests/support/sweep_files.h"
#include "tests/support/without_timing.h"

namespace ocplab::test {
namespace {

namespace fs = std::filesystem;

/// 8 cells of a few milliseconds each, one timed run.
std::vector<std::string> SmallMatrix(const fs::path& out, const std::string& jobs) {
  return {"bench",   "--problems", "lq-scalar,bryson-denham", "--transcriptions",
          "trapezoidal,hermite-simpson", "--nodes", "10,20", "--repeat", "1",
          "--out",   out.string(),  "--jobs", jobs};
}

TEST_CASE("bench process: --jobs 2 gives the cells of --jobs 1 but for timings, and says they mislead") {
  const fs::path scratch = ScratchDirectory("bench_process_jobs");
  const ChildResult serial = RunChild(ProgramPath(), SmallMatrix(scratch / "serial", "1"));
  const ChildResult parallel = RunChild(ProgramPath(), SmallMatrix(scratch / "parallel", "2"));
  INFO(serial.err << parallel.err);
  REQUIRE(serial.exit_code == kExitSuccess);
  REQUIRE(parallel.exit_code == kExitSuccess);
  const nlohmann::json a = ReadJson(scratch / "serial" / "results.json");
  const nlohmann::json b = ReadJson(scratch / "parallel" / "results.json");
  REQUIRE(a["rows"].size() == 8);
  const std::set<std::string> timing = {"time_s", "median_time_s", "total_s"};
  CHECK(WithoutTiming(a, timing) == WithoutTiming(b, timing));
  for (const auto& row : b["rows"]) CHECK(row["status"] == "converged");  // solved in the workers
  const std::string note = "worker processes at once: their timings include the contention";
  CHECK(serial.out.find(note) == std::string::npos);
  CHECK(parallel.out.find("The cells ran on 2 " + note) != std::string::npos);
  CHECK(parallel.err.find("8 cells on 2 worker processes at once") != std::string::npos);
  CHECK(parallel.err.find("bench [8/8] ") != std::string::npos);
  std::ifstream report(scratch / "parallel" / "report.md");
  std::stringstream text;
  text << report.rdbuf();
  CHECK(text.str().find(note) != std::string::npos);
  fs::remove_all(scratch);
}

const std::set<std::string> kTiming = {"time_s", "median_time_s", "total_s"};

TEST_CASE("bench process: mpirun -n 2 gives the cells of --jobs 1 but for timings, and says "
          "they mislead") {
  if (SkippedWithoutMpirun()) return;
  const fs::path scratch = ScratchDirectory("bench_process_mpi");
  const ChildResult serial = RunChild(ProgramPath(), SmallMatrix(scratch / "serial", "1"));
  std::vector<std::string> words = SmallMatrix(scratch / "mpi", "1");
  words.erase(words.end() - 2, words.end());  // no --jobs: one process per rank
  const ChildResult mpi = RunUnderMpirun(2, words);
  INFO(serial.err << mpi.err);
  REQUIRE(serial.exit_code == kExitSuccess);
  REQUIRE(mpi.exit_code == kExitSuccess);
  const nlohmann::json a = ReadJson(scratch / "serial" / "results.json");
  REQUIRE(a["rows"].size() == 8);
  CHECK(WithoutTiming(a, kTiming) == WithoutTiming(ReadJson(scratch / "mpi" / "results.json"), kTiming));
  CHECK(mpi.out.find("The cells ran on 2 MPI ranks at once: their timings include the "
                     "contention") != std::string::npos);
  CHECK(mpi.out.find("# ocplab bench") == mpi.out.rfind("# ocplab bench"));  // rank 0 only
  CHECK(mpi.err.find("bench [8/8] ") != std::string::npos);
  CHECK_FALSE(fs::exists(scratch / "mpi" / "cells"));  // the ranks' files, merged
  fs::remove_all(scratch);
}

TEST_CASE("bench process: a worker killed mid-run loses nothing, its cell runs again") {
  const fs::path scratch = ScratchDirectory("bench_process_kill");
  // Two timed runs of 100 and 200 nodes: cells of tens of milliseconds; the kill comes 20 ms
  // after the first worker started, while it starts up or runs its first cell.
  const auto matrix = [&](const std::string& name, const std::string& jobs) {
    std::vector<std::string> words = SmallMatrix(scratch / name, jobs);
    words[6] = "100,200";
    words[8] = "2";
    return words;
  };
  const ChildResult reference = RunChild(ProgramPath(), matrix("reference", "1"));
  REQUIRE(reference.exit_code == kExitSuccess);
  const pid_t bench = StartProgram(matrix("killed", "2"));
  std::vector<pid_t> workers;
  const auto start = std::chrono::steady_clock::now();
  while (workers.empty() && std::chrono::steady_clock::now() - start < std::chrono::seconds(20)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    workers = ChildrenOf(bench);
  }
  REQUIRE_FALSE(workers.empty());
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  CHECK(kill(workers.front(), SIGKILL) == 0);  // alive: it holds a cell (the pool hands one out at start)
  CHECK(WaitForExit(bench) == kExitSuccess);
  const nlohmann::json killed = ReadJson(scratch / "killed" / "results.json");
  REQUIRE(killed["rows"].size() == 16);  // 8 cells, 2 runs each
  for (const auto& row : killed["rows"]) CHECK(row["status"] == "converged");
  CHECK(WithoutTiming(ReadJson(scratch / "reference" / "results.json"), kTiming) ==
        WithoutTiming(killed, kTiming));
  fs::remove_all(scratch);
}

TEST_CASE("bench process: --jobs 0, -1 and x are refused before any work") {
  for (const std::string jobs : {"0", "-1", "x"}) {
    const ChildResult run = RunChild(ProgramPath(), {"bench", "lq-scalar", "--jobs", jobs});
    INFO(jobs << ": " << run.err);
    CHECK(run.exit_code == kExitBadInput);
    CHECK(run.out.empty());
    CHECK(run.err.rfind("error: --jobs: invalid value '" + jobs + "'", 0) == 0);
  }
}

}  // namespace
}  // namespace ocplab::test
