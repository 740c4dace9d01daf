#pragma once
// Private: what a search may spend: a deadline, a node budget and the caller's interrupt.

#include <atomic>
#include <chrono>

namespace iastudio {

using SolveClock = std::chrono::steady_clock;

struct SearchLimits {
  SolveClock::time_point deadline = SolveClock::time_point::max();
  long nodes = 1'000'000;                        ///< branch-and-bound nodes at most
  const std::atomic<bool>* interrupt = nullptr;  ///< set by another thread: stop now

  [[nodiscard]] bool stop() const {
    return (interrupt && interrupt->load(std::memory_order_relaxed)) ||
           SolveClock::now() > deadline;
  }
};

}  // namespace iastudio
