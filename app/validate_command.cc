#include "ocplab/app/validate_command.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "ocplab/solve/multiphase_report.h"
#include "ocplab/solve/multiphase_solve.h"
#include "ocplab/solve/solve.h"
#include "ocplab/solve/solve_report.h"
#include "ocplab/solvers/registry.h"
#include "ocplab/transcriptions/registry.h"

namespace ocplab::cli {

int RunValidate(const ProblemRegistry& registry, const ValidateRequest& request,
                std::ostream& out) {
  SolveOptions options;
  options.transcription = transcriptions::MakeTranscription(request.transcription);
  options.nodes = request.nodes;
  options.solver = solvers::MakeSolver(request.solver);
  options.solver_options = request.options;
  options.Validate();
  nlohmann::json rows = nlohmann::json::array();
  std::ostringstream table;
  table << "| problem | status | objective | reference | relative error | verification error "
           "| time (s) | reference source |\n|---|---|---|---|---|---|---|---|\n";
  bool all_succeeded = true;
  for (const auto& entry : registry.entries()) {
    nlohmann::json json;
    bool succeeded = false;
    const std::string directory =
        (std::filesystem::path(request.out_directory) / entry.name).string();
    if (entry.multiphase()) {  // every phase with the same method and mesh size
      std::shared_ptr<const MultiPhaseProblem> problem = entry.MakeMultiPhase();
      if (!problem->reference) continue;
      MultiPhaseSolveOptions multiphase;
      multiphase.solve = options;
      const MultiPhaseSolveResult outcome = SolveMultiPhase(std::move(problem), multiphase);
      json = ToJson(outcome);
      succeeded = solvers::IsSuccess(outcome.status());
      if (!request.out_directory.empty()) WriteOutputs(outcome, directory);
    } else {
      std::shared_ptr<const Problem> problem = entry.Make();
      if (!problem->setup().reference) continue;  // nothing to validate against
      const SolveResult outcome = Solve(std::move(problem), options);
      json = ToJson(outcome);
      succeeded = solvers::IsSuccess(outcome.status());
      if (!request.out_directory.empty()) WriteOutputs(outcome, directory);
    }
    rows.push_back(json);
    all_succeeded = all_succeeded && succeeded;
    const nlohmann::json& reference = json["reference"];
    // A number of the JSON (null for NaN), NaN when absent.
    const auto number = [](const nlohmann::json& value) {
      return value.is_number() ? value.get<double>() : std::nan("");
    };
    table << std::setprecision(10) << "| " << entry.name << " | " << json["status"].get<std::string>()
          << " | " << number(json["objective"]) << " | " << number(reference["objective"])
          << " | " << std::setprecision(2) << std::scientific
          << number(reference["relative_error"]) << " | "
          << number(json["verification"]["max_relative_state_error"]) << " | "
          << std::defaultfloat << std::setprecision(3) << number(json["time_s"]["total"])
          << " | " << reference["source"].get<std::string>() << " |\n";
  }
  if (request.json) {
    out << nlohmann::json{{"validation", rows}}.dump(2) << "\n";
  } else {
    out << "Validation problems, " << request.transcription << " with " << request.nodes
        << " intervals, " << request.solver << ":\n\n"
        << table.str();
  }
  if (!request.out_directory.empty()) {
    std::ofstream(std::filesystem::path(request.out_directory) / "validation.md") << table.str();
    std::ofstream(std::filesystem::path(request.out_directory) / "validation.json")
        << nlohmann::json{{"validation", rows}}.dump(2) << "\n";
  }
  return all_succeeded ? 0 : 1;
}

}  // namespace ocplab::cli
