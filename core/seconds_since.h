// Elapsed wall time on the steady clock, in seconds: the unit of every time in ocplab's
// reports.
#pragma once

#include <chrono>

namespace ocplab {

/// Seconds of steady-clock time from `start` to now.
inline double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace ocplab
