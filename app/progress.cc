#include "ocplab/app/progress.h"

#include <cstdio>

#include "ocplab/core/seconds_since.h"

namespace ocplab::cli {

Progress::Progress(std::ostream* err) : err_(err), start_(std::chrono::steady_clock::now()) {}

void Progress::Line(const std::string& text) const {
  if (!err_) return;
  const double seconds = SecondsSince(start_);
  char stamp[32];
  std::snprintf(stamp, sizeof stamp, "[%.1f s] ", seconds);
  *err_ << stamp << text << "\n" << std::flush;
}

std::function<void(const solvers::SolverProgress&)> Progress::SolverCallback(double every) const {
  if (!err_) return {};
  auto next = std::make_shared<double>(every);
  const Progress copy = *this;
  return [copy, next, every](const solvers::SolverProgress& state) {
    if (state.iteration == 0) *next = every;  // a new solve
    if (state.seconds < *next) return;
    *next = state.seconds + every;
    char text[160];
    std::snprintf(text, sizeof text,
                  "  solver iteration %d, infeasibility %.3g, objective %.10g, %.1f s",
                  state.iteration, state.infeasibility, state.objective, state.seconds);
    copy.Line(text);
  };
}

}  // namespace ocplab::cli
