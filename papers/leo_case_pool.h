// The LEO reproduction's solves in worker processes of the same program
// (benchmarks/case_pool.h).  The parent writes the tasks, with the options that shape a
// solve (solver, its options, the verification tolerance), to RUN/tasks.json; a worker
// solves task i with SolveLeoCase, exactly as the serial reproduction does in process, and
// writes the result's exact JSON form (papers/leo_case_json.h) to RUN/result-<i>.json
// (written whole, then renamed) before it answers; the parent reads it back by index, so
// the results do not depend on which worker solved what, or in which order.  A task whose
// worker is lost twice (or whose result cannot be read) gets the status `worker_lost`: not
// verified, its values NaN, the reason in its verdict.
#pragma once

#include <string>

#include "ocplab/benchmarks/paper_reproduction.h"
#include "ocplab/papers/leo_reproduction.h"

namespace ocplab::papers {

/// A LeoReproductionOptions::runner over `workers` (workers.jobs processes at once); its run
/// files live in a fresh directory under the system's temporary directory, removed at the end.
LeoCaseRunner LeoWorkerRunner(const bench::WorkerProcesses& workers);

/// The worker's side (PaperEntry::serve): solves the tasks of RUN_DIRECTORY/tasks.json whose
/// indices arrive on descriptor 3 (bench::ServeCases); returns 0.  Throws OutputError when
/// tasks.json cannot be read.
int ServeLeoTasks(const std::string& run_directory, const std::string& worker);

}  // namespace ocplab::papers
