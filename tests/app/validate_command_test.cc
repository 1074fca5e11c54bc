// `ocplab validate` as the README quotes it: its table of the validation problems
// (README.md, "Validation problems") is what the command measures.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/cli_run.h"
#include "tests/support/readme.h"

namespace ocplab::test {
namespace {

TEST_CASE("README: the validation table is what `ocplab validate` measures") {
  // The table's problems: every reference problem but the launch and formation-impulse (the
  // README says why).
  const CliRun run = Cli({"validate", "--json", "--quiet", "--problems",
                          "bryson-denham,brachistochrone,lq-scalar,orbit-raising,goddard,"
                          "bryson-denham-3-phase,two-impulse-transfer"});
  const nlohmann::json rows = nlohmann::json::parse(run.out).at("validation");
  REQUIRE(rows.size() == 7);
  for (const auto& row : rows) {
    const std::string name = row["problem"];
    INFO(name);
    const std::string line = "\\| " + name + " \\| ([-0-9.]+) \\|";
    CheckPrinted(row["objective"].get<double>(), Quoted(line));
    CheckPrinted(
        row["verification"]["max_relative_state_error"].get<double>(),
        Quoted("\\| " + name + " \\| [-0-9.]+ \\| [-0-9.]+ \\| [-0-9.e]+ \\| ([0-9.e-]+) \\|"));
    const std::string verdict =
        Quoted("\\| " + name + " \\| [-0-9.]+ \\| [-0-9.]+ \\| [-0-9.e]+ \\| [0-9.e-]+ \\| (\\w+)");
    CHECK(verdict == (row["verdict"]["verified"].get<bool>() ? "verified" : "unverified"));
  }
}

}  // namespace
}  // namespace ocplab::test
