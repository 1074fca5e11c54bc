#include "ocplab/papers/leo_case_json.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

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

namespace {

// The result's scalar members by name, the same table both ways.
constexpr std::pair<const char*, std::string LeoCaseResult::*> kTexts[] = {
    {"problem", &LeoCaseResult::problem},
    {"transcription", &LeoCaseResult::transcription},
    {"status", &LeoCaseResult::status}};
constexpr std::pair<const char*, int LeoCaseResult::*> kIntegers[] = {
    {"refinements", &LeoCaseResult::refinements}, {"iterations", &LeoCaseResult::iterations},
    {"segments", &LeoCaseResult::segments},       {"nodes", &LeoCaseResult::nodes},
    {"variables", &LeoCaseResult::variables},     {"constraints", &LeoCaseResult::constraints}};
constexpr std::pair<const char*, double LeoCaseResult::*> kReals[] = {
    {"seconds", &LeoCaseResult::seconds},
    {"solver_seconds", &LeoCaseResult::solver_seconds},
    {"evaluation_seconds", &LeoCaseResult::evaluation_seconds}};
constexpr std::pair<const char*, double LeoVerification::*> kVerificationReals[] = {
    {"radius_relative_error", &LeoVerification::radius_relative_error},
    {"radius_error_m", &LeoVerification::radius_error_m},
    {"fuel_relative_error", &LeoVerification::fuel_relative_error},
    {"max_path_violation", &LeoVerification::max_path_violation},
    {"max_state_error", &LeoVerification::max_state_error}};

}  // namespace

json LeoCaseResultToJson(const LeoCaseResult& r) {
  json value = {{"case", CaseJson(r.leo_case)}};
  for (const auto& [name, member] : kTexts) value[name] = r.*member;
  for (const auto& [name, member] : kIntegers) value[name] = r.*member;
  for (const auto& [name, member] : kReals) value[name] = Real(r.*member);
  json verification = {{"verified", r.verification.verified},
                       {"verdict", r.verification.verdict}};
  for (const auto& [name, member] : kVerificationReals) {
    verification[name] = Real(r.verification.*member);
  }
  value["verification"] = verification;
  json derived = json::array();
  for (const DerivedValue& d : r.derived) {
    derived.push_back({{"name", d.name}, {"value", Real(d.value)}});
  }
  value["derived"] = derived;
  value["trajectory"] = TrajectoryJson(r.trajectory);
  return value;
}

LeoCaseResult LeoCaseResultFromJson(const json& value) {
  LeoCaseResult r;
  r.leo_case = CaseOf(value.at("case"));
  for (const auto& [name, member] : kTexts) r.*member = value.at(name).get<std::string>();
  for (const auto& [name, member] : kIntegers) r.*member = value.at(name).get<int>();
  for (const auto& [name, member] : kReals) r.*member = RealOf(value.at(name));
  const json& verification = value.at("verification");
  r.verification.verified = verification.at("verified").get<bool>();
  r.verification.verdict = verification.at("verdict").get<std::string>();
  for (const auto& [name, member] : kVerificationReals) {
    r.verification.*member = RealOf(verification.at(name));
  }
  for (const json& d : value.at("derived")) {
    r.derived.push_back({d.at("name").get<std::string>(), RealOf(d.at("value"))});
  }
  r.trajectory = TrajectoryOf(value.at("trajectory"));
  return r;
}

}  // namespace ocplab::papers
