// `ocplab sweep --jobs N` and `mpirun -n 2 ocplab sweep` as a user runs them (the program as
// a child process, its workers copies of it): merged results independent of the number of
// workers and ranks, a killed worker losing only its case (retried), a killed sweep resumed
// with every case exactly once, and SIGINT keeping the finished cases.
#include <signal.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "ocplab/app/exit_codes.h"
#include "ocplab/app/sweep_command.h"
#include "tests/support/background_child.h"
#include "tests/support/child_process.h"
#include "tests/support/mpirun.h"
#include "tests/support/scratch_directory.h"
#include "tests/support/sweep_files.h"
#include "tests/support/without_timing.h"

namespace ocplab::test {
namespace {

namespace fs = std::filesystem;

/// 16 cases of about 20 ms each.
std::vector<std::string> LqSweep(const fs::path& out, const std::string& jobs) {
  return {"sweep",   "lq-scalar", "--grid", "x0=-4:3.5:0.5", "--nodes", "60",
          "--out",   out.string(), "--jobs", jobs,           "--quiet"};
}

/// Waits until the journal of `directory` holds `lines` lines (or 20 s pass).
void WaitForJournal(const fs::path& directory, int lines) {
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < std::chrono::seconds(20)) {
    int count = 0;
    if (fs::exists(directory)) {
      for (const auto& [index, n] : JournalCounts(directory)) count += n;
    }
    if (count >= lines) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

/// The results hold every case once, in order, verified.
void RequireEveryRow(const fs::path& directory, int cases) {
  const nlohmann::json rows = ReadJson(directory / "results.json")["rows"];
  REQUIRE(static_cast<int>(rows.size()) == cases);
  for (int i = 0; i < cases; ++i) {
    CHECK(rows[i]["index"] == i);
    CHECK(rows[i]["verdict"]["verified"] == true);
  }
}

/// The results hold every case once, and the journal has one line for each.
void RequireEveryCaseOnce(const fs::path& directory, int cases) {
  RequireEveryRow(directory, cases);
  std::map<int, int> once;
  for (int i = 0; i < cases; ++i) once[i] = 1;
  CHECK(JournalCounts(directory) == once);
}

/// `--resume` with `jobs` workers completes the 16 cases, each exactly once.
void ResumeToTheEnd(const fs::path& out, const std::string& jobs) {
  std::vector<std::string> resume = LqSweep(out, jobs);
  resume.push_back("--resume");
  const ChildResult resumed = RunChild(ProgramPath(), resume);
  INFO(resumed.err);
  REQUIRE(resumed.exit_code == kExitSuccess);
  RequireEveryCaseOnce(out, 16);
}

TEST_CASE("sweep process: --jobs 1 and --jobs 2 write the same results but for timings") {
  const fs::path scratch = ScratchDirectory("sweep_process_jobs");
  const ChildResult serial = RunChild(ProgramPath(), LqSweep(scratch / "serial", "1"));
  INFO(serial.err);
  REQUIRE(serial.exit_code == kExitSuccess);
  const ChildResult parallel = RunChild(ProgramPath(), LqSweep(scratch / "parallel", "2"));
  INFO(parallel.err);
  REQUIRE(parallel.exit_code == kExitSuccess);
  const nlohmann::json a = ReadJson(scratch / "serial" / "results.json");
  const nlohmann::json b = ReadJson(scratch / "parallel" / "results.json");
  REQUIRE(a["rows"].size() == 16);
  CHECK(WithoutTiming(a) == WithoutTiming(b));
  CHECK(a != b);  // the timings are there and differ
  // The CSV too, once the timing columns are dropped.
  const auto csv_without_timing = [](const fs::path& path) {
    std::ifstream in(path);
    std::vector<std::vector<std::string>> table;
    std::string line;
    std::vector<bool> timing;
    while (std::getline(in, line)) {
      std::vector<std::string> cells;
      std::string cell;
      bool quoted = false;
      for (char c : line) {
        if (c == '"') quoted = !quoted;
        if (c == ',' && !quoted) {
          cells.push_back(cell);
          cell.clear();
        } else {
          cell += c;
        }
      }
      cells.push_back(cell);
      if (timing.empty()) {
        for (const std::string& name : cells) timing.push_back(name.rfind("time_s.", 0) == 0);
      }
      std::vector<std::string> kept;
      for (size_t i = 0; i < cells.size(); ++i) {
        if (!timing[i]) kept.push_back(cells[i]);
      }
      table.push_back(kept);
    }
    return table;
  };
  CHECK(csv_without_timing(scratch / "serial" / "results.csv") ==
        csv_without_timing(scratch / "parallel" / "results.csv"));
}

TEST_CASE("sweep process: mpirun -n 2 writes the same results as --jobs 1 but for timings") {
  if (SkippedWithoutMpirun()) return;
  const fs::path scratch = ScratchDirectory("sweep_process_mpi");
  const ChildResult serial = RunChild(ProgramPath(), LqSweep(scratch / "serial", "1"));
  REQUIRE(serial.exit_code == kExitSuccess);
  std::vector<std::string> sweep = LqSweep(scratch / "mpi", "1");
  sweep.erase(sweep.end() - 3, sweep.end() - 1);  // no --jobs: one process per rank
  const ChildResult mpi = RunUnderMpirun(2, sweep);
  INFO(mpi.err);
  REQUIRE(mpi.exit_code == kExitSuccess);
  CHECK(fs::exists(scratch / "mpi" / "journal-rank0.jsonl"));
  CHECK(fs::exists(scratch / "mpi" / "journal-rank1.jsonl"));
  CHECK(WithoutTiming(ReadJson(scratch / "serial" / "results.json")) ==
        WithoutTiming(ReadJson(scratch / "mpi" / "results.json")));
}

/// The ID of the worker process `pid` (its `--worker ID`, the name of its journal shard),
/// once it has started the program (or 20 s pass: "").
std::string WorkerId(pid_t pid) {
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < std::chrono::seconds(20)) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/cmdline");
    std::vector<std::string> words;
    std::string word;
    while (std::getline(in, word, '\0')) words.push_back(word);
    for (size_t i = 0; i + 1 < words.size(); ++i) {
      if (words[i] == "--worker") return words[i + 1];
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return "";
}

TEST_CASE("sweep process: a killed worker loses only its case, which runs again") {
  const fs::path out = ScratchDirectory("sweep_process_kill_worker") / "out";
  const pid_t sweep = StartProgram(LqSweep(out, "2"));
  WaitForJournal(out, 2);
  const std::vector<pid_t> workers = ChildrenOf(sweep);
  REQUIRE(!workers.empty());
  const std::string killed = WorkerId(workers.front());
  REQUIRE(!killed.empty());
  kill(workers.front(), SIGKILL);
  CHECK(WaitForExit(sweep) == kExitSuccess);
  RequireEveryRow(out, 16);
  // Every case is journaled once, but one: a worker journals its case (JournalWriter::Append)
  // before it answers the sweep on its pipe (runs/case_pool.h), and one killed between
  // the two leaves the line of a case that the sweep, never answered, runs again on a fresh
  // worker.  That case is the killed worker's last line, journaled twice, and the merge keeps
  // one row of it (ReadJournal, checked above); any other case journaled twice, or none, is
  // a bug.
  const std::vector<int> shard = ShardIndices(out / ("journal-" + killed + ".jsonl"));
  CHECK(std::set<int>(shard.begin(), shard.end()).size() == shard.size());
  const int last = shard.empty() ? -1 : shard.back();
  const std::map<int, int> counts = JournalCounts(out);
  for (int i = 0; i < 16; ++i) {
    INFO("case " << i << ", the killed worker's last " << last);
    const int lines = counts.count(i) ? counts.at(i) : 0;
    if (i == last) {
      CHECK((lines == 1 || lines == 2));
    } else {
      CHECK(lines == 1);
    }
  }
}

TEST_CASE("sweep process: a killed sweep resumed runs every case exactly once") {
  const fs::path out = ScratchDirectory("sweep_process_kill_sweep") / "out";
  const pid_t sweep = StartProgram(LqSweep(out, "2"));
  WaitForJournal(out, 4);
  kill(sweep, SIGKILL);  // the workers die with it
  WaitForExit(sweep);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const nlohmann::json before = JournalCounts(out).size();
  CHECK(before.get<size_t>() < 16);
  ResumeToTheEnd(out, "2");
}

TEST_CASE("sweep process: SIGINT stops after the running cases and keeps them") {
  const fs::path out = ScratchDirectory("sweep_process_interrupt") / "out";
  const pid_t sweep = StartProgram(LqSweep(out, "2"));
  WaitForJournal(out, 2);
  kill(sweep, SIGINT);
  CHECK(WaitForExit(sweep) == cli::kExitInterrupted);
  const size_t kept = ReadJson(out / "results.json")["rows"].size();
  CHECK(kept >= 2);
  CHECK(kept < 16);
  ResumeToTheEnd(out, "1");
}

}  // namespace
}  // namespace ocplab::test
