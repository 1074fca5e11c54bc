// Draws the figures of a report: gnuplot run on a script inside the report's directory, as
// a child process with an argument vector (posix_spawnp), so that no shell ever sees a path.
#pragma once

#include <string>

namespace ocplab::bench {

/// Runs `gnuplot SCRIPT` with DIRECTORY as its working directory, its output discarded;
/// returns whether gnuplot was found and succeeded (the data files are written either way).
bool RunGnuplot(const std::string& directory, const std::string& script);

}  // namespace ocplab::bench
