// How a solve is shown: the JSON object of `ocplab solve --json`, the readable summary, and
// the trajectory CSV of `--out`; the same for every caller of ocplab::Solve.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "ocplab/solve/solve_result.h"

namespace ocplab {

/// The per-state errors of `report` as the JSON array of "verification.state_errors": state,
/// error, absolute_error, time, scale.
nlohmann::json StateErrorsJson(const VerificationReport& report);

/// problem, transcription, solver, nodes, status, message, verdict, objective, reference,
/// iterations (every solve's), time_s, nlp, max_constraint_violation_scaled and
/// _problem_units, verification (with state_errors), parameters, derived; with refinement
/// mesh and mesh_history.  No NaN or infinity: such numbers are null.
nlohmann::json ToJson(const SolveResult& outcome);

/// A few lines for a person: status, objective beside the reference, verification, times.
void PrintSummary(const SolveResult& outcome, std::ostream& out);

/// Writes DIR/trajectory.csv (t, states, controls at the nodes) and DIR/solution.json.
void WriteOutputs(const SolveResult& outcome, const std::string& directory);

}  // namespace ocplab
