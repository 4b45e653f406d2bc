#pragma once

#include <array>
#include <cstdint>

#include "divepilot/hal/can_frame.hpp"
#include "divepilot/hal/can_port.hpp"
#include "divepilot/hal/can_statistics.hpp"

namespace divepilot::hal::can {

// Error frames in the SocketCAN encoding (linux/can/error.h), which every back end uses: the Linux
// back end gets them from the kernel, the memory back end has them injected by tests and the SIL.
// The values are restated here so this code builds for any target; socketcan static_asserts them.
namespace error_frame {
inline constexpr std::uint32_t kFlag = 0x20000000U;  // CAN_ERR_FLAG in can_id
inline constexpr std::uint32_t kTxTimeout = 0x001U;
inline constexpr std::uint32_t kLostArbitration = 0x002U;
inline constexpr std::uint32_t kController = 0x004U;
inline constexpr std::uint32_t kProtocol = 0x008U;
inline constexpr std::uint32_t kTransceiver = 0x010U;
inline constexpr std::uint32_t kNoAck = 0x020U;
inline constexpr std::uint32_t kBusOff = 0x040U;
inline constexpr std::uint32_t kBusError = 0x080U;
inline constexpr std::uint32_t kRestarted = 0x100U;
inline constexpr std::uint32_t kClassMask = 0x1FFFFFFFU;
// data[1] when kController is set
inline constexpr std::uint8_t kCtrlRxOverflow = 0x01U;
inline constexpr std::uint8_t kCtrlTxOverflow = 0x02U;
inline constexpr std::uint8_t kCtrlRxWarning = 0x04U;
inline constexpr std::uint8_t kCtrlTxWarning = 0x08U;
inline constexpr std::uint8_t kCtrlRxPassive = 0x10U;
inline constexpr std::uint8_t kCtrlTxPassive = 0x20U;
inline constexpr std::uint8_t kCtrlActive = 0x40U;  // back to error-active

[[nodiscard]] constexpr bool is_error_frame(std::uint32_t raw_id) noexcept { return (raw_id & kFlag) != 0U; }
}  // namespace error_frame

// Folds one error frame into the counters and the fault-confinement state. Bus-off stays until a
// "restarted" frame (the controller rejoined the bus) or an explicit error-active report.
class ErrorFrameTracker {
 public:
  constexpr void apply(std::uint32_t raw_id, const std::array<std::uint8_t, 8>& data, CanStatistics& stats) noexcept {
    ++stats.error_frames;
    auto& e = stats.errors;
    const std::uint32_t cls = raw_id & error_frame::kClassMask;
    if ((cls & error_frame::kTxTimeout) != 0U) ++e.tx_timeout;
    if ((cls & error_frame::kLostArbitration) != 0U) ++e.lost_arbitration;
    if ((cls & error_frame::kProtocol) != 0U) ++e.protocol;
    if ((cls & error_frame::kTransceiver) != 0U) ++e.transceiver;
    if ((cls & error_frame::kNoAck) != 0U) ++e.no_ack;
    if ((cls & error_frame::kBusError) != 0U) ++e.bus_error;
    if ((cls & error_frame::kController) != 0U) {
      ++e.controller;
      const std::uint8_t ctrl = data[1];
      if ((ctrl & (error_frame::kCtrlRxPassive | error_frame::kCtrlTxPassive)) != 0U) {
        ++e.error_passive;
        if (state_ != BusState::kBusOff) state_ = BusState::kErrorPassive;
      } else if ((ctrl & (error_frame::kCtrlRxWarning | error_frame::kCtrlTxWarning)) != 0U) {
        ++e.error_warning;
        // Also the way down from error-passive: the kernel reports the state entered.
        if (state_ != BusState::kBusOff) state_ = BusState::kErrorWarning;
      }
      if ((ctrl & error_frame::kCtrlActive) != 0U && state_ != BusState::kBusOff) state_ = BusState::kErrorActive;
    }
    if ((cls & error_frame::kBusOff) != 0U) {
      ++e.bus_off;
      state_ = BusState::kBusOff;
    }
    if ((cls & error_frame::kRestarted) != 0U) {
      ++e.restarted;
      state_ = BusState::kErrorActive;
    }
  }

  [[nodiscard]] constexpr BusState state() const noexcept { return state_; }

 private:
  BusState state_{BusState::kErrorActive};
};

}  // namespace divepilot::hal::can
