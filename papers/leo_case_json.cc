#include "ocplab/papers/leo_case_json.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ocplab::papers {
namespace {

using nlohmann::json;

json Real(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return value;
}

double RealOf(const json& value) {
  if (!value.is_string()) return value.get<double>();
  const std::string text = value.get<std::string>();
  if (text == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (text == "inf") return std::numeric_limits<double>::infinity();
  if (text == "-inf") return -std::numeric_limits<double>::infinity();
  throw std::runtime_error("not a number: " + text);
}

json Reals(const std::vector<double>& values) {
  json array = json::array();
  for (double value : values) array.push_back(Real(value));
  return array;
}

std::vector<double> RealsOf(const json& array) {
  std::vector<double> values;
  for (const json& value : array) values.push_back(RealOf(value));
  return values;
}

/// {"rows", "cols", "values" (row by row)}.
json Matrix(const Eigen::MatrixXd& matrix) {
  json values = json::array();
  for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
    for (Eigen::Index j = 0; j < matrix.cols(); ++j) values.push_back(Real(matrix(i, j)));
  }
  return {{"rows", matrix.rows()}, {"cols", matrix.cols()}, {"values", values}};
}

Eigen::MatrixXd MatrixOf(const json& value) {
  Eigen::MatrixXd matrix(value.at("rows").get<Eigen::Index>(),
                         value.at("cols").get<Eigen::Index>());
  const json& values = value.at("values");
  if (static_cast<Eigen::Index>(values.size()) != matrix.size()) {
    throw std::runtime_error("a matrix of the wrong size");
  }
  size_t k = 0;
  for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
    for (Eigen::Index j = 0; j < matrix.cols(); ++j) matrix(i, j) = RealOf(values[k++]);
  }
  return matrix;
}

json Polynomial(const PiecewisePolynomial& p) {
  json pieces = json::array();
  for (int k = 0; k < p.num_pieces(); ++k) {
    pieces.push_back({{"times", Reals(p.piece_times(k))}, {"values", Matrix(p.piece_values(k))}});
  }
  return {{"dimension", p.dimension()}, {"pieces", pieces}};
}

PiecewisePolynomial PolynomialOf(const json& value) {
  PiecewisePolynomial p(value.at("dimension").get<int>());
  for (const json& piece : value.at("pieces")) {
    p.AddPiece(RealsOf(piece.at("times")), MatrixOf(piece.at("values")));
  }
  return p;
}

json TrajectoryJson(const Trajectory& t) {
  return {{"t0", Real(t.t0)},
          {"tf", Real(t.tf)},
          {"state", Polynomial(t.state)},
          {"control", Polynomial(t.control)},
          {"parameters", Reals(t.parameters)},
          {"nodes",
           {{"times", Reals(t.nodes.times)},
            {"states", Matrix(t.nodes.states)},
            {"controls", Matrix(t.nodes.controls)},
            {"costates", Matrix(t.nodes.costates)},
            {"enforced", std::vector<int>(t.nodes.enforced.begin(), t.nodes.enforced.end())}}}};
}

Trajectory TrajectoryOf(const json& value) {
  Trajectory t;
  t.t0 = RealOf(value.at("t0"));
  t.tf = RealOf(value.at("tf"));
  t.state = PolynomialOf(value.at("state"));
  t.control = PolynomialOf(value.at("control"));
  t.parameters = RealsOf(value.at("parameters"));
  const json& nodes = value.at("nodes");
  t.nodes.times = RealsOf(nodes.at("times"));
  t.nodes.states = MatrixOf(nodes.at("states"));
  t.nodes.controls = MatrixOf(nodes.at("controls"));
  t.nodes.costates = MatrixOf(nodes.at("costates"));
  for (const json& flag : nodes.at("enforced")) t.nodes.enforced.push_back(flag.get<int>() != 0);
  return t;
}

json CaseJson(const LeoCase& c) {
  return {{"altitude_km", Real(c.altitude_km)},
          {"solar", c.solar},
          {"period_days", Real(c.period_days)},
          {"strategy", c.strategy}};
}

