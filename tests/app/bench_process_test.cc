// `ocplab bench --jobs N` as a user runs it (the program as a child process, its workers
// copies of it): the cells' results are those of `--jobs 1` but for timings, and the report
// says that timings taken at once mislead.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ocplab/app/exit_codes.h"
#include "tests/support/child_process.h"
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
