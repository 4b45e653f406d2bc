#pragma once

#include <cstdint>

namespace divepilot::hal::drivers {

// Why a frame was or was not turned into a reading. Every rejection has a counter.
enum class FrameStatus : std::uint8_t {
  kValid,
  kNotMine,        // id of another frame: not counted, the dispatcher tries the next driver
  kMalformed,      // wrong DLC
  kBadCrc,
  kRepeatedCounter,
  kSkippedCounter,
  kOutOfRange,     // a signal outside the table's [min, max]
  kDeviceInvalid,  // the device flagged the measurement invalid (status bit0)
};

[[nodiscard]] constexpr const char* to_string(FrameStatus s) noexcept {
  switch (s) {
    case FrameStatus::kValid: return "valid";
    case FrameStatus::kNotMine: return "not mine";
    case FrameStatus::kMalformed: return "malformed";
    case FrameStatus::kBadCrc: return "bad crc";
    case FrameStatus::kRepeatedCounter: return "repeated counter";
    case FrameStatus::kSkippedCounter: return "skipped counter";
    case FrameStatus::kOutOfRange: return "out of range";
    case FrameStatus::kDeviceInvalid: return "device invalid";
  }
  return "?";
}

struct FrameStatistics {
  std::uint32_t valid{0};
  std::uint32_t malformed{0};
  std::uint32_t bad_crc{0};
  std::uint32_t repeated_counter{0};
  std::uint32_t skipped_counter{0};
  std::uint32_t out_of_range{0};
  std::uint32_t device_invalid{0};

  [[nodiscard]] constexpr std::uint32_t rejected() const noexcept {
    return malformed + bad_crc + repeated_counter + skipped_counter + out_of_range + device_invalid;
  }
};

}  // namespace divepilot::hal::drivers
