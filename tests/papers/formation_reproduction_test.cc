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

  // The impulse as a multi-phase problem equals the Lagrange-multiplier closed form to 1e-9
  // in the five Table 2 weight pairs (measured 1.0e-10), every solution verified.
  const nlohmann::json& multiphase = json.at("multi_phase");
  CHECK(multiphase.at("cases").size() == 5);
  CHECK(multiphase.at("worst_relative_difference").get<double>() <= 1e-9);
  for (const auto& c : multiphase.at("cases")) {
    CHECK(c.at("status") == "converged");
    CHECK(c.at("verified").get<bool>());
    CHECK(c.at("dm_c_g").get<double>() ==
          Approx(c.at("closed_form_dm_c_g").get<double>()).epsilon(1e-9));
  }
  // With the impulse time free, the energies are matched at the chief's perigee (two-body:
  // the gap is conserved and |dv| ~ |deps| / v), 0.0553 periods before the paper's f = 30
  // deg (Kepler: M(30 deg) = E - e sin E with tan(E/2) = sqrt((1-e)/(1+e)) tan(15 deg)), and
  // the fuel falls to first order by v(30 deg) / v(perigee) (vis-viva, e = 0.2).
  const nlohmann::json& free = multiphase.at("free_impulse_time");
  const double e = 0.2, f = 30.0 * M_PI / 180.0;
  const double E = 2.0 * std::atan(std::sqrt((1 - e) / (1 + e)) * std::tan(f / 2));
  const double perigee = 1.0 - (E - e * std::sin(E)) / (2 * M_PI);
  CHECK(free.at("impulse_time_orbits").get<double>() == Approx(perigee).margin(1e-3));
  const double r30 = (1 - e * e) / (1 + e * std::cos(f)), rp = 1 - e;
  const double ratio = std::sqrt((2 / r30 - 1) / (2 / rp - 1));
  const double fuel = free.at("dm_c_g").get<double>() + free.at("dm_d_g").get<double>();
  CHECK(fuel / free.at("dm_sum_fixed_time_g").get<double>() == Approx(ratio).margin(5e-4));
  CHECK(free.at("verified").get<bool>());
}

}  // namespace
}  // namespace ocplab::papers
