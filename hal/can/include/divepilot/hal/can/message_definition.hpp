#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace divepilot::hal::can {

// CANopen predefined connection set function codes (CiA 301): COB-ID = function code + node id.
enum class FunctionCode : std::uint16_t {
  kNmt = 0x000,
  kSync = 0x080,
  kEmcy = 0x080,
  kTpdo1 = 0x180,
  kRpdo1 = 0x200,
  kTpdo2 = 0x280,
  kRpdo2 = 0x300,
  kHeartbeat = 0x700,
};

// Which bytes the integrity machinery owns. Protected frames (commands and set points) carry a 4-bit
// alive counter and a CRC-8 in the last byte; the CRC covers the COB-ID as a data id, so a frame
// routed to the wrong consumer fails its CRC (the AUTOSAR E2E profile-1 idea).
enum class SignalRole : std::uint8_t { kData, kAliveCounter, kCrc };

// How often a frame is on the bus: every cycle (answering or following SYNC), at a fixed rate, or on
// events only (not counted in the bus load).
enum class RateKind : std::uint8_t { kEveryCycle, kFixedHz, kEvent };

struct Rate {
  RateKind kind{RateKind::kEvent};
  double hz{0.0};  // for kFixedHz
};

inline constexpr Rate kEveryCycle{RateKind::kEveryCycle, 0.0};
inline constexpr Rate kOnEvent{RateKind::kEvent, 0.0};
constexpr Rate fixed_hz(double hz) { return Rate{RateKind::kFixedHz, hz}; }

// One signal, little-endian (Intel / DBC "@1") with start_bit = its least significant bit.
// physical = raw * scale + offset; [min, max] is the physical range a valid frame may carry.
struct SignalDefinition {
  std::string_view name;
  std::uint8_t start_bit;
  std::uint8_t length;
  bool is_signed;
  double scale;
  double offset;
  double min;
  double max;
  std::string_view unit;
  SignalRole role{SignalRole::kData};
  std::string_view comment{};
};

struct ValueName {
  std::string_view signal;
  std::int64_t value;
  std::string_view name;
};

struct MessageDefinition {
  std::string_view name;
  FunctionCode function;
  std::uint8_t node;       // the node whose id is added to the function code (SYNC/NMT: 0)
  std::uint8_t sender;     // node that transmits it
  std::uint32_t receivers; // bit n set = node with index n in kNodes receives it
  std::uint8_t dlc;
  Rate rate;
  std::span<const SignalDefinition> signals;
  std::string_view comment{};
  std::span<const ValueName> value_names{};

  [[nodiscard]] constexpr std::uint32_t cob_id() const noexcept {
    return static_cast<std::uint32_t>(function) + node;
  }
  [[nodiscard]] constexpr bool is_protected() const noexcept {
    for (const auto& s : signals) {
      if (s.role == SignalRole::kCrc) return true;
    }
    return false;
  }
  // Index of a signal by name; signals.size() when absent (callers static_assert on it).
  [[nodiscard]] constexpr std::size_t index_of(std::string_view signal) const noexcept {
    for (std::size_t i = 0; i < signals.size(); ++i) {
      if (signals[i].name == signal) return i;
    }
    return signals.size();
  }
};

}  // namespace divepilot::hal::can