LeoCase CaseOf(const json& value) {
  return {RealOf(value.at("altitude_km")), value.at("solar").get<std::string>(),
          RealOf(value.at("period_days")), value.at("strategy").get<std::string>()};
}

}  // namespace

json LeoTaskToJson(const LeoTask& task) {
  return {{"case", CaseJson(task.leo_case)},
          {"problem", task.problem},
          {"method",
           {{"transcription", task.method.transcription},
            {"nodes", task.method.nodes},
            {"per_revolution", Real(task.method.per_revolution)},
            {"guess", task.method.guess}}}};
}

LeoTask LeoTaskFromJson(const json& value) {
  const json& method = value.at("method");
  return {CaseOf(value.at("case")), value.at("problem").get<std::string>(),
          LeoMethod{method.at("transcription").get<std::string>(), method.at("nodes").get<int>(),
                    RealOf(method.at("per_revolution")), method.at("guess").get<std::string>()}};
}

json LeoCaseResultToJson(const LeoCaseResult& r) {
  json derived = json::array();
  for (const DerivedValue& d : r.derived) derived.push_back({{"name", d.name}, {"value", Real(d.value)}});
  const LeoVerification& v = r.verification;
  return {{"case", CaseJson(r.leo_case)},
          {"problem", r.problem},
          {"transcription", r.transcription},
          {"refinements", r.refinements},
          {"status", r.status},
          {"iterations", r.iterations},
          {"segments", r.segments},
          {"nodes", r.nodes},
          {"variables", r.variables},
          {"constraints", r.constraints},
          {"seconds", Real(r.seconds)},
          {"solver_seconds", Real(r.solver_seconds)},
          {"evaluation_seconds", Real(r.evaluation_seconds)},
          {"verification",
           {{"radius_relative_error", Real(v.radius_relative_error)},
            {"radius_error_m", Real(v.radius_error_m)},
            {"fuel_relative_error", Real(v.fuel_relative_error)},
            {"max_path_violation", Real(v.max_path_violation)},
            {"max_state_error", Real(v.max_state_error)},
            {"verified", v.verified},
            {"verdict", v.verdict}}},
          {"derived", derived},
          {"trajectory", TrajectoryJson(r.trajectory)}};
}

LeoCaseResult LeoCaseResultFromJson(const json& value) {
  LeoCaseResult r;
  r.leo_case = CaseOf(value.at("case"));
  r.problem = value.at("problem").get<std::string>();
  r.transcription = value.at("transcription").get<std::string>();
  r.refinements = value.at("refinements").get<int>();
  r.status = value.at("status").get<std::string>();
  r.iterations = value.at("iterations").get<int>();
  r.segments = value.at("segments").get<int>();
  r.nodes = value.at("nodes").get<int>();
  r.variables = value.at("variables").get<int>();
  r.constraints = value.at("constraints").get<int>();
  r.seconds = RealOf(value.at("seconds"));
  r.solver_seconds = RealOf(value.at("solver_seconds"));
  r.evaluation_seconds = RealOf(value.at("evaluation_seconds"));
  const json& v = value.at("verification");
  r.verification.radius_relative_error = RealOf(v.at("radius_relative_error"));
  r.verification.radius_error_m = RealOf(v.at("radius_error_m"));
  r.verification.fuel_relative_error = RealOf(v.at("fuel_relative_error"));
  r.verification.max_path_violation = RealOf(v.at("max_path_violation"));
  r.verification.max_state_error = RealOf(v.at("max_state_error"));
  r.verification.verified = v.at("verified").get<bool>();
  r.verification.verdict = v.at("verdict").get<std::string>();
  for (const json& d : value.at("derived")) {
    r.derived.push_back({d.at("name").get<std::string>(), RealOf(d.at("value"))});
  }
  r.trajectory = TrajectoryOf(value.at("trajectory"));
  return r;
}

}  // namespace ocplab::papers
