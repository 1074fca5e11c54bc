// Progress of long work on stderr (never on stdout, which carries the results): one line
// per case or run with the elapsed time, and during a solve the solver's iteration count and
// infeasibility every few seconds.  Silent with `--quiet`.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <ostream>
#include <string>

#include "ocplab/solvers/solver.h"

namespace ocplab::cli {

class Progress {
 public:
  /// Lines go to `err`; null: silent.
  explicit Progress(std::ostream* err);

  /// Writes "[T s] text" (T since construction).
  void Line(const std::string& text) const;
  /// The stream, or null when silent (for the libraries' own progress lines).
  std::ostream* stream() const { return err_; }
  /// A SolverOptions::progress callback that writes the iteration, infeasibility and
  /// objective at most once every `every` seconds of a solve, the first after `every`
  /// seconds (a short solve prints nothing).  Empty when silent.
  std::function<void(const solvers::SolverProgress&)> SolverCallback(double every = 5.0) const;

 private:
  std::ostream* err_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace ocplab::cli
