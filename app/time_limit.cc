#include "ocplab/app/time_limit.h"

#include <algorithm>

namespace ocplab::cli {

Watchdog::Watchdog(std::chrono::steady_clock::time_point deadline, std::function<void()> expire)
    : thread_([this, deadline, expire = std::move(expire)] {
        std::unique_lock lock(mutex_);
        if (wake_.wait_until(lock, deadline, [this] { return disarmed_; })) return;
        fired_ = true;
        lock.unlock();
        expire();
      }) {}

Watchdog::~Watchdog() {
  Disarm();
  thread_.join();
}

void Watchdog::Disarm() {
  std::unique_lock lock(mutex_);
  if (fired_) {
    lock.unlock();
    for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));  // the process is ending
  }
  disarmed_ = true;
  wake_.notify_all();
}

std::chrono::steady_clock::time_point WatchdogDeadline(std::chrono::steady_clock::time_point start,
                                                       double seconds) {
  const double grace = std::max(0.2, 0.02 * seconds);
  return start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                     std::chrono::duration<double>(seconds + grace));
}

}  // namespace ocplab::cli
