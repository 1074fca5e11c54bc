// `ocplab sweep` in-process (serial): rows of the scalar LQ problem against its analytic
// optimum J = x0^2 tanh(1) / 2 (problems/validation: x' = u, J = 1/2 int_0^1 x^2 + u^2 dt),
// the cases
// file, the journal and --resume, and bad input refused before any work.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "ocplab/app/exit_codes.h"
#include "tests/support/cli_run.h"
#include "tests/support/scratch_directory.h"
#include "tests/support/skip.h"
#include "tests/support/sweep_files.h"

namespace ocplab::test {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kLqSweep = {"sweep", "lq-scalar", "--grid", "x0=1:3:1",
                                           "--nodes",  "10",        "--quiet"};

double LqOptimum(double x0) { return x0 * x0 * std::tanh(1.0) / 2.0; }

std::vector<std::string> With(std::vector<std::string> words, const std::vector<std::string>& more) {
  words.insert(words.end(), more.begin(), more.end());
  return words;
}

TEST_CASE("sweep: a grid's rows are the solves in case order, J = x0^2 tanh(1) / 2") {
  const fs::path dir = ScratchDirectory("sweep_grid");
  const CliRun run = Cli(With(kLqSweep, {"--out", dir.string(), "--json", "--plot"}));
  INFO(run.err);
  REQUIRE(run.code == kExitSuccess);
  const nlohmann::json results = nlohmann::json::parse(run.out);
  CHECK(results == ReadJson(dir / "results.json"));
  REQUIRE(results["rows"].size() == 3);

  for (int i = 0; i < 3; ++i) {
    const nlohmann::json& row = results["rows"][i];
    CHECK(row["index"] == i);
    CHECK(row["case"]["x0"] == std::to_string(i + 1));
    CHECK(row["verdict"]["verified"] == true);
    CHECK(row["objective"].get<double>() == Approx(LqOptimum(i + 1.0)).epsilon(1e-6));
  }
  std::ifstream csv(dir / "results.csv");
  std::string header, line;
  std::getline(csv, header);
  CHECK(header.rfind("index,x0,status,", 0) == 0);
  int lines = 0;
  while (std::getline(csv, line)) CHECK(line.rfind(std::to_string(lines++) + ",", 0) == 0);
  CHECK(lines == 3);
  CHECK(JournalCounts(dir) == std::map<int, int>{{0, 1}, {1, 1}, {2, 1}});
}

TEST_CASE("sweep: --plot draws the objective against the first parameter") {
  if (!fs::exists("/usr/bin/gnuplot")) {
    SkipCase("gnuplot-nox", "/usr/bin/gnuplot is missing");
    return;
  }
  const fs::path dir = ScratchDirectory("sweep_plot");
  const CliRun run = Cli(With(kLqSweep, {"--out", dir.string(), "--plot"}));
  INFO(run.err);
  REQUIRE(run.code == kExitSuccess);
  CHECK(fs::exists(dir / "objective.png"));
}

TEST_CASE("sweep: a cases file gives one row per line, in the file's order") {
  const fs::path dir = ScratchDirectory("sweep_cases");
  std::ofstream(dir / "cases.csv") << "x0\n-4\n0.5\n";
  const CliRun run = Cli({"sweep", "lq-scalar", "--cases", (dir / "cases.csv").string(),
                          "--nodes", "10", "--out", (dir / "out").string(), "--quiet", "--json"});
  INFO(run.err);
  REQUIRE(run.code == kExitSuccess);
  const nlohmann::json rows = nlohmann::json::parse(run.out)["rows"];
  REQUIRE(rows.size() == 2);
  CHECK(rows[0]["objective"].get<double>() == Approx(LqOptimum(-4.0)).epsilon(1e-6));
  CHECK(rows[1]["objective"].get<double>() == Approx(LqOptimum(0.5)).epsilon(1e-6));
}

TEST_CASE("sweep: --resume runs only the cases the journal lacks, a torn line among them") {
  const fs::path dir = ScratchDirectory("sweep_resume");
  REQUIRE(Cli(With(kLqSweep, {"--out", dir.string()})).code == kExitSuccess);
  // Keep the first case's line and half of the second's, as a kill during a write would.
  std::ifstream in(dir / "journal-0.jsonl");
  std::string first, second;
  std::getline(in, first);
  std::getline(in, second);
  in.close();
  std::ofstream(dir / "journal-0.jsonl") << first << "\n" << second.substr(0, second.size() / 2);
  fs::remove(dir / "results.json");
  // Without --resume the journal is not overwritten.
  RequireOneLineError(Cli(With(kLqSweep, {"--out", dir.string()})), {"--out", "--resume"});
  const CliRun resumed = Cli(With(kLqSweep, {"--out", dir.string(), "--resume"}));
  INFO(resumed.err);
  REQUIRE(resumed.code == kExitSuccess);
  CHECK(JournalCounts(dir) == std::map<int, int>{{0, 1}, {1, 1}, {2, 1}});
  const nlohmann::json rows = ReadJson(dir / "results.json")["rows"];
  REQUIRE(rows.size() == 3);
  for (int i = 0; i < 3; ++i) CHECK(rows[i]["index"] == i);
  // Another sweep cannot resume this one.
  RequireOneLineError(Cli({"sweep", "lq-scalar", "--grid", "x0=1,2", "--nodes", "10",
                           "--out", dir.string(), "--resume"}),
                      {"--resume", "sweep.json"});
}

TEST_CASE("sweep: bad input is refused with one line and exit 2 before any work") {
  const fs::path dir = ScratchDirectory("sweep_bad");
  const std::string out = (dir / "out").string();
  const auto sweep = [&](const std::vector<std::string>& words) {
    return Cli(With({"sweep", "bryson-denham", "--nodes", "20", "--out", out}, words));
  };
  RequireOneLineError(sweep({"--grid", "l="}), {"--grid l", "one or more values"});
  RequireOneLineError(sweep({"--grid", "l=0.1,,0.2"}), {"--grid l", "none empty"});
  RequireOneLineError(sweep({"--grid", "nope=1,2"}), {"nope"});
  RequireOneLineError(sweep({"--grid", "l=0.1:0.2:0"}), {"--grid l", "0.1:0.2:0", "not zero"});
  RequireOneLineError(sweep({"--grid", "l=0.2:0.1:0.05"}), {"--grid l", "towards STOP"});
  RequireOneLineError(sweep({"--grid", "l=2"}), {"--set l", "'2'", "[0.01, 1]"});
  RequireOneLineError(sweep({}), {"--grid", "neither"});
  RequireOneLineError(sweep({"--grid", "l=0.1", "--jobs", "0"}), {"--jobs", "'0'"});
  std::ofstream(dir / "ragged.csv") << "l\n0.1\n0.2,0.3\n";
  RequireOneLineError(sweep({"--cases", (dir / "ragged.csv").string()}),
                      {"--cases", "line 3", "1 values"});
  std::ofstream(dir / "empty.csv") << "l\n";
  RequireOneLineError(sweep({"--cases", (dir / "empty.csv").string()}), {"--cases", "one or more"});
  RequireOneLineError(sweep({"--cases", (dir / "missing.csv").string()}), {"--cases", "readable"});
  RequireOneLineError(
      Cli({"sweep", "bryson-denham", "--grid", "l=0.1", "--out", "/dev/full/sweep"}),
      {"--out", "/dev/full/sweep"});
  RequireOneLineError(Cli({"sweep", "bryson-denham", "--grid", "l=0.1"}), {"--out", "required"});
  // Workers are copies of the program, which a program embedding the command line is not.
  RequireOneLineError(sweep({"--grid", "l=0.1", "--jobs", "2"}), {"--jobs", "another program"});
  CHECK(!fs::exists(out));  // nothing was started
}

}  // namespace
}  // namespace ocplab::test
