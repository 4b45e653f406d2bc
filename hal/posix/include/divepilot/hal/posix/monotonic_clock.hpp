#pragma once

#include "divepilot/hal/clock.hpp"

namespace divepilot::hal::posix {

// CLOCK_MONOTONIC: immune to NTP steps and settimeofday, the clock a fixed-rate cycle needs.
// sleep_until uses clock_nanosleep(TIMER_ABSTIME) so periods do not accumulate drift.
class MonotonicClock final : public Clock {
 public:
  [[nodiscard]] Nanoseconds now() const noexcept override;
  void sleep_until(Nanoseconds deadline) noexcept override;
};

}  // namespace divepilot::hal::posix
