#pragma once
// The SIL harness's "all of cycle k's frames are sent" marker, for lockstep only.
//
// In lockstep the autopilot collects each cycle's sensor frames until every device answered. A
// device that does not answer (a dropout, a silent or bus-off node: the fault campaign's daily
// bread) would make it wait its whole lockstep_wait_s of wall time every cycle, since it cannot
// know the frame will not come. The simulator knows: after its answers to SYNC k it sends this
// frame with SYNC k's counter, and `divepilot --lockstep` ends the collection on it (only when
// it plays every device itself: with a peer on the bus it cannot speak for the peer). It is no
// part of the vehicle's message set (never on a vehicle bus, not in the DBC); outside lockstep
// the autopilot ignores it. 0x7F0 lies outside every CiA 301 predefined-connection-set range
// (NMT error control ends at 0x77F, LSS uses 0x7E4/0x7E5).

#include <cstdint>
#include <optional>

#include "divepilot/hal/can_frame.hpp"

namespace divepilot::hal::drivers {

inline constexpr std::uint32_t kLockstepMarkerId = 0x7F0;

[[nodiscard]] constexpr CanFrame lockstep_marker(std::uint8_t sync_counter) noexcept {
  CanFrame f{};
  f.id = kLockstepMarkerId;
  f.dlc = 1;
  f.data[0] = sync_counter;
  return f;
}

/// The SYNC counter a marker closes, or nothing if the frame is not a well-formed marker.
[[nodiscard]] constexpr std::optional<std::uint8_t> lockstep_marker_counter(const CanFrame& f) noexcept {
  if (f.id != kLockstepMarkerId || f.dlc != 1) return std::nullopt;
  return f.data[0];
}

}  // namespace divepilot::hal::drivers
