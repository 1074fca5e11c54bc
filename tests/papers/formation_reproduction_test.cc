// `ocplab reproduce formation-keeping` (app/reproduce/formation_reproduction.h): the JSON rows
// carry the required fields, Table 2 is within 1 %, the four methods agree to 1e-9.
#include "ocplab/papers/formation_reproduction.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <set>

namespace ocplab::papers {
namespace {

TEST_CASE("formation_reproduction: rows, fields and agreement", "[formation]") {
  const bench::PaperReproduction reproduction = ReproduceFormationKeeping({});
  const nlohmann::json json = bench::ToJson(reproduction);
  CHECK(json.at("paper") == "formation-keeping");
  int table_two = 0, ydot = 0, scenario_two = 0;
  std::set<std::string> quantities;
  for (const auto& row : json.at("rows")) {
    for (const char* field : {"table", "case", "quantity", "paper", "ours", "rel_diff", "note"}) {
      CHECK(row.contains(field));
    }
    quantities.insert(row.at("quantity").get<std::string>());
    const auto& c = row.at("case");
    REQUIRE(c.contains("scenario"));
    if (row.at("table") == "2") {
      ++table_two;
      CHECK(c.contains("alpha"));
      CHECK(c.contains("beta"));
      CHECK(std::abs(row.at("rel_diff").get<double>()) <= 0.01);
    } else if (row.at("quantity") == "ydot0_m_s") {
      ++ydot;
      CHECK(row.at("paper").get<double>() == -0.1817);
      CHECK(!row.at("note").get<std::string>().empty());
    } else if (row.at("table") == "scenario-2") {
      ++scenario_two;
      CHECK(c.at("scenario") == 2);
    }
  }
  CHECK(table_two == 15);
  CHECK(ydot == 2);
  CHECK(scenario_two == 11);
  for (const char* q : {"dm_c_g", "dm_d_g", "dm_sum_g", "ydot0_m_s", "a_d_minus_a_c_after_km",
                        "y_drift_end_controlled_m", "y_drift_end_uncontrolled_m"}) {
    CHECK(quantities.count(q) == 1);
  }
  CHECK(json.at("four_methods").at("worst_relative_difference").get<double>() <= 1e-9);
  CHECK(json.at("timing").size() == 5);
  CHECK(json.at("quartic").at("derived_energy_mismatch").get<double>() <= 1e-12);
}

}  // namespace
}  // namespace ocplab::papers
