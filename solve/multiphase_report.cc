#include "ocplab/solve/multiphase_report.h"

#include <algorithm>
#include <cmath>
#include <iomanip>

#include "ocplab/solve/report_fields.h"
#include "ocplab/solve/solve_report.h"

namespace ocplab {

using report::Number;

namespace {

/// The phases' specifications, one if they agree, else joined by ','.
std::string Transcriptions(const MultiPhaseSolveResult& outcome) {
  std::string joined;
  bool same = true;
  for (const PhaseSolution& phase : outcome.phases()) {
    same = same && phase.transcription == outcome.phases().front().transcription;
    joined += (joined.empty() ? "" : ",") + phase.transcription;
  }
  return same && !outcome.phases().empty() ? outcome.phases().front().transcription : joined;
}

double Norm(const std::vector<double>& v) {
  double squared = 0.0;
  for (double x : v) squared += x * x;
  return std::sqrt(squared);
}

}  // namespace

nlohmann::json ToJson(const MultiPhaseSolveResult& outcome) {
  const solvers::SolverResult& result = outcome.solver_result();
  const MultiPhaseProblem& problem = outcome.problem();
  const SolveOptions& options = outcome.options().solve;
  nlohmann::json json;
  json["problem"] = problem.name();
  json["transcription"] = Transcriptions(outcome);
  json["solver"] = std::string(options.solver->name());
  json["nodes"] = options.nodes;
  json["segments"] = options.segments;
  json["hessian"] =
      options.solver_options.exact_hessian && outcome.nlp().has_hessian() ? "exact" : "limited-memory";
  json["status"] = std::string(solvers::ToString(result.status));
  json["message"] = result.message;
  json["objective"] = Number(outcome.objective());
  json["objective_minimised"] = outcome.objective_minimised();
  json["reference"] =
      report::ReferenceJson(problem.reference, outcome.objective(), outcome.objective_minimised());
  json["iterations"] = outcome.total_iterations();
  json["kkt_factorisations"] = report::CountJson(result.kkt_factorisations);
  json["solver_options"] = report::SolverOptionsJson(outcome.solver_options().specific);
  json["warm_start"] = report::WarmStartJson(outcome.warm_start_result());
  json["time_s"] = report::TimesJson(outcome.times().transcription, outcome.times().warm_start,
                                     result.times, outcome.times().verification);
  json["nlp"] = report::NlpJson(outcome.nlp());
  json["max_constraint_violation"] = Number(result.max_constraint_violation);
  const MultiPhaseVerification& v = outcome.verification();
  int samples = 0;
  for (const VerificationReport& phase : v.phases) samples += phase.samples;
  json["verification"] = {
      {"integrator", v.phases.empty() ? std::string() : v.phases.front().integrator},
      {"max_relative_state_error", Number(v.max_relative_state_error)},
      {"max_path_violation", Number(v.max_path_violation)},
      {"max_interpolation_overshoot", Number(v.max_interpolation_overshoot)},
      {"max_boundary_violation", Number(v.max_boundary_violation)},
      {"max_event_violation", Number(v.max_event_violation)},
      {"worst", v.worst},
      {"samples", samples}};
  json["verdict"] = report::VerdictJson(outcome.verdict());
  json["parameters"] = report::ParametersJson(problem.parameters());
  json["derived"] = report::DerivedJson(outcome.derived());

  nlohmann::json phases = nlohmann::json::array();
  for (size_t k = 0; k < outcome.phases().size(); ++k) {
    const PhaseSolution& phase = outcome.phases()[k];
    const VerificationReport& check = v.phases[k];
    nlohmann::json entry = {
        {"name", phase.name},
        {"transcription", phase.transcription},
        {"intervals", phase.mesh.intervals()},
        {"degrees", phase.mesh.degrees},
        {"nodes", phase.trajectory.nodes.times.size()},
        {"t0", phase.trajectory.t0},
        {"tf", phase.trajectory.tf},
        {"nlp", {{"variables", phase.variables}, {"constraints", phase.constraints}}},
        {"verification",
         {{"max_relative_state_error", Number(check.max_relative_state_error)},
          {"state_errors", StateErrorsJson(check)},
          {"complete", check.complete},
          {"max_path_violation", Number(check.max_path_violation)},
          {"max_interpolation_overshoot", Number(check.max_interpolation_overshoot)},
          {"max_boundary_violation", Number(check.max_boundary_violation)},
          {"samples", check.samples}}},
        {"derived", report::DerivedJson(phase.derived)}};
    entry["estimated_error"] =
        phase.interval_errors.empty()
            ? nlohmann::json(nullptr)
            : Number(*std::max_element(phase.interval_errors.begin(), phase.interval_errors.end()));
    phases.push_back(entry);
  }
  json["phases"] = phases;
  nlohmann::json linkages = nlohmann::json::array();
  for (size_t l = 0; l < problem.linkages().size(); ++l) {
    const LinkageRecord& record = problem.linkages()[l];
    linkages.push_back({{"name", record.name},
                        {"from", record.from >= 0 ? nlohmann::json(problem.phase_name(record.from))
                                                  : nlohmann::json(nullptr)},
                        {"to", problem.phase_name(record.to)},
                        {"junction_error", Number(v.linkages[l].junction_error)},
                        {"violation", Number(v.linkages[l].violation)}});
  }
  json["linkages"] = linkages;
  nlohmann::json jumps = nlohmann::json::array();
  for (size_t j = 0; j < problem.jumps().size(); ++j) {
    const JumpRecord& record = problem.jumps()[j];
    const std::vector<double> value = outcome.Jump(static_cast<int>(j));
    nlohmann::json components = nlohmann::json::array();
    for (int c = 0; c < static_cast<int>(record.jump.components.size()); ++c) {
      components.push_back(problem.globals()[record.first_global + c].name);
    }
    jumps.push_back({{"name", record.jump.name},
                     {"linkage", problem.linkages()[record.linkage].name},
                     {"components", components},
                     {"value", value},
                     {"norm", Number(Norm(value))}});
  }
  json["jumps"] = jumps;
  nlohmann::json statics = nlohmann::json::object();
  for (size_t s = 0; s < problem.statics().size(); ++s) {
    statics[problem.globals()[problem.statics()[s]].name] = Number(outcome.Static(static_cast<int>(s)));
  }
  json["statics"] = statics;

  if (!outcome.mesh_history().empty()) {
    const MultiPhaseMeshIteration& last = outcome.mesh_history().back();
    const MultiPhaseMeshIteration& kept = outcome.mesh_history()[outcome.kept_iteration()];
    const double tolerance = options.refinement->tolerance;
    const double worst = *std::max_element(kept.estimated_errors.begin(), kept.estimated_errors.end());
    json["mesh"] = {{"iterations", last.iteration},
                    {"kept_iteration", kept.iteration},
                    {"intervals", kept.intervals},
                    {"estimated_error", kept.estimated_errors},
                    {"tolerance", tolerance},
                    {"converged", worst < tolerance},
                    {"solver_iterations", kept.solver_iterations},
                    {"note", outcome.refinement_note()},
                    {"total_s", outcome.times().refinement}};
    nlohmann::json history = nlohmann::json::array();
    for (const MultiPhaseMeshIteration& step : outcome.mesh_history()) {
      history.push_back({{"iteration", step.iteration},
                         {"intervals", step.intervals},
                         {"estimated_error", step.estimated_errors},
                         {"objective", Number(step.objective)},
                         {"status", step.status},
                         {"solver_iterations", step.solver_iterations},
                         {"verification_error", Number(step.verification_error)},
                         {"verified", step.verified},
                         {"time_s", step.seconds}});
    }
    json["mesh_history"] = history;
  }
  return json;
}

void PrintSummary(const MultiPhaseSolveResult& outcome, std::ostream& out) {
  const solvers::SolverResult& result = outcome.solver_result();
  const MultiPhaseProblem& problem = outcome.problem();
  const MultiPhaseVerification& v = outcome.verification();
  out << std::setprecision(10);
  out << problem.name() << " | " << problem.num_phases() << " phases | "
      << outcome.options().solve.solver->name() << "\n";
  out << "  status      " << solvers::ToString(result.status) << " after "
      << outcome.total_iterations() << " iterations" << (result.message.empty() ? "" : " (" + result.message + ")") << "\n";
  out << "  verdict     " << (outcome.verdict().verified ? "verified: " : "UNVERIFIED: ")
      << outcome.verdict().reason << "\n";
  report::PrintObjective(out, outcome.objective(), outcome.objective_minimised(),
                         outcome.options().solve.solver->name(), problem.reference);
  for (size_t k = 0; k < outcome.phases().size(); ++k) {
    const PhaseSolution& phase = outcome.phases()[k];
    out << (k == 0 ? "  phases      " : "              ") << phase.name << ": "
        << phase.transcription << ", " << phase.mesh.intervals() << " intervals, t in ["
        << std::setprecision(8) << phase.trajectory.t0 << ", " << phase.trajectory.tf
        << "], state error " << std::setprecision(3) << v.phases[k].max_relative_state_error
        << "\n";
  }
  for (size_t l = 0; l < problem.linkages().size(); ++l) {
    out << (l == 0 ? "  linkages    " : "              ") << problem.linkages()[l].name
        << ": junction error " << std::setprecision(3) << v.linkages[l].junction_error
        << ", violation " << v.linkages[l].violation << "\n";
  }
  for (size_t j = 0; j < problem.jumps().size(); ++j) {
    const std::vector<double> value = outcome.Jump(static_cast<int>(j));
    out << (j == 0 ? "  jumps       " : "              ") << problem.jumps()[j].jump.name << " = ("
        << std::setprecision(10);
    for (size_t c = 0; c < value.size(); ++c) out << (c == 0 ? "" : ", ") << value[c];
    out << "), norm " << Norm(value) << "\n";
  }
  for (size_t s = 0; s < problem.statics().size(); ++s) {
    out << (s == 0 ? "  statics     " : "              ")
        << problem.globals()[problem.statics()[s]].name << " = " << std::setprecision(10)
        << outcome.Static(static_cast<int>(s)) << "\n";
  }
  out << std::setprecision(3);
  out << "  verified    state error " << v.max_relative_state_error << " (relative, "
      << (v.phases.empty() ? "" : v.phases.front().integrator) << "), path violation "
      << v.max_path_violation << ", boundary/linkage/event violation " << v.max_boundary_violation
      << "\n";
  out << "  NLP         " << outcome.nlp().num_variables() << " variables, "
      << outcome.nlp().num_constraints() << " constraints, max violation "
      << result.max_constraint_violation << "\n";
  const double before = outcome.times().transcription + outcome.times().warm_start;
  out << "  time        " << before + result.times.total << " s (setup "
      << before + result.times.setup << ", evaluation " << result.times.evaluation
      << ", solver " << result.times.solver << ", verification "
      << outcome.times().verification << ")\n";
  if (!outcome.mesh_history().empty()) {
    const MultiPhaseMeshIteration& last = outcome.mesh_history().back();
    const MultiPhaseMeshIteration& kept = outcome.mesh_history()[outcome.kept_iteration()];
    out << "  mesh        " << last.iteration << " refinements, kept mesh " << kept.iteration
        << ": intervals";
    for (size_t k = 0; k < kept.intervals.size(); ++k) {
      out << " " << kept.intervals[k] << " (error " << kept.estimated_errors[k] << ")";
    }
    out << ", " << outcome.times().refinement << " s in all; " << outcome.refinement_note()
        << "\n";
  }
  for (const auto& d : outcome.derived()) {
    out << "  " << d.name << " = " << std::setprecision(10) << d.value << "\n";
  }
}

void WriteOutputs(const MultiPhaseSolveResult& outcome, const std::string& directory) {
  // The union of the phases' columns, in order of first appearance.
  std::vector<std::string> states, controls;
  const auto add = [](std::vector<std::string>& names, const std::vector<std::string>& more) {
    for (const auto& name : more) {
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  };
  bool costates = false;
  for (int k = 0; k < outcome.problem().num_phases(); ++k) {
    add(states, outcome.problem().phase(k).setup().state_names);
    add(controls, outcome.problem().phase(k).setup().control_names);
    costates = costates || outcome.phases()[k].trajectory.nodes.costates.rows() > 0;
  }
  // A phase's value of the column `name`, empty where the phase has no such column.
  const auto cell = [](const std::vector<std::string>& own, const std::string& name,
                       const Eigen::MatrixXd& values, size_t row, std::ostream& to) {
    const auto found = std::find(own.begin(), own.end(), name);
    to << ",";
    if (found != own.end() && values.rows() > static_cast<Eigen::Index>(row)) {
      to << values(row, found - own.begin());
    }
  };
  report::WriteSolutionFiles(directory, [&](std::ostream& csv) {
    csv << "phase,t";
    for (const auto& name : states) csv << "," << name;
    for (const auto& name : controls) csv << "," << name;
    for (const auto& name : states) csv << (costates ? ",lambda_" + name : "");
    csv << "\n";
    for (int k = 0; k < outcome.problem().num_phases(); ++k) {
      const PhaseSetup& setup = outcome.problem().phase(k).setup();
      const NodeValues& nodes = outcome.phases()[k].trajectory.nodes;
      for (size_t j = 0; j < nodes.times.size(); ++j) {
        csv << outcome.problem().phase_name(k) << "," << nodes.times[j];
        for (const auto& name : states) cell(setup.state_names, name, nodes.states, j, csv);
        for (const auto& name : controls) cell(setup.control_names, name, nodes.controls, j, csv);
        for (const auto& name : states) {
          if (costates) cell(setup.state_names, name, nodes.costates, j, csv);
        }
        csv << "\n";
      }
    }
  }, ToJson(outcome));
}

}  // namespace ocplab
