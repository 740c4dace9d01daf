#pragma once
// Private: what a search may spend: a deadline, a node budget and the caller's interrupt.

#include <atomic>
#include <chrono>
#include <cstddef>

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
  /// stop(), asked at every `step` of a search over `variables` variables: every step on large
  /// problems (a step there costs a pass over them, 1 ms and more, so the clock costs nothing),
  /// every 256th on small ones.
  [[nodiscard]] bool stopAtStep(long step, size_t variables) const {
    return (variables > kEveryStepVariables || step % 256 == 0) && stop();
  }
  static constexpr size_t kEveryStepVariables = 2000;
};

}  // namespace iastudio
