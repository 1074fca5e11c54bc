#include "ocplab/papers/thruster_attitude_reproduction.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "ocplab/core/error.h"
#include "tests/support/scratch_directory.h"

namespace ocplab::papers {
namespace {

TEST_CASE("thruster-attitude reproduction: rows, fields and agreement of the exact allocators", "[long]") {
  // A 400 s run (200 control periods) keeps the test short; the transient is still inside.
  ThrusterAttitudeOptions short_run;
  short_run.duration_s = 400.0;
  const std::string dir = ocplab::test::ScratchDirectory("thruster_attitude_test").string();
  const bench::PaperReproduction r = ReproduceThrusterAttitudeWith(short_run, bench::PaperRunOptions{dir, nullptr});
  const nlohmann::json json = ToJson(r);
  REQUIRE(json["paper"] == "thruster-attitude");

  std::map<std::string, std::set<std::string>> quantities;  // allocator -> quantities
  std::map<std::string, std::set<int>> thrusters;
  std::map<std::string, std::map<std::string, double>> value;  // allocator -> quantity -> ours
  for (const auto& row : json["rows"]) {
    for (const char* key : {"table", "case", "quantity", "paper", "ours", "rel_diff",
                            "verification_error", "note"}) {
      REQUIRE(row.contains(key));
    }
    const auto& c = row["case"];
    if (!c.contains("allocator") || c.contains("method")) continue;
    const std::string allocator = c["allocator"];
    quantities[allocator].insert(row["quantity"].get<std::string>());
    if (c.contains("thruster")) {
      thrusters[allocator].insert(c["thruster"].get<int>());
    } else if (row["ours"].is_number()) {
      value[allocator][row["quantity"]] = row["ours"].get<double>();
    }
    // The paper prints no number for these quantities: null, never an invented value.
    if (row["quantity"] != "modulated_thrusters") CHECK(row["paper"].is_null());
  }
  for (const char* allocator : {"null-space", "lp", "qp", "redistributed"}) {
    INFO(allocator);
    for (const char* q : {"settling_time_s", "steady_attitude_error_deg", "off_duty_percent",
                          "dv_efficiency", "fuel_kg"}) {
      CHECK(quantities[allocator].count(q) == 1);
    }
    CHECK(thrusters[allocator] == std::set<int>{1, 2, 3, 4});
  }
  // Where the paper's method is exact (1-D null space, demands within limits) the LP and QP
  // give the same closed loop.
  for (const char* q : {"dv_efficiency", "fuel_kg", "steady_attitude_error_deg"}) {
    CHECK(value["lp"][q] == Approx(value["null-space"][q]).epsilon(1e-5));
    CHECK(value["qp"][q] == Approx(value["null-space"][q]).epsilon(1e-5));
  }
  // The minimum-time recovery: Hermite-Simpson refined until verified (the rows), LGR as a
  // cross-check of tf (its interpolated bang-bang thrust is not verified), both about 70 s.
  REQUIRE(json["recovery"].size() == 2);
  CHECK(json["recovery"][0]["verified"] == true);
  CHECK(json["recovery"][0]["verification_state_error"].get<double>() < 1e-6);
  for (const auto& rec : json["recovery"]) {
    CHECK(rec["status"] == "converged");
    CHECK(rec["tf_s"].get<double>() == Approx(json["recovery"][0]["tf_s"].get<double>()).epsilon(1e-3));
  }
  for (const auto& row : json["rows"]) {
    if (row["table"] == "recovery" && row["case"]["method"] == "minimum-time") {
      CHECK(row["verified"] == true);
    }
  }
  for (const char* file : {"fig3_null-space.csv", "fig4_off_duty.csv", "thruster_attitude.gp"}) {
    CHECK(std::filesystem::exists(std::filesystem::path(dir) / file));
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("thruster-attitude reproduction rejects a run shorter than a control period") {
  ThrusterAttitudeOptions bad;
  bad.duration_s = 0.5;
  CHECK_THROWS_AS(ReproduceThrusterAttitudeWith(bad, bench::PaperRunOptions{}), InvalidInput);
}

}  // namespace
}  // namespace ocplab::papers
