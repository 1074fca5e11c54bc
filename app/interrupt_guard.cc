#include "ocplab/app/interrupt_guard.h"

#include <csignal>

namespace ocplab::cli {
namespace {

std::atomic<bool> sigint_seen{false};

extern "C" void OnInterrupt(int) { sigint_seen.store(true); }

}  // namespace

InterruptGuard::InterruptGuard(bool install) : installed_(install) {
  sigint_seen.store(false);
  if (installed_) previous_ = std::signal(SIGINT, OnInterrupt);
}

InterruptGuard::~InterruptGuard() {
  if (installed_) std::signal(SIGINT, previous_);
}

const std::atomic<bool>* InterruptGuard::flag() const { return &sigint_seen; }

}  // namespace ocplab::cli
