// Ctrl-C for the commands that run many independent cases (`sweep`, `reproduce`): while an
// InterruptGuard lives, SIGINT only sets a flag; the command stops starting cases, lets the
// running ones finish (they are kept in its journal) and exits with kExitInterrupted.
#pragma once

#include <atomic>

namespace ocplab::cli {

/// Exit code of a command stopped by SIGINT (the shell's 128 + 2); the finished cases are
/// kept and `--resume` continues.
inline constexpr int kExitInterrupted = 130;

/// SIGINT sets the flag while the guard lives, in a process the command owns (`install`);
/// the flag is cleared when the guard is made.
class InterruptGuard {
 public:
  explicit InterruptGuard(bool install);
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  /// The flag SIGINT sets (for runs::CasePoolOptions::stop and the like).
  const std::atomic<bool>* flag() const;
  /// Whether SIGINT arrived since the guard was made.
  bool interrupted() const { return flag()->load(); }

 private:
  bool installed_;
  void (*previous_)(int) = nullptr;
};

}  // namespace ocplab::cli
