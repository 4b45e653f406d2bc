#pragma once

#include <array>
#include <cstdint>

#include "divepilot/hal/time.hpp"

namespace divepilot::hal {

// A classic CAN 2.0A data frame as the cycle sees it. Error frames never reach the cycle: the back
// ends fold them into CanStatistics and the bus state.
struct CanFrame {
  static constexpr std::uint32_t kStandardIdMask = 0x7FFU;
  static constexpr std::uint8_t kMaxDlc = 8U;

  std::uint32_t id{0};  // 11-bit identifier (COB-ID)
  std::uint8_t dlc{0};
  std::array<std::uint8_t, kMaxDlc> data{};
  Nanoseconds stamp{0};  // receive time on the port's clock; ignored on send
};

// Accepts frame.id when (frame.id & mask) == (id & mask): the SocketCAN can_filter rule, so the
// memory bus filters exactly like the kernel does.
struct CanFilter {
  std::uint32_t id{0};
  std::uint32_t mask{CanFrame::kStandardIdMask};

  [[nodiscard]] constexpr bool accepts(std::uint32_t frame_id) const noexcept {
    return (frame_id & mask) == (id & mask);
  }
};

}  // namespace divepilot::hal
