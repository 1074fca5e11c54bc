// The LEO reproduction's solves in worker processes (papers/leo_case_pool.h), the workers
// being the `ocplab` program as `ocplab reproduce leo-altitude --jobs N` starts them: the
// tables, the JSON and every file written are those of the serial run but for timings; a
// worker lost twice leaves its solve `worker_lost` and unverified; a bad --jobs is refused
// before any work.
#include <signal.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "ocplab/app/exit_codes.h"
#include "ocplab/benchmarks/paper_reproduction.h"
#include "ocplab/papers/leo_case_pool.h"
#include "ocplab/papers/leo_reproduction.h"
#include "tests/support/child_process.h"
#include "tests/support/scratch_directory.h"
#include "tests/support/without_timing.h"

namespace ocplab::test {
namespace {

namespace fs = std::filesystem;
using papers::LeoCase;
using papers::LeoReproductionOptions;

/// The workers `reproduce leo-altitude --jobs N` starts (app/reproduce_command.cc).
bench::WorkerProcesses ProgramWorkers(int jobs) {
  bench::WorkerProcesses workers;
  workers.jobs = jobs;
  workers.program = ProgramPath();
  workers.arguments = [](const std::string& run_directory) {
    return std::vector<std::string>{"reproduce", "leo-altitude", "--run", run_directory,
                                    "--quiet"};
  };
  return workers;
}

/// A short run: the 1.03-day cycle of Table 4 and Fig. 5 (with its orbit-averaged solve) and
/// the 400 km solar-max T = Drag baseline of Table 7; no cross-check.
LeoReproductionOptions ShortRun() {
  LeoReproductionOptions options;
  options.figure_cases = true;
  options.only_cases = std::vector<LeoCase>{{450.0, "max", 1.03, "cycle"},
                                            {400.0, "max", 10.23, "t-equals-drag"}};
  options.cross_check_methods.clear();
  return options;
}

/// Every file `reproduce --out` writes for the reproduction, by name, as text; the time
/// column of leo_cases.csv left out.
std::map<std::string, std::string> WrittenFiles(const papers::LeoReproduction& reproduction,
                                                const fs::path& directory) {
  papers::WriteLeoReproduction(reproduction, directory.string());
  bench::WriteRowTables(papers::ToPaperReproduction(reproduction), directory.string(), "tables");
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::directory_iterator(directory)) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream text;
    if (entry.path().filename() != "leo_cases.csv") {
      text << in.rdbuf();
    } else {
      std::string line;
      while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::stringstream row(line);
        std::string cell;
        while (std::getline(row, cell, ',')) cells.push_back(cell);
        REQUIRE(cells.size() > 10);
        CHECK((cells[10] == "time_s" || std::stod(cells[10]) > 0.0));
        cells.erase(cells.begin() + 10);
        for (const std::string& kept : cells) text << kept << ",";
        text << "\n";
      }
    }
    files[entry.path().filename().string()] = text.str();
  }
  return files;
}

/// The printed tables with the reproduction's time left out.
std::string Printed(bench::PaperReproduction paper) {
  paper.seconds = 0.0;
  std::ostringstream out;
  bench::PrintReproduction(paper, out);
  return out.str();
}

const std::set<std::string> kTimingKeys = {"seconds", "time_s", "solver_time_s",
                                           "evaluation_time_s"};

TEST_CASE("reproduce process: leo-altitude's solves in 2 workers are the serial ones but for "
          "timings") {
  const fs::path scratch = ScratchDirectory("reproduce_process_jobs");
  const papers::LeoReproduction serial = papers::ReproduceLeoAltitude(ShortRun());
  LeoReproductionOptions parallel_options = ShortRun();
  parallel_options.runner = papers::LeoWorkerRunner(ProgramWorkers(2));
  std::ostringstream progress;
  const papers::LeoReproduction parallel =
      papers::ReproduceLeoAltitude(parallel_options, &progress);
  REQUIRE(serial.cases.size() == 2);
  REQUIRE(serial.averaged.size() == 1);
  REQUIRE(parallel.cases.size() == 2);
  REQUIRE(parallel.averaged.size() == 1);
  for (const auto* result : {&parallel.cases[0], &parallel.cases[1], &parallel.averaged[0]}) {
    INFO(result->problem << " " << result->leo_case.strategy << ": " << result->verification.verdict);
    CHECK(result->status == "converged");
    CHECK(result->verification.verified);
  }
  // One progress line per finished solve, counted.
  CHECK(progress.str().find("done 3/3 ") != std::string::npos);

  const bench::PaperReproduction a = papers::ToPaperReproduction(serial);
  const bench::PaperReproduction b = papers::ToPaperReproduction(parallel);
  // Table 4's 1.03-day row, 5 quantities; Table 7's baseline, 2.
  CHECK(a.rows.size() == 7);
  CHECK(WithoutTiming(bench::ToJson(a), kTimingKeys) == WithoutTiming(bench::ToJson(b), kTimingKeys));
  CHECK(Printed(a) == Printed(b));
  CHECK(bench::UnverifiedRows(b) == 0);
  const auto serial_files = WrittenFiles(serial, scratch / "serial");
  const auto parallel_files = WrittenFiles(parallel, scratch / "parallel");
  CHECK(serial_files.count("fig5.csv") == 1);  // the trajectory, sampled from the workers' pieces
  CHECK(serial_files.count("tables.csv") == 1);
  CHECK(serial_files == parallel_files);
  fs::remove_all(scratch);
}

