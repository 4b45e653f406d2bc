#pragma once

#include <atomic>
#include <cstdint>

#include "divepilot/hal/clock.hpp"

namespace divepilot::hal::memory {

// Simulated time for lockstep SIL and unit tests: it moves only when someone waits for it
// (sleep_until jumps to the deadline) or when the harness advances it, so a run does not depend
// on how fast the host is. Atomic so a simulator thread may read it while the cycle advances it.
class LockstepClock final : public Clock {
 public:
  explicit LockstepClock(Nanoseconds start = Nanoseconds{0}) noexcept : now_ns_{start.count()} {}

  [[nodiscard]] Nanoseconds now() const noexcept override { return Nanoseconds{now_ns_.load(std::memory_order_acquire)}; }

  // Never goes backwards: a deadline in the past returns at once, like clock_nanosleep.
  void sleep_until(Nanoseconds deadline) noexcept override { advance_to(deadline); }

  void advance_to(Nanoseconds t) noexcept {
    std::int64_t cur = now_ns_.load(std::memory_order_relaxed);
    while (t.count() > cur && !now_ns_.compare_exchange_weak(cur, t.count(), std::memory_order_acq_rel)) {
    }
  }
  void advance_by(Nanoseconds dt) noexcept { advance_to(now() + dt); }

 private:
  std::atomic<std::int64_t> now_ns_;
};

}  // namespace divepilot::hal::memory
