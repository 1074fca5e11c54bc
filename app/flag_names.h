// The library's errors in the command line's words: the library names what a caller set by its
// C++ member ("SolverOptions::tolerance", "parameter l"); the command line adds the flag that
// sets it ("--tol (SolverOptions::tolerance)", "--set l"), in the field and wherever the allowed
// values name a member.
#pragma once

#include <string>

#include "ocplab/core/error.h"

namespace ocplab::cli {

/// The one-line message of `error` with the command line's flags.
std::string CommandLineMessage(const InvalidInput& error);

}  // namespace ocplab::cli
