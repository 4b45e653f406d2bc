#pragma once

#include "divepilot/hal/time.hpp"

namespace divepilot::hal {

// The cycle's only notion of time. Back ends: posix::MonotonicClock (vehicle, real-time SIL) and
// memory::LockstepClock (simulated time that jumps when the cycle waits).
class Clock {
 public:
  Clock() = default;
  Clock(const Clock&) = delete;
  Clock& operator=(const Clock&) = delete;
  virtual ~Clock() = default;

  [[nodiscard]] virtual Nanoseconds now() const noexcept = 0;
  // Returns at or after `deadline`; a deadline in the past returns at once (an overrun the caller
  // counts). Absolute, so a late cycle does not push every later cycle back.
  virtual void sleep_until(Nanoseconds deadline) noexcept = 0;
};

}  // namespace divepilot::hal
