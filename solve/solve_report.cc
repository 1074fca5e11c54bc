#include "ocplab/solve/solve_report.h"

#include <iomanip>

#include "ocplab/solve/report_fields.h"

namespace ocplab {

using report::Number;

nlohmann::json StateErrorsJson(const VerificationReport& report) {
  nlohmann::json state_errors = nlohmann::json::array();
  for (const StateError& e : report.state_errors) {
    state_errors.push_back({{"state", e.name},
                            {"error", Number(e.error)},
                            {"absolute_error", Number(e.absolute_error)},
                            {"time", Number(e.time)},
                            {"scale", Number(e.scale)}});
  }
  return state_errors;
}

nlohmann::json ToJson(const SolveResult& outcome) {
  const solvers::SolverResult& result = outcome.solver_result();
  const PhaseSetup& setup = outcome.problem().setup();
  nlohmann::json json;
  json["problem"] = outcome.problem().name();
  json["transcription"] = outcome.options().transcription->specification();
  json["solver"] = std::string(outcome.options().solver->name());
  json["nodes"] = outcome.options().nodes;
  json["segments"] = outcome.options().segments;
  // What ran: an NLP without a Hessian (multiple shooting) is solved quasi-Newton.
  json["hessian"] = outcome.options().solver_options.exact_hessian && outcome.nlp().has_hessian()
                        ? "exact"
                        : "limited-memory";
  json["status"] = std::string(solvers::ToString(result.status));
  json["message"] = result.message;
  json["verdict"] = report::VerdictJson(outcome.verdict());
  json["objective"] = Number(result.objective);
  json["objective_minimised"] = outcome.objective_minimised();
  json["reference"] =
      report::ReferenceJson(setup.reference, result.objective, outcome.objective_minimised());
  json["solver_options"] = report::SolverOptionsJson(outcome.solver_options().specific);
  json["iterations"] = outcome.total_iterations();
  json["kkt_factorisations"] = report::CountJson(result.kkt_factorisations);
  json["warm_start"] = report::WarmStartJson(outcome.warm_start_result());
  json["time_s"] = report::TimesJson(outcome.times().transcription, outcome.times().warm_start,
                                     result.times, outcome.times().verification);
  json["nlp"] = report::NlpJson(outcome.nlp());
  json["max_constraint_violation_scaled"] = Number(result.max_constraint_violation);
  json["max_constraint_violation_problem_units"] = Number(outcome.max_violation_problem_units());
  const VerificationReport& v = outcome.verification();
  const nlohmann::json state_errors = StateErrorsJson(v);
  nlohmann::json propagated = nlohmann::json::object();
  for (size_t i = 0; i < v.propagated_final_state.size() && i < setup.state_names.size(); ++i) {
    propagated[setup.state_names[i]] = Number(v.propagated_final_state[i]);
  }
  json["verification"] = {{"integrator", v.integrator},
                          {"max_relative_state_error", Number(v.max_relative_state_error)},
                          {"worst_state", v.state_errors.empty()
                                              ? nlohmann::json(nullptr)
                                              : nlohmann::json(v.state_errors[v.worst_state].name)},
                          {"state_errors", state_errors},
                          {"max_path_violation", Number(v.max_path_violation)},
                          {"max_interpolation_overshoot", Number(v.max_interpolation_overshoot)},
                          {"max_boundary_violation", Number(v.max_boundary_violation)},
                          {"propagated_final_state", propagated},
                          {"complete", v.complete},
                          {"samples", v.samples}};
  json["parameters"] = report::ParametersJson(outcome.problem().parameters());
  json["derived"] = report::DerivedJson(outcome.derived());
  // Only with refinement (--mesh-tol): the final mesh and every solve of the loop.
  if (!outcome.mesh_history().empty()) {
    const MeshIteration& last = outcome.mesh_history().back();
    const MeshIteration& kept = outcome.mesh_history()[outcome.kept_iteration()];
    json["mesh"] = {{"iterations", last.iteration},
                    {"kept_iteration", kept.iteration},
                    {"intervals", kept.intervals},
                    {"nodes", kept.nodes},
                    {"estimated_error", Number(kept.estimated_error)},
                    {"tolerance", outcome.options().refinement->tolerance},
                    {"converged", kept.estimated_error < outcome.options().refinement->tolerance},
                    {"solver_iterations", kept.solver_iterations},
                    {"note", outcome.refinement_note()},
                    {"total_s", outcome.times().refinement}};
    nlohmann::json history = nlohmann::json::array();
    for (const MeshIteration& step : outcome.mesh_history()) {
      history.push_back({{"iteration", step.iteration},
                         {"intervals", step.intervals},
                         {"nodes", step.nodes},
                         {"estimated_error", Number(step.estimated_error)},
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

void PrintSummary(const SolveResult& outcome, std::ostream& out) {
  const solvers::SolverResult& result = outcome.solver_result();
  const PhaseSetup& setup = outcome.problem().setup();
  out << std::setprecision(10);
  const transcriptions::Mesh& mesh = outcome.mesh();
  out << outcome.problem().name() << " | " << outcome.options().transcription->specification() << ", "
      << mesh.intervals() << " intervals";
  if (!mesh.degrees.empty() && outcome.mesh_history().empty()) {
    out << " x " << outcome.options().nodes << " nodes";
  }
  out << " | " << outcome.options().solver->name() << "\n";
  out << "  verdict     " << (outcome.verdict().verified ? "verified: " : "UNVERIFIED: ")
      << outcome.verdict().reason << "\n";
  out << "  status      " << solvers::ToString(result.status) << " after "
      << outcome.total_iterations() << " iterations"
      << (result.message.empty() ? "" : " (" + result.message + ")") << "\n";
  report::PrintObjective(out, result.objective, outcome.objective_minimised(),
                         outcome.options().solver->name(), setup.reference);
  out << std::setprecision(3);
  const VerificationReport& v = outcome.verification();
  out << "  verified    state error " << v.max_relative_state_error;
  if (!v.state_errors.empty()) {
    const StateError& worst = v.state_errors[v.worst_state];
    out << " (" << worst.name << " at t = " << worst.time << ")";
  }
  out << ", path violation at the nodes " << v.max_path_violation
      << ", interpolation overshoot " << v.max_interpolation_overshoot
      << ", boundary violation " << v.max_boundary_violation << " (" << v.integrator << ")\n";
  out << "  NLP         " << outcome.nlp().num_variables() << " variables, "
      << outcome.nlp().num_constraints() << " constraints, max violation "
      << result.max_constraint_violation << " (scaled), "
      << outcome.max_violation_problem_units() << " (problem units)\n";
  const double warm_seconds = outcome.times().warm_start;
  if (outcome.warm_start_result()) {
    out << "  warm start  ceres: "
        << solvers::ToString(outcome.warm_start_result()->status) << " after "
        << outcome.warm_start_result()->iterations << " iterations, violation "
        << outcome.warm_start_result()->max_constraint_violation << ", " << warm_seconds << " s\n";
  }
  out << "  time        " << outcome.times().transcription + warm_seconds + result.times.total
      << " s (setup " << outcome.times().transcription + warm_seconds + result.times.setup
      << ", evaluation "
      << result.times.evaluation << ", solver " << result.times.solver << ")\n";
  if (!outcome.mesh_history().empty()) {
    const MeshIteration& last = outcome.mesh_history().back();
    const MeshIteration& kept = outcome.mesh_history()[outcome.kept_iteration()];
    out << "  mesh        " << last.iteration << " refinements, kept mesh " << kept.iteration
        << ": " << kept.intervals << " intervals, " << kept.nodes << " nodes, estimated error "
        << kept.estimated_error << " (tolerance " << outcome.options().refinement->tolerance
        << "), " << outcome.times().refinement << " s in all; " << outcome.refinement_note()
        << "\n";
  }
  for (const auto& d : outcome.derived()) {
    out << "  " << d.name << " = " << std::setprecision(10) << d.value << "\n";
  }
}

void WriteOutputs(const SolveResult& outcome, const std::string& directory) {
  const PhaseSetup& setup = outcome.problem().setup();
  const NodeValues& nodes = outcome.trajectory().nodes;
  const bool costates = nodes.costates.rows() > 0;
  report::WriteSolutionFiles(directory, [&](std::ostream& csv) {
    csv << "t";
    for (const auto& name : setup.state_names) csv << "," << name;
    for (const auto& name : setup.control_names) csv << "," << name;
    for (const auto& name : setup.state_names) csv << (costates ? ",lambda_" + name : "");
    csv << "\n";
    for (size_t j = 0; j < nodes.times.size(); ++j) {
      csv << nodes.times[j];
      for (int i = 0; i < nodes.states.cols(); ++i) csv << "," << nodes.states(j, i);
      for (int i = 0; i < nodes.controls.cols(); ++i) csv << "," << nodes.controls(j, i);
      for (int i = 0; costates && i < nodes.costates.cols(); ++i) {
        csv << "," << nodes.costates(j, i);
      }
      csv << "\n";
    }
  }, ToJson(outcome));
}

}  // namespace ocplab
