// `ocplab reproduce leo-altitude`: Tables 4-7 of Park, Park, Kim, Choi (2008), "Fuel
// optimization for low Earth orbit maintenance", JASS 25(2), recomputed with the
// `leo-altitude` problem (problems/leo/leo_altitude.h) through the solve pipeline
// (ocplab::Solve), each beside the paper's value with the relative difference and the
// verification of the solution it comes from (re-propagation of the optimal control).
//
// Mesh: lgr (or any pseudospectral transcription) with segments = ceil(revolutions x
// per_revolution) intervals of `nodes` nodes, so that the once-per-revolution
// oscillation of the state is resolved; the T = Drag baseline is the exact circular orbit
// and takes a small mesh.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "ocplab/benchmarks/paper_reproduction.h"
#include "ocplab/core/problem.h"
#include "ocplab/core/trajectory.h"
#include "ocplab/papers/paper_registry.h"
#include "ocplab/solve/verdict.h"
#include "ocplab/solvers/solver.h"

namespace ocplab::papers {

/// One solve of the paper: reference altitude, solar level, cycle length and strategy.
struct LeoCase {
  double altitude_km = 450.0;
  std::string solar = "max";
  double period_days = 1.03;
  std::string strategy = "cycle";  ///< "cycle" or "t-equals-drag".
};

/// The verification of a LEO solution as the solve reports it (core/verification.h, the
/// re-propagation of the control by RKF78): the radius (or mean radius) state's error
/// relative to its largest value and in metres, the fuel of the propagated cycle, and the
/// verdict on the whole solution (solve/verdict.h: every state, the constraints).
struct LeoVerification {
  double radius_relative_error = 0.0;
  double radius_error_m = 0.0;
  /// |fuel_prop - fuel| / fuel over the cycle (fuel = m(0) - m(tau)).
  double fuel_relative_error = 0.0;
  /// Path constraints and bounds at the nodes.
  double max_path_violation = 0.0;
  double max_state_error = 0.0;  ///< Every state's (the verdict's state error).
  bool verified = false;
  std::string verdict;  ///< Verdict::reason.
};

/// A transcription and its mesh density for the cycle cases of the full model:
/// pseudospectral methods take ceil(revolutions x per_revolution) intervals of `nodes`
/// points, local methods (trapezoidal, hermite-simpson) that many intervals.
struct LeoMethod {
  std::string transcription = "lgr";
  int nodes = 6;
  double per_revolution = 2.0;
  std::string guess = "circular";  ///< The model's `guess` parameter (circular, climb-coast).
};

/// The result of one case.
struct LeoCaseResult {
  LeoCase leo_case;
  std::string problem;  ///< "leo-altitude" or "leo-altitude-averaged".
  std::string transcription;
  int refinements = 0;  ///< Re-solves on a finer mesh to meet the verification tolerance.
  std::string status;
  int iterations = 0;
  int segments = 0;
  int nodes = 0;
  int variables = 0;
  int constraints = 0;
  double seconds = 0.0;  ///< Whole pipeline (transcription, solve, verification).
  double solver_seconds = 0.0;
  double evaluation_seconds = 0.0;
  LeoVerification verification;
  std::vector<DerivedValue> derived;
  Trajectory trajectory;

