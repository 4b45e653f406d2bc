#pragma once
// Which EMCY_AUTOPILOT frames go out this cycle. One EMCY per raised fault (CiA 301 code of the
// fault, the error register of the active set, fault id and times raised in the vendor bytes),
// and one error reset (code 0) when the fault set has become empty again.
//
// Bounded (the CiA 301 inhibit-time idea, object 0x1015): at most kMaxPerCycle EMCYs per cycle,
// so a burst of faults (a bus-off that silences every node at once raises about ten) cannot
// flood the bus the faults are on. What does not fit waits, lowest fault id first (the depth
// faults, the most urgent, have the lowest ids), and is sent in the following cycles; a fault
// raised again while its EMCY still waits is sent once with the newer count (counted as
// coalesced). Nothing is dropped: the pending set is one bit per fault. The worst case, 2 frames
// of 135 bits per 20 ms cycle, is 13.5 kbit/s, 2.7 % of 500 kbit/s (tests/unit/hal/bus_load_test).

#include <array>
#include <cstddef>
#include <cstdint>

#include "cycle/autopilot_io.hpp"
#include "divepilot/hal/device_data.hpp"
#include "cycle/fault_id.hpp"

namespace divepilot::app {

/// CiA 301 object 0x1001 for a set of active faults: bit 0 whenever any is active, bit 4 when one
/// is a communication fault (0x81xx, 0x82xx), bit 7 for the vehicle envelope (0xFFxx).
[[nodiscard]] std::uint8_t error_register(safety::FaultSet active) noexcept;

class EmcyScheduler {
 public:
  static constexpr std::size_t kMaxPerCycle = 2;
  using Frames = std::array<hal::AutopilotEmergency, kMaxPerCycle>;

  /// Once per cycle with that cycle's outputs: counts the raised faults and returns how many of
  /// `out` to send, in order.
  std::size_t schedule(const autopilot::Outputs& outputs, Frames& out) noexcept;

  /// Times each fault was raised so far (saturating).
  [[nodiscard]] std::uint16_t times_raised(safety::FaultId f) const noexcept {
    return counts_[static_cast<std::size_t>(f)];
  }
  [[nodiscard]] const std::array<std::uint16_t, safety::kFaultCount>& counts() const noexcept { return counts_; }
  [[nodiscard]] safety::FaultSet pending() const noexcept { return pending_; }
  [[nodiscard]] std::uint64_t sent() const noexcept { return sent_; }
  [[nodiscard]] std::uint64_t resets() const noexcept { return resets_; }
  [[nodiscard]] std::uint64_t deferred_cycles() const noexcept { return deferred_cycles_; }  // cycles that left some waiting
  [[nodiscard]] std::uint64_t coalesced() const noexcept { return coalesced_; }

 private:
  std::array<std::uint16_t, safety::kFaultCount> counts_{};
  safety::FaultSet pending_{0};
  bool reset_owed_{false};  // an EMCY went out since the last error reset
  std::uint64_t sent_{0};
  std::uint64_t resets_{0};
  std::uint64_t deferred_cycles_{0};
  std::uint64_t coalesced_{0};
};

}  // namespace divepilot::app
