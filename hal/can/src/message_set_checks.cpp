// Compile-time consistency of the message table: a layout mistake is a build error, not a field
// failure. Nothing here runs.
#include <cstdint>

#include "divepilot/hal/can/message_set.hpp"
#include "divepilot/hal/can/signal_codec.hpp"

namespace divepilot::hal::can {
namespace {

constexpr bool signals_fit_and_do_not_overlap(const MessageDefinition& m) {
  std::uint64_t used = 0;
  for (const auto& s : m.signals) {
    if (s.length == 0 || s.length > 64 || s.start_bit + s.length > 8U * m.dlc) return false;
    for (unsigned b = s.start_bit; b < s.start_bit + s.length; ++b) {
      const std::uint64_t bit = std::uint64_t{1} << b;
      if ((used & bit) != 0U) return false;
      used |= bit;
    }
  }
  return true;
}

constexpr bool ranges_fit_raw(const MessageDefinition& m) {
  for (const auto& s : m.signals) {
    if (!(s.scale > 0.0) || s.min > s.max) return false;
    if ((s.min - s.offset) / s.scale < static_cast<double>(raw_min(s)) - 0.5) return false;
    if ((s.max - s.offset) / s.scale > static_cast<double>(raw_max(s)) + 0.5) return false;
  }
  return true;
}

// Protected frames: exactly one 4-bit counter and one 8-bit CRC, the CRC in the last byte.
constexpr bool protection_well_formed(const MessageDefinition& m) {
  int counters = 0;
  int crcs = 0;
  for (const auto& s : m.signals) {
    if (s.role == SignalRole::kAliveCounter) {
      ++counters;
      if (s.length != 4) return false;
    }
    if (s.role == SignalRole::kCrc) {
      ++crcs;
      if (s.length != 8 || s.start_bit != 8U * (m.dlc - 1U)) return false;
    }
  }
  return counters == crcs && crcs <= 1;
}

constexpr bool table_is_consistent() {
  for (std::size_t i = 0; i < kMessageSet.size(); ++i) {
    const MessageDefinition& m = *kMessageSet[i];
    if (m.dlc > 8 || m.signals.size() > 8 || m.cob_id() > 0x7FFU) return false;
    if (!signals_fit_and_do_not_overlap(m) || !ranges_fit_raw(m) || !protection_well_formed(m)) return false;
    for (std::size_t j = i + 1; j < kMessageSet.size(); ++j) {
      if (kMessageSet[j]->cob_id() == m.cob_id() || kMessageSet[j]->name == m.name) return false;
    }
  }
  return true;
}

static_assert(table_is_consistent(), "CAN message table: overlapping signals, bad range, duplicate id or name");
static_assert(kSternServoCommand.is_protected() && kThrusterCommand.is_protected() &&
                  kMissionSetpoint.is_protected() && kMissionMode.is_protected(),
              "commands and set points must carry an alive counter and a CRC");

}  // namespace
}  // namespace divepilot::hal::can