  /// The derived value `name` (NaN when absent).
  double Value(const std::string& name) const;
};

/// One solve of a reproduction: SolveLeoCase's case, problem and method.
struct LeoTask {
  LeoCase leo_case;
  std::string problem;  ///< "leo-altitude" or "leo-altitude-averaged".
  LeoMethod method;
};

struct LeoReproductionOptions;

/// Solves each of `tasks` as SolveLeoCase(task.leo_case, task.problem, task.method, options)
/// does, in this process or in others, calling `started(i)` before task i is solved (where
/// the runner sees it) and `done(i, result)` once per task as it finishes, in any order.
using LeoCaseRunner = std::function<void(
    const std::vector<LeoTask>& tasks, const LeoReproductionOptions& options,
    const std::function<void(size_t)>& started,
    const std::function<void(size_t, LeoCaseResult)>& done)>;

/// One row of a table: the paper's value beside ours.
struct LeoRow {
  std::string table;  ///< "4", "5", "6" or "7".
  LeoCase leo_case;
  std::string quantity;  ///< fuel_3y_kg, fuel_5y_kg, max_altitude_km, density_kg_m3,
                         ///< resolution_m, objective (the paper's fuel ratio to T = Drag).
  double paper = 0.0;
  double ours = 0.0;
  double rel_diff = 0.0;  ///< (ours - paper) / paper.
  double verification_error = 0.0;  ///< radius_relative_error of the case.
  bool verified = false;            ///< The case's verdict.
  /// derived: fuel_5y_kg (5/3 of fuel_3y_kg), resolution_m (IFOV x maximum altitude),
  /// objective (fuel_3y_kg over the analytic T = Drag fuel) and a case and quantity already
  /// printed in an earlier table; calibrated: Table 5's densities (the solar levels were
  /// fitted to them); result: the others.
  bench::RowKind kind = bench::RowKind::kResult;
  std::optional<bench::RowCause> cause;  ///< The evidence for a difference, when known.
  std::string note;
};

struct LeoReproductionOptions {
  LeoMethod method;  ///< LGR, 2 intervals of 6 points per revolution.
  std::string solver = "ipopt";
  /// Options of the solver's own for every solve (after the family defaults of
  /// solve/solver_defaults.h).  None by default: a monotone barrier from mu 1e-5 saves
  /// iterations on some 10-day cycles but stops the 1.03-day LGR cycle at a local optimum
  /// with 4.8e-5 more fuel (docs/performance.md).
  std::vector<solvers::SolverOption> solver_options;
  /// The verdict's tolerance (solve/verdict.h): a cycle solution that is not verified is
  /// solved again on a mesh 1.5 times finer, at most twice, from the model's guess
  /// (SolveLeoCase says why not from the coarser solution).
  double verification_tolerance = kDefaultVerificationTolerance;
  /// Set: passed to every solve (SolverOptions::progress).
  std::function<void(const solvers::SolverProgress&)> solver_progress;
  /// The case solved again by other transcriptions, whose fuel must agree with `method`'s.
  LeoCase cross_check_case{450.0, "max", 1.03, "cycle"};
  /// LGL from the circular guess stalls (problems/leo/leo_altitude.h): climb-coast.
  std::vector<LeoMethod> cross_check_methods = {{"lgl", 8, 1.0, "climb-coast"},
                                                {"hermite-simpson", 0, 10.0, "circular"}};
  /// Also solve every cycle case with the orbit-averaged model and report it in `cases`.
  bool averaged_comparison = true;
  /// Also solve the Fig. 13 cases the tables do not print (475 and 500 km at solar min).
  bool figure_cases = false;
  /// Set: only these of the cases above are solved, and only their rows built (a short
  /// run); unset: every case.
  std::optional<std::vector<LeoCase>> only_cases;
  /// How the tasks are solved; empty: SolveLeoCase in this process, one after another.
  LeoCaseRunner runner;
};

/// Solves one case of `problem` ("leo-altitude" or "leo-altitude-averaged") with `method`
/// and options.solver, and verifies it; a full-model cycle that is not verified at
/// options.verification_tolerance is solved again on a mesh 1.5 times finer (at most twice;
/// `refinements` says how often). `seconds` is the time of all its solves.
LeoCaseResult SolveLeoCase(const LeoCase& leo_case, const std::string& problem,
                           LeoMethod method, const LeoReproductionOptions& options);

struct LeoReproduction {
  std::vector<LeoRow> rows;
  std::vector<LeoCaseResult> cases;
  std::vector<LeoCaseResult> averaged;  ///< Orbit-averaged solutions of the cycle cases.
  /// cross_check_case by options.method, then by each of the cross_check_methods.
  std::vector<LeoCaseResult> cross_check;
  double seconds = 0.0;
};

/// Solves every case of Tables 4-7 (each once; each cycle case also by the orbit-averaged
/// model; the cross-check) by options.runner when set, and builds the rows; writes one
/// progress line per finished solve (done / total) to `progress` if not null.
LeoReproduction ReproduceLeoAltitude(const LeoReproductionOptions& options = {},
                                     std::ostream* progress = nullptr);

/// The rows in the common reproduction form; the solved cases under "cases" and "averaged".
bench::PaperReproduction ToPaperReproduction(const LeoReproduction& reproduction);

/// Writes DIR/leo_cases.csv, the trajectories of the figure cases (DIR/fig<N>.csv) and, when
/// gnuplot is on the PATH, DIR/fig5.png ... fig13.png (the tables are written by the
/// reproduce command for every paper).
void WriteLeoReproduction(const LeoReproduction& reproduction, const std::string& directory);

}  // namespace ocplab::papers
