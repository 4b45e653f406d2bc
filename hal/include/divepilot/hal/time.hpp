#pragma once

#include <chrono>

namespace divepilot::hal {

// All HAL times are nanoseconds since the epoch of the Clock that produced them (CLOCK_MONOTONIC on
// the vehicle, simulated time in lockstep). A plain duration, not a time_point, so the firmware can
// do arithmetic on it without knowing which clock runs.
using Nanoseconds = std::chrono::nanoseconds;

/// Seconds from a configuration file as a HAL duration (start-up code; rounds toward zero).
[[nodiscard]] inline Nanoseconds from_seconds(double seconds) noexcept {
  return std::chrono::duration_cast<Nanoseconds>(std::chrono::duration<double>(seconds));
}

}  // namespace divepilot::hal
