// How a multi-phase solve is shown: the JSON object of `ocplab solve --json`, the readable
// summary and the `--out` files, alike in form to a single-phase solve's (solve/solve_report.h).
//
// JSON: the single-phase fields (problem, transcription, solver, nodes, segments, hessian,
// status, message, objective, objective_minimised, reference, iterations, warm_start, time_s,
// nlp, max_constraint_violation, verification, parameters, derived) for the whole problem,
// with `transcription` the phases' specifications joined by ',' where they differ, and:
//   verdict   {verified, reason, tolerance}
//   phases    [{name, transcription, intervals, degrees, nodes, t0, tf, nlp {variables,
//              constraints}, verification {max_relative_state_error, max_path_violation,
//              max_boundary_violation, samples}, derived, estimated_error}]
//   linkages  [{name, from (null for a start from a given state), to, junction_error, violation}]
//   jumps     [{name, linkage, components, value, norm}]
//   statics   {name: value}
// and with refinement `mesh` and `mesh_history` (intervals and estimated errors per phase).
// trajectory.csv has a first column `phase` (the phase's name) and the union of the phases'
// state, control and costate columns (empty where a phase has no such column).
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "ocplab/solve/multiphase_solve.h"

namespace ocplab {

/// The JSON object (header comment).
nlohmann::json ToJson(const MultiPhaseSolveResult& outcome);

/// A few lines for a person: status, verdict, objective beside the reference, each phase,
/// linkage and jump, times.
void PrintSummary(const MultiPhaseSolveResult& outcome, std::ostream& out);

/// Writes DIR/trajectory.csv (phase, t, states, controls, costates at the nodes) and
/// DIR/solution.json; throws InvalidInput (field "--out") when DIR cannot be written.
void WriteOutputs(const MultiPhaseSolveResult& outcome, const std::string& directory);

}  // namespace ocplab
