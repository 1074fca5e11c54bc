// The LEO reproduction's solves as a run of independent tasks, kept one file per finished
// solve so that a run stopped (Ctrl-C, a killed job) continues where it stopped.  The run's
// directory holds tasks.json (the tasks, with the options that shape a solve: solver, its
// options, the verification tolerance) and, for each finished task i, result-<i>.json: the
// result's exact JSON form (papers/leo_case_json.h), written whole, then renamed.  Results
// are read back by index, so they do not depend on who solved what, or in which order: in
// this process one after another, in worker processes of the same program
// (runs/case_pool.h), or over MPI ranks (task k of those left, longest first, to rank
// k mod N; rank 0 reads them all once every rank has finished).  A task whose worker is lost
// twice (or whose result cannot be read) gets the status `worker_lost`: not verified, its
// values NaN, the reason in its verdict; it has no result file, so a resumed run solves it.
#pragma once

#include <atomic>
#include <ostream>
#include <string>
#include <vector>

#include "ocplab/runs/mpi_world.h"
#include "ocplab/benchmarks/paper_reproduction.h"
#include "ocplab/papers/leo_reproduction.h"

namespace ocplab::papers {

/// Where and by whom the solves of a run are made.
struct LeoRunSettings {
  /// jobs 1: in this process (or, under MPI, in each rank's process).
  runs::WorkerProcesses workers;
  /// The run's files; empty: none for a serial run, else a fresh directory under the
  /// system's temporary directory, removed at the end (also when the run stops).
  std::string directory;
  /// Continue the run of `directory`: its tasks.json must record the same tasks and
  /// options; only the tasks without a result file are solved.
  bool resume = false;
  /// When it becomes true no further task starts; the running ones finish and are kept,
  /// and the runner throws runs::RunInterrupted.
  const std::atomic<bool>* stop = nullptr;
  runs::MpiWorld world;
  /// Cases asked for by name: each must be the case of one of the tasks (checked before
  /// any solve; InvalidInput for `--cases` otherwise).
  std::vector<LeoCase> cases;
  std::ostream* progress = nullptr;  ///< When not null: a line on the results kept.
};

/// A LeoReproductionOptions::runner for `settings`.  Throws InvalidInput before any solve
/// for a resumed directory of another run (field --resume) or a case of `settings.cases`
/// that no task has; OutputError when the run's files cannot be written.
LeoCaseRunner LeoJournalRunner(const LeoRunSettings& settings);

/// LeoJournalRunner over `workers` in a temporary directory.
LeoCaseRunner LeoWorkerRunner(const runs::WorkerProcesses& workers);

/// The worker's side (PaperEntry::serve): solves the tasks of RUN_DIRECTORY/tasks.json whose
/// indices arrive on descriptor 3 (runs::ServeCases); returns 0.  Throws OutputError when
/// tasks.json cannot be read.
int ServeLeoTasks(const std::string& run_directory, const std::string& worker);

/// A case in the command line's form ALTITUDE_KM:SOLAR:PERIOD_DAYS:STRATEGY, e.g.
/// 450:max:1.03:cycle; throws InvalidInput (field --cases) for another text.
LeoCase ParseLeoCase(const std::string& text);

/// PaperEntry::check_cases: ParseLeoCase of each.
void CheckLeoCases(const std::vector<std::string>& cases);

/// PaperEntry::run_finished: RUN_DIRECTORY/tasks.json is readable and every task of it has
/// its result file.
bool LeoRunFinished(const std::string& run_directory);

/// The registry entry (PaperEntry::reproduce): ReproduceLeoAltitude (with the figure cases
/// when writing) on LeoJournalRunner: its run in options.run_directory,
/// resumed, stopped, shared over MPI ranks and restricted to options.cases as asked (then
/// without the cross-check by other transcriptions); the figures written by rank 0.
bench::PaperReproduction ReproduceLeoPaper(const bench::PaperRunOptions& options);

}  // namespace ocplab::papers
