#pragma once

#include "divepilot/hal/can_frame.hpp"
#include "divepilot/hal/can_statistics.hpp"
#include "divepilot/hal/time.hpp"

namespace divepilot::hal {

enum class SendStatus {
  kSent,
  kQueueFull,     // transmit queue full: frame dropped and counted, the cycle goes on
  kLinkDown,      // interface down or bus-off
  kInvalidFrame,  // id or dlc outside classic CAN 2.0A
  kError,
};

enum class ReceiveStatus {
  kFrame,     // `out` holds a frame that passed this port's filters
  kTimeout,   // deadline reached with nothing to read
  kLinkDown,
  kError,
};

// Fault confinement state of the controller (ISO 11898-1), plus "the interface is not up".
enum class BusState { kErrorActive, kErrorWarning, kErrorPassive, kBusOff, kLinkDown };

[[nodiscard]] constexpr const char* to_string(BusState s) noexcept {
  switch (s) {
    case BusState::kErrorActive: return "error-active";
    case BusState::kErrorWarning: return "error-warning";
    case BusState::kErrorPassive: return "error-passive";
    case BusState::kBusOff: return "bus-off";
    case BusState::kLinkDown: return "link-down";
  }
  return "?";
}

// One CAN interface as the cycle uses it. Every call is non-blocking except receive(), which waits at
// most until `deadline` (on the Clock the port was built with); none allocates or throws. The
// filters a port consumes are fixed when the back end opens it (the kernel filters on SocketCAN).
class CanPort {
 public:
  CanPort() = default;
  CanPort(const CanPort&) = delete;
  CanPort& operator=(const CanPort&) = delete;
  virtual ~CanPort() = default;

  virtual SendStatus send(const CanFrame& frame) noexcept = 0;
  virtual ReceiveStatus receive(CanFrame& out, Nanoseconds deadline) noexcept = 0;
  // Refreshes and returns the link/fault-confinement state (one ioctl on SocketCAN): bus-off and
  // error-passive are faults the firmware reports.
  virtual BusState state() noexcept = 0;
  // A copy, so a back end fed from another thread can take a consistent snapshot.
  [[nodiscard]] virtual CanStatistics statistics() const noexcept = 0;
};

[[nodiscard]] constexpr bool is_valid_classic_frame(const CanFrame& f) noexcept {
  return (f.id & ~CanFrame::kStandardIdMask) == 0U && f.dlc <= CanFrame::kMaxDlc;
}

}  // namespace divepilot::hal
