// Independent cases run in worker processes of the same program (Ipopt with MUMPS is not
// thread-safe, so a process is the unit of parallelism).  Each worker is started with
// fork/exec and an argument vector (never a shell) and serves cases one at a time: the parent
// writes a case index on the worker's descriptor 3, the worker runs the case (journaling its
// row itself, runs/sweep_journal.h) and answers "INDEX CODE" on descriptor 4.  The parent
// hands the next case to whichever worker is free, so the order of completion varies but
// every case runs exactly once; a worker that dies (a crash, SIGKILL) loses only the case it
// held, which is given once more to a fresh worker and reported lost after a second loss.
// Workers ignore SIGINT and die with the parent (PR_SET_PDEATHSIG).
#pragma once

#include <atomic>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ocplab::runs {

/// Thrown by a run stopped (CasePoolOptions::stop) before every case finished; what it
/// finished is kept for a resumed run.
class RunInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CasePoolOptions {
  std::string program = "/proc/self/exe";  ///< The worker program.
  /// The worker's arguments after the program name; "--worker ID" is appended (ID counts
  /// the workers started, from 1).
  std::vector<std::string> arguments;
  int jobs = 1;  ///< Workers at once.
  /// When it becomes true no further case is started; running cases finish.
  const std::atomic<bool>* stop = nullptr;
};

/// Worker processes for a command's independent cases: how many, and how the program is
/// started to serve the cases of a run whose files are in a given directory.
struct WorkerProcesses {
  int jobs = 1;  ///< Workers at once; 1: every case in this process, one after another.
  std::string program = "/proc/self/exe";  ///< The worker program.
  /// The program's arguments (before the "--worker ID" the pool appends) that make it serve
  /// the cases of the run whose files are in the given directory.
  std::function<std::vector<std::string>(const std::string& run_directory)> arguments;
};

/// A fresh directory under the system's temporary directory (PREFIX-XXXXXX) for the files of
/// one run, removed with everything in it at the end; throws OutputError.
class RunDirectory {
 public:
  explicit RunDirectory(const std::string& prefix);
  ~RunDirectory();
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// Writes `text` to `path` whole (a temporary file beside it, renamed over it), so that a
/// reader never sees part of it; false when it fails.
bool WriteWholeFile(const std::string& path, const std::string& text);

/// Runs `indices` on the workers; `done(index, code)` when a worker reported the case
/// finished with the code its `run` returned,
/// `lost(index, reason)` when it was lost twice.  Returns when every case is done or lost,
/// or when `stop` is set and the running cases have finished.
void RunCasePool(const CasePoolOptions& options, const std::vector<int>& indices,
                 const std::function<void(int, int)>& done,
                 const std::function<void(int, const std::string&)>& lost);

/// The worker's side: reads case indices from descriptor 3 until it closes, calls
/// `run(index)` for each and then answers "INDEX CODE" (the code `run` returned) on
/// descriptor 4.
void ServeCases(const std::function<int(int)>& run);

}  // namespace ocplab::runs
