// Solve(problem, options): transcribe every phase, (warm start,) solve, recover the
// trajectories, verify the solution and judge it and, with mesh refinement, refine every phase
// whose estimated error exceeds the tolerance and solve again from the previous solution.  The
// one solve loop of ocplab, for a problem of one phase or many (a single-phase Problem or model
// is solved as the one-phase problem of core/multiphase_problem.h, OnePhaseProblem); the
// command line, the benchmarks, the paper reproductions and the Python module all call it.
//
//   ocplab::SolveOptions options;                       // Hermite-Simpson, 100 intervals, Ipopt
//   options.transcription = ocplab::transcriptions::MakeTranscription("lgr");
//   options.intervals = 4;  options.points_per_interval = 8;
//   const ocplab::SolveResult result = ocplab::Solve(MyModel{}, options);
//   result.objective(); result.trajectory(); result.verification(); result.verdict();
//
//   options.phases = {{lgr, 10, 2}, {}, {}, {hermite_simpson, 40}};   // or empty: all alike
//   const ocplab::SolveResult launch = ocplab::Solve(multi_phase_problem, options);
//   launch.phases()[k].trajectory; launch.verification().linkages;
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ocplab/core/autodiff_problem.h"
#include "ocplab/core/model.h"
#include "ocplab/core/multiphase_problem.h"
#include "ocplab/core/parameters.h"
#include "ocplab/core/problem.h"
#include "ocplab/solve/solve_options.h"
#include "ocplab/solve/solve_result.h"
#include "ocplab/solve/trajectory_guess.h"
#include "ocplab/transcriptions/nlp_size.h"

namespace ocplab {

/// Solves `problem` as `options` say and judges the solution (SolveResult::verdict()).
/// Invalid options and a mesh whose NLP would not fit in memory throw InvalidInput before any
/// work (SolveOptions::Validate); a solver failure is a status in the result, never an
/// exception.  With refinement the loop stops when every phase's max e_k < tolerance, after
/// max_iterations mesh updates, when a solve does not converge, at the deadline, or when the
/// next mesh of a phase would exceed max_intervals; the result is the latest verified solve,
/// else the converged one with the least verification error, else the failed one, so that
/// refinement never makes a solution worse (SolveResult::refinement_note() says which was kept
/// and why the loop ended).
SolveResult Solve(std::shared_ptr<const MultiPhaseProblem> problem,
                  const SolveOptions& options = {});
/// Solves the one-phase problem of `problem` (OnePhaseProblem).
SolveResult Solve(std::shared_ptr<const Problem> problem, const SolveOptions& options = {});

/// Throws InvalidInput (field "mesh", value `mesh`, with the estimate) when an NLP of `size`
/// would not fit in options.memory_limit_bytes (0: the machine's memory).
void CheckSizeFits(const transcriptions::NlpSizeEstimate& size, const SolveOptions& options,
                   const std::string& mesh);

/// The same check for the NLP of `phases` (one per phase of `problem`): the sum of the phases'
/// estimates (transcriptions/nlp_size.h), before anything is allocated; Solve checks every
/// mesh of its loop so.
void CheckMeshesFit(const MultiPhaseProblem& problem, const SolveOptions& options,
                    const std::vector<transcriptions::PhaseTranscription>& phases);

/// The problem of model M (automatic differentiation, core/autodiff_problem.h) under `name`,
/// with `values` reported as its parameters.
template <Model M>
std::shared_ptr<const Problem> MakeProblem(M model, std::string name = "model",
                                           ParameterValues values = ParameterValues({})) {
  return std::make_shared<AutoDiffProblem<M>>(std::move(name), std::move(model),
                                              std::move(values));
}

/// Solves model M directly (no registry needed).
template <Model M>
SolveResult Solve(M model, const SolveOptions& options = {}, std::string name = "model") {
  return Solve(MakeProblem(std::move(model), std::move(name)), options);
}

}  // namespace ocplab
