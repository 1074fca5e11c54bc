// The exact JSON form of a LEO solve's task and result (papers/leo_case_json.h): read back,
// every double is the same double (NaN and infinities included) and the trajectory
// interpolates to the same values.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "ocplab/papers/leo_case_json.h"

namespace ocplab::papers {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Same double, NaN equal to NaN.
bool Same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

LeoCaseResult Sample() {
  LeoCaseResult r;
  r.leo_case = {425.0, "mean", 10.29, "cycle"};
  r.problem = "leo-altitude";
  r.transcription = "lgr";
  r.refinements = 1;
  r.status = "converged";
  r.iterations = 57;
  r.segments = 477;
  r.nodes = 6;
  r.variables = 20031;
  r.constraints = 16700;
  r.seconds = 1.0 / 3.0;
  r.solver_seconds = 0.1;
  r.evaluation_seconds = 5e-324;  // the smallest subnormal
  r.verification = {1.234567890123456e-8, 0.0787, kNaN, -0.0, 3.3e-9, true, "verified, \"ok\""};
  r.derived = {{"fuel_3y_kg", 20.048000000000002}, {"max_altitude_km", kInf}, {"x", -kInf}};
  r.trajectory.t0 = 0.0;
  r.trajectory.tf = std::sqrt(2.0);
  r.trajectory.state = PiecewisePolynomial(2);
  Eigen::MatrixXd a(3, 2), b(2, 2);
  a << 1.0 / 7.0, 2.0, std::exp(1.0), -1e300, 0.1, 0.2;
  b << 0.2, std::acos(-1.0), 9.0, 1e-17;
  r.trajectory.state.AddPiece({0.0, 0.3, 0.7}, a);
  r.trajectory.state.AddPiece({0.7, std::sqrt(2.0)}, b);
  r.trajectory.control = PiecewisePolynomial(1);
  r.trajectory.control.AddPiece({0.0, std::sqrt(2.0)}, Eigen::MatrixXd::Constant(2, 1, 1.0 / 3.0));
  r.trajectory.parameters = {2.5};
  r.trajectory.nodes.times = {0.0, 0.7, std::sqrt(2.0)};
  r.trajectory.nodes.states = Eigen::MatrixXd::Random(3, 2);
  r.trajectory.nodes.controls = Eigen::MatrixXd::Random(3, 1);
  r.trajectory.nodes.enforced = {1, 1, 0};
  return r;
}

TEST_CASE("leo case json: a result read back is the same result, bit for bit") {
  const LeoCaseResult r = Sample();
  // Through text, as a worker writes it and the parent reads it.
  const LeoCaseResult back =
      LeoCaseResultFromJson(nlohmann::json::parse(LeoCaseResultToJson(r).dump()));
  CHECK(back.leo_case.altitude_km == 425.0);
  CHECK(back.leo_case.solar == "mean");
  CHECK(back.leo_case.period_days == 10.29);
  CHECK(back.leo_case.strategy == "cycle");
  CHECK(back.problem == r.problem);
  CHECK(back.transcription == r.transcription);
  CHECK(back.refinements == 1);
  CHECK(back.status == r.status);
  CHECK(back.iterations == 57);
  CHECK(back.segments == 477);
  CHECK(back.nodes == 6);
  CHECK(back.variables == 20031);
  CHECK(back.constraints == 16700);
  CHECK(back.seconds == r.seconds);
  CHECK(back.solver_seconds == r.solver_seconds);
  CHECK(back.evaluation_seconds == r.evaluation_seconds);
  CHECK(back.verification.radius_relative_error == r.verification.radius_relative_error);
  CHECK(back.verification.radius_error_m == r.verification.radius_error_m);
  CHECK(std::isnan(back.verification.fuel_relative_error));
  CHECK(std::signbit(back.verification.max_path_violation));
  CHECK(back.verification.max_state_error == r.verification.max_state_error);
  CHECK(back.verification.verified);
  CHECK(back.verification.verdict == r.verification.verdict);
  REQUIRE(back.derived.size() == 3);
  for (size_t i = 0; i < 3; ++i) {
    CHECK(back.derived[i].name == r.derived[i].name);
    CHECK(Same(back.derived[i].value, r.derived[i].value));
  }
  const Trajectory& t = back.trajectory;
  CHECK(t.tf == r.trajectory.tf);
  CHECK(t.parameters == r.trajectory.parameters);
  CHECK(t.nodes.times == r.trajectory.nodes.times);
  CHECK(t.nodes.states == r.trajectory.nodes.states);
  CHECK(t.nodes.controls == r.trajectory.nodes.controls);
  CHECK(t.nodes.costates.size() == 0);
  CHECK(t.nodes.enforced == r.trajectory.nodes.enforced);
  REQUIRE(t.state.num_pieces() == 2);
  for (double time : {0.0, 0.15, 0.5, 0.7, 1.1, std::sqrt(2.0), 2.0}) {
    std::vector<double> x(2), y(2), u(1), v(1);
    r.trajectory.State(time, x);
    t.State(time, y);
    r.trajectory.Control(time, u);
    t.Control(time, v);
    INFO(time);
    CHECK(x == y);
    CHECK(u == v);
  }
}

TEST_CASE("leo case json: a task read back is the same task, and another object is refused") {
  LeoTask task;
  task.leo_case = {500.0, "min", 10.45, "t-equals-drag"};
  task.problem = "leo-altitude-averaged";
  task.method = {"hermite-simpson", 0, 10.0 / 3.0, "climb-coast"};
  const LeoTask back = LeoTaskFromJson(nlohmann::json::parse(LeoTaskToJson(task).dump()));
  CHECK(back.leo_case.altitude_km == 500.0);
  CHECK(back.leo_case.solar == "min");
  CHECK(back.leo_case.period_days == 10.45);
  CHECK(back.leo_case.strategy == "t-equals-drag");
  CHECK(back.problem == task.problem);
  CHECK(back.method.transcription == "hermite-simpson");
  CHECK(back.method.nodes == 0);
  CHECK(back.method.per_revolution == 10.0 / 3.0);
  CHECK(back.method.guess == "climb-coast");
  CHECK_THROWS(LeoTaskFromJson({{"case", 1}}));
  nlohmann::json result = LeoCaseResultToJson(Sample());
  result["verification"]["radius_error_m"] = "many";
  CHECK_THROWS(LeoCaseResultFromJson(result));
}

}  // namespace
}  // namespace ocplab::papers
