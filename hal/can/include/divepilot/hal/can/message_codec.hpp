#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "divepilot/hal/can/message_definition.hpp"
#include "divepilot/hal/can/signal_codec.hpp"
#include "divepilot/hal/can_frame.hpp"

namespace divepilot::hal::can {

// Whole-frame encode/decode driven by a MessageDefinition: values[i] is the physical value of
// signals[i]. The alive counter and the CRC are the codec's business, so no caller can forget them.

inline constexpr std::size_t kMaxSignalsPerMessage = 8;

enum class CodecStatus { kOk, kWrongId, kWrongDlc, kBadCrc, kValueRejected, kBadArguments };

[[nodiscard]] constexpr const char* to_string(CodecStatus s) noexcept {
  switch (s) {
    case CodecStatus::kOk: return "ok";
    case CodecStatus::kWrongId: return "wrong id";
    case CodecStatus::kWrongDlc: return "wrong dlc";
    case CodecStatus::kBadCrc: return "bad crc";
    case CodecStatus::kValueRejected: return "value rejected";
    case CodecStatus::kBadArguments: return "bad arguments";
  }
  return "?";
}

struct CodecResult {
  CodecStatus status{CodecStatus::kOk};
  std::size_t signal{0};                  // the offending signal when kValueRejected
  ValueStatus value{ValueStatus::kOk};   // why it was rejected

  [[nodiscard]] constexpr bool ok() const noexcept { return status == CodecStatus::kOk; }
};

// CRC-8 of a protected frame: over the COB-ID (2 bytes, little endian) and every payload byte
// before the CRC byte, which is always the last byte.
[[nodiscard]] std::uint8_t frame_crc(std::uint32_t cob_id, const Payload& data, std::uint8_t dlc) noexcept;

// Encodes every data signal (rejecting non-finite or out-of-range values), writes `alive_counter`
// (mod 16) into the counter signal and the CRC into the last byte of protected frames.
[[nodiscard]] CodecResult encode(const MessageDefinition& message, std::span<const double> values,
                                 std::uint8_t alive_counter, CanFrame& out) noexcept;

// Checks id, dlc and CRC (in that order, before any value is trusted), then decodes every signal into
// `values` (counter and CRC as plain numbers) and range-checks the data signals.
[[nodiscard]] CodecResult decode(const MessageDefinition& message, const CanFrame& frame,
                                 std::span<double> values) noexcept;

}  // namespace divepilot::hal::can
