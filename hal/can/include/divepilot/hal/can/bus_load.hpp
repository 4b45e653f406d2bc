#pragma once

#include <cstdint>

#include "divepilot/hal/can/message_definition.hpp"

namespace divepilot::hal::can {

// Worst-case length of a classic CAN 2.0A data frame with n data bytes, including the 3-bit
// intermission, with the worst-case bit stuffing of Davis, Burns, Bril & Lukkien (2007):
//   bits = 8n + 47 + floor((34 + 8n - 1) / 4)
// (34 + 8n stuffable bits from SOF to the CRC; a stuff bit can follow every 4 bits after the first).
[[nodiscard]] constexpr std::uint32_t worst_case_frame_bits(std::uint8_t dlc) noexcept {
  const std::uint32_t n = dlc;
  return 8U * n + 47U + (34U + 8U * n - 1U) / 4U;
}

[[nodiscard]] constexpr double frames_per_second(const Rate& rate, double cycle_hz) noexcept {
  switch (rate.kind) {
    case RateKind::kEveryCycle: return cycle_hz;
    case RateKind::kFixedHz: return rate.hz;
    case RateKind::kEvent: return 0.0;
  }
  return 0.0;
}

struct BusLoad {
  double bits_per_second{0};
  double frames_per_second{0};
  double utilisation{0};  // fraction of the bit rate
};

// Load of the whole kMessageSet (event-only frames, NMT and EMCY, excluded: they are not periodic).
[[nodiscard]] BusLoad message_set_bus_load(double bitrate_bps, double cycle_hz) noexcept;

}  // namespace divepilot::hal::can
