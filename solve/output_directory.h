// The `--out` directory of every command, checked before any work: it is created (with its
// parents) and a probe file is written, flushed and removed in it, so that a path that is a
// file, a device (/dev/full), read-only or on a full disk is refused at once instead of after
// the solves.
#pragma once

#include <string>

namespace ocplab {

/// Creates `directory` if needed and checks that a file can be written in it; throws
/// InvalidInput(field, directory, ...) saying why not.
void PrepareOutputDirectory(const std::string& field, const std::string& directory);

}  // namespace ocplab