TEST_CASE("reproduce process: a solve whose worker is lost twice is worker_lost and unverified") {
  // The program ignores SIGPIPE (app/cli.cc); so must a parent whose workers may die before
  // they read their case.
  const auto previous = std::signal(SIGPIPE, SIG_IGN);
  LeoReproductionOptions options;
  options.only_cases = std::vector<LeoCase>{{400.0, "max", 10.23, "t-equals-drag"}};
  options.cross_check_methods.clear();
  bench::WorkerProcesses workers = ProgramWorkers(2);
  // Workers of a run directory that does not exist end before solving anything.
  workers.arguments = [](const std::string&) {
    return std::vector<std::string>{"reproduce", "leo-altitude", "--run",
                                    "/nonexistent/ocplab-run", "--quiet"};
  };
  options.runner = papers::LeoWorkerRunner(workers);
  const papers::LeoReproduction reproduction = papers::ReproduceLeoAltitude(options);
  std::signal(SIGPIPE, previous);
  REQUIRE(reproduction.cases.size() == 1);
  const papers::LeoCaseResult& lost = reproduction.cases.front();
  CHECK(lost.status == "worker_lost");
  CHECK_FALSE(lost.verification.verified);
  CHECK(lost.verification.verdict.find("twice") != std::string::npos);
  CHECK(std::isnan(lost.Value("fuel_3y_kg")));
  const bench::PaperReproduction paper = papers::ToPaperReproduction(reproduction);
  REQUIRE(paper.rows.size() == 2);
  CHECK(bench::UnverifiedRows(paper) == 2);
}

TEST_CASE("reproduce process: --jobs 0, -1, x and the internal options alone are refused before any work") {
  for (const std::string jobs : {"0", "-1", "x", ""}) {
    const ChildResult run =
        RunChild(ProgramPath(), {"reproduce", "all", "--jobs", jobs, "--quiet"});
    INFO(jobs << ": " << run.err);
    CHECK(run.exit_code == kExitBadInput);
    CHECK(run.out.empty());
    CHECK(run.err.rfind("error: --jobs: invalid value '" + jobs + "'", 0) == 0);
    CHECK(run.err.find('\n') == run.err.size() - 1);
    CHECK(run.seconds < 5.0 * kChildTimeScale);
  }
  // The internal options: a worker needs its run directory, a run directory its worker.
  const ChildResult no_run =
      RunChild(ProgramPath(), {"reproduce", "leo-altitude", "--worker", "1", "--quiet"});
  CHECK(no_run.exit_code == kExitBadInput);
  CHECK(no_run.err.rfind("error: --run: invalid value ''", 0) == 0);
  const ChildResult no_worker =
      RunChild(ProgramPath(), {"reproduce", "leo-altitude", "--run", "/tmp", "--quiet"});
  CHECK(no_worker.exit_code == kExitBadInput);
  CHECK(no_worker.err.rfind("error: --run: invalid value '/tmp' (allowed: only with --worker", 0) == 0);
  const ChildResult no_serve = RunChild(
      ProgramPath(), {"reproduce", "formation-keeping", "--run", "/tmp", "--worker", "1"});
  CHECK(no_serve.exit_code == kExitBadInput);
  CHECK(no_serve.err.find("a paper whose solves run in worker processes") != std::string::npos);
}

TEST_CASE("reproduce process: reproduce and bench started as several MPI ranks are refused") {
  // As mpirun announces its ranks to each (Open MPI); every rank would run the whole command
  // into the same output.  The child inherits the variable.
  setenv("OMPI_COMM_WORLD_SIZE", "2", 1);
  const ChildResult reproduce = RunChild(ProgramPath(), {"reproduce", "leo-altitude", "--quiet"});
  const ChildResult bench = RunChild(ProgramPath(), {"bench", "lq-scalar", "--quiet"});
  unsetenv("OMPI_COMM_WORLD_SIZE");
  for (const ChildResult& run : {reproduce, bench}) {
    INFO(run.err);
    CHECK(run.exit_code == kExitBadInput);
    CHECK(run.out.empty());
    CHECK(run.err.rfind("error: mpirun: invalid value '-n 2' (allowed: one process for `", 0) == 0);
    CHECK(run.err.find('\n') == run.err.size() - 1);
    CHECK(run.seconds < 5.0 * kChildTimeScale);
  }
}

}  // namespace
}  // namespace ocplab::test
