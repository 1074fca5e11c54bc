// Tests of the common reproduction form (app/reproduce/paper_reproduction.h): the JSON row
// fields, NaN as null, the relative difference, the summary counts and the CSV/Markdown
// tables with the case keys as columns.
#include "ocplab/benchmarks/paper_reproduction.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

namespace ocplab::bench {
namespace {

PaperReproduction TwoRows() {
  PaperReproduction r;
  r.paper = "example";
  r.citation = "A. Author (2000), Table 1";
  r.rows.push_back({"1", {{"altitude_km", 450.0}, {"solar", "max"}}, "fuel_kg", 10.0, 10.2,
                    RelativeDifference(10.2, 10.0), 1e-8, ""});
  r.rows.push_back({"2", {{"alpha", 0.5}}, "dm_g", 4.0, 5.0, RelativeDifference(5.0, 4.0),
                    std::numeric_limits<double>::quiet_NaN(), "the paper rounds \"alpha\""});
  r.details = {{"cases", nlohmann::json::array({1, 2})}};
  r.seconds = 1.5;
  return r;
}

std::string Read(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST_CASE("reproduction: relative difference, and the absolute one for a zero paper value") {
  CHECK(RelativeDifference(10.2, 10.0) == Approx(0.02).epsilon(1e-12));
  CHECK(RelativeDifference(-3.0, -4.0) == Approx(-0.25).epsilon(1e-12));
  CHECK(RelativeDifference(0.1, 0.0) == 0.1);
}

TEST_CASE("reproduction: JSON rows carry the documented fields, NaN as null, details merged") {
  const nlohmann::json json = ToJson(TwoRows());
  CHECK(json.at("paper") == "example");
  REQUIRE(json.at("rows").size() == 2);
  const auto& first = json.at("rows").at(0);
  for (const char* field : {"table", "case", "quantity", "paper", "ours", "rel_diff",
                            "verification_error", "note"}) {
    CHECK(first.contains(field));
  }
  CHECK(first.at("case").at("solar") == "max");
  CHECK(first.at("rel_diff").get<double>() == Approx(0.02));
  CHECK(json.at("rows").at(1).at("verification_error").is_null());
  CHECK(json.at("cases").size() == 2);
  CHECK(json.at("seconds").get<double>() == 1.5);
}

TEST_CASE("reproduction: summary counts the values within 5 % and the explained others") {
  const std::string line = SummaryLine(TwoRows());
  CHECK(line.find("2 published values, 1 within 5 %") != std::string::npos);
  CHECK(line.find("1 of the other 1 explained") != std::string::npos);
  CHECK(line.find("worst verification error 1e-08") != std::string::npos);
}

TEST_CASE("reproduction: CSV and Markdown tables with the union of the case keys") {
  const auto dir = std::filesystem::temp_directory_path() / "ocplab_paper_reproduction_test";
  std::filesystem::remove_all(dir);
  WriteRowTables(TwoRows(), dir.string(), "tables");
  const std::string csv = Read(dir / "tables.csv");
  CHECK(csv.rfind("table,altitude_km,solar,alpha,quantity,paper,ours,rel_diff,"
                  "verification_error,note\n", 0) == 0);
  CHECK(csv.find("2,\"\",\"\",\"0.5\",dm_g,4,5,0.25,nan,\"the paper rounds \"\"alpha\"\"\"")
        != std::string::npos);
  const std::string md = Read(dir / "tables.md");
  CHECK(md.find("## Table 1") != std::string::npos);
  CHECK(md.find("| 450 | max |  | fuel_kg | 10 | 10.2 | +2.00% | 1e-08 |  |") != std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ocplab::bench
