#include "app/flight_loop.hpp"

namespace divepilot::app {

StopReason run_flight(FlightCycle& cycle, const LoopLimits& limits) noexcept {
  StopReason why = StopReason::kRequested;
  for (;;) {
    // Checked before the cycle too, so a signal during start-up does not fly one cycle.
    if (limits.stop_requested != nullptr && limits.stop_requested()) break;
    if (limits.max_cycles != 0U && cycle.statistics().cycles >= limits.max_cycles) {
      why = StopReason::kCycleLimit;
      break;
    }
    // A slot that starts at or after the duration is not flown: --duration 10 at 50 Hz is 500 cycles.
    if (limits.duration_s > 0.0 && cycle.statistics().cycles > 0U && cycle.next_slot_s() >= limits.duration_s - 1e-9) {
      why = StopReason::kDuration;
      break;
    }
    (void)cycle.run_one();
  }
  cycle.send_stop();
  return why;
}

}  // namespace divepilot::app
