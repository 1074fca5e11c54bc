// The variable layout shared by collocation and multiple shooting: column order, scales,
// bounds and the boundary point, on a free-final-time problem.
#include "ocplab/transcriptions/variable_layout.h"

#include <catch2/catch.hpp>

#include <vector>

#include "ocplab/problems/validation/validation_problems.h"

namespace ocplab::transcriptions {
namespace {

TEST_CASE("VariableLayout: columns, scales, bounds and the boundary point") {
  const auto problem = problems::validation::ValidationProblems().Find("brachistochrone").MakePhase();
  const PhaseSetup& setup = problem->setup();
  const int nx = problem->dimensions().states, nu = problem->dimensions().controls;
  REQUIRE(setup.time.tf_free());
  REQUIRE_FALSE(setup.time.t0_free());
  const VariableLayout layout(*problem, {true, false, true});
  // x0 u0 | x1 | x2 u2 | tf
  CHECK(layout.state_column(0) == 0);
  CHECK(layout.control_column(0) == nx);
  CHECK(layout.state_column(1) == nx + nu);
  CHECK(layout.control_column(1) == -1);
  CHECK(layout.state_column(2) == 2 * nx + nu);
  CHECK(layout.control_column(2) == 3 * nx + nu);
  CHECK(layout.parameter_column() == 3 * nx + 2 * nu);
  CHECK(layout.t0_column() == -1);
  CHECK(layout.tf_column() == 3 * nx + 2 * nu);
  CHECK(layout.num_variables() == 3 * nx + 2 * nu + 1);
  // Scaled bounds: the initial node within initial_state, the final within final_state.
  for (int i = 0; i < nx; ++i) {
    const double scale = setup.scales.states.empty() ? 1.0 : setup.scales.states[i];
    CHECK(layout.scale()[i] == scale);
    const Bounds& first = setup.initial_state.size() > 0 ? setup.initial_state : setup.state;
    const Bounds& last = setup.final_state.size() > 0 ? setup.final_state : setup.state;
    CHECK(layout.lower()[i] == first.lower[i] / scale);
    CHECK(layout.upper()[layout.state_column(2) + i] == last.upper[i] / scale);
    CHECK(layout.lower()[layout.state_column(1) + i] == setup.state.lower[i] / scale);
  }
  CHECK(layout.upper()[layout.tf_column()] == setup.time.tf_upper / setup.scales.time);
  // w = [t0, x_0, tf, x_2]: the fixed t0, the variable tf.
  std::vector<double> y(layout.num_variables());
  for (size_t c = 0; c < y.size(); ++c) y[c] = 0.5 + static_cast<double>(c);
  std::vector<double> w(problem->boundary_size());
  layout.BoundaryPoint(y, w);
  CHECK(w[0] == setup.time.t0_lower);
  CHECK(w[1] == y[0]);
  CHECK(w[1 + nx] == y[layout.tf_column()]);
  CHECK(w[2 + nx] == y[layout.state_column(2)]);
  std::vector<int> columns;
  for (int a = 0; a < problem->boundary_size(); ++a) {
    layout.ForBoundaryColumn(a, [&](int column) { columns.push_back(column); });
  }
  std::vector<int> expected;
  for (int i = 0; i < nx; ++i) expected.push_back(i);
  expected.push_back(layout.tf_column());
  for (int i = 0; i < nx; ++i) expected.push_back(layout.state_column(2) + i);
  CHECK(columns == expected);
}

}  // namespace
}  // namespace ocplab::transcriptions
