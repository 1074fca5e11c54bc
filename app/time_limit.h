// The whole-command time limit of `ocplab solve --max-seconds S`.  The library stops by
// itself (SolveOptions::deadline: between NLP builds, at every Ipopt iteration, in the
// verification); what cannot stop in time, such as one MUMPS factorisation of a dense
// pseudospectral block that takes minutes, is covered by this watchdog: when the command
// owns its process and is still running at S + max(0.2 s, 2 % S), it writes the command's
// time-limit outcome (one JSON object with --json) and ends the process with exit code 1.
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace ocplab::cli {

class Watchdog {
 public:
  /// Starts watching: `expire` runs on the watchdog's thread at `deadline` unless Disarm()
  /// came first; it must end the process.
  Watchdog(std::chrono::steady_clock::time_point deadline, std::function<void()> expire);
  ~Watchdog();
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

  /// Stops the watch before the command writes its results.  If the watchdog has already
  /// fired, this never returns (the process is ending).
  void Disarm();

 private:
  std::mutex mutex_;
  std::condition_variable wake_;
  bool disarmed_ = false;
  bool fired_ = false;
  std::thread thread_;
};

/// The instant the watchdog of a command started at `start` with limit `seconds` fires.
std::chrono::steady_clock::time_point WatchdogDeadline(std::chrono::steady_clock::time_point start,
                                                       double seconds);

}  // namespace ocplab::cli
