#pragma once
// What a flight counted, for the summary line and the tests. Overruns are never hidden: every
// late start, late finish and skipped slot has its own counter.

#include <cstdint>

namespace divepilot::app {

struct FlightStatistics {
  std::uint64_t cycles{0};
  std::uint64_t overruns{0};        // cycles with a late start or a late finish (or both)
  std::uint64_t late_starts{0};     // woke more than the tolerance after the slot start
  std::uint64_t late_finishes{0};   // last frame sent after the slot end
  std::uint64_t skipped_slots{0};   // whole periods lost: the cycle re-aligned to the current slot
  std::uint64_t missed_frames{0};   // device answers that did not arrive by the deadline, summed
  std::uint64_t incomplete_cycles{0};
  std::uint64_t log_drops{0};       // records not logged because the ring was full
  std::uint64_t send_failures{0};   // CAN sends that did not return kSent
  std::uint64_t encode_failures{0}; // frames the codec refused (should stay 0: values are fitted)
  std::uint64_t heartbeats{0};
  std::uint64_t emergencies{0};     // EMCY_AUTOPILOT frames sent (faults and error resets)
};

}  // namespace divepilot::app
