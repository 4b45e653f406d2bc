#pragma once
// Runs FlightCycle until a limit or a stop request, then performs the orderly stop. The policy
// of main() (and of divepilot-sim --bus memory, if it wants the same behaviour) in one place.

#include <cstdint>

#include "app/flight_cycle.hpp"

namespace divepilot::app {

enum class StopReason : std::uint8_t { kCycleLimit, kDuration, kRequested };

[[nodiscard]] constexpr const char* to_string(StopReason r) noexcept {
  switch (r) {
    case StopReason::kCycleLimit: return "cycle limit";
    case StopReason::kDuration: return "duration";
    case StopReason::kRequested: return "stop requested";
  }
  return "?";
}

struct LoopLimits {
  std::uint64_t max_cycles{0};  // 0: no limit
  double duration_s{0.0};       // flight-clock seconds (simulated in lockstep); 0: no limit
  // Polled once per cycle, after the cycle (e.g. app::shutdown_requested). Null: never.
  bool (*stop_requested)() noexcept {nullptr};
};

/// Cycles until a limit is reached or a stop is requested, then FlightCycle::send_stop().
StopReason run_flight(FlightCycle& cycle, const LoopLimits& limits) noexcept;

}  // namespace divepilot::app
