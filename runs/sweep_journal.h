// The journal of a sweep: every finished case is one line `{"index": I, "row": ROW}` appended
// to a file journal-<worker>.jsonl of the sweep's directory and written to the kernel before
// the next case starts, so that a process killed at any moment loses at most the case it was
// solving (a torn last line is ignored when read back).  Each worker writes its own shard (no
// shared writer, no file per case); the merge reads every shard and orders the rows by case
// index, so the merged results do not depend on how the cases were distributed.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "ocplab/runs/sweep.h"

namespace ocplab::runs {

/// Appends the lines of one worker's shard.
class JournalWriter {
 public:
  /// Opens (creating) DIRECTORY/journal-<worker>.jsonl for appending, ending a torn last
  /// line; throws OutputError.
  JournalWriter(const std::string& directory, const std::string& worker);
  ~JournalWriter();
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;

  /// Writes the case's line with one write(2); throws OutputError when it is not all written.
  void Append(int index, const SweepRow& row);

 private:
  std::string path_;
  int fd_ = -1;
};

/// Whether DIRECTORY holds journal shards.
bool HasJournal(const std::string& directory);

/// The rows of every shard of DIRECTORY by case index.  A line that does not parse (a torn
/// last line) is skipped; of several rows of one case the first that is not `worker_lost`
/// is kept (shards read in name order).
std::map<int, SweepRow> ReadJournal(const std::string& directory);

/// Writes DIRECTORY/results.json ({"problem", "cases", "rows"}, rows in index order, each
/// with its "index") and DIRECTORY/results.csv (one line per row: index, the case's
/// parameters, then the scalar fields of status, verdict, objective, iterations, derived,
/// time_s, nlp and verification, as dotted column names); throws OutputError.
void WriteSweepResults(const std::string& directory, const std::string& problem, int cases,
                       const std::map<int, SweepRow>& rows);

}  // namespace ocplab::runs
