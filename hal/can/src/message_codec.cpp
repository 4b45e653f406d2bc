#include "divepilot/hal/can/message_codec.hpp"

#include "divepilot/hal/can/crc8.hpp"

namespace divepilot::hal::can {

std::uint8_t frame_crc(std::uint32_t cob_id, const Payload& data, std::uint8_t dlc) noexcept {
  const std::array<std::uint8_t, 2> id_bytes{static_cast<std::uint8_t>(cob_id & 0xFFU),
                                             static_cast<std::uint8_t>((cob_id >> 8U) & 0xFFU)};
  const std::size_t covered = dlc > 0U ? static_cast<std::size_t>(dlc - 1U) : 0U;
  std::uint8_t crc = Crc8J1850::update(Crc8J1850::kInit, id_bytes);
  crc = Crc8J1850::update(crc, std::span<const std::uint8_t>{data.data(), covered});
  return static_cast<std::uint8_t>(crc ^ Crc8J1850::kFinalXor);
}

CodecResult encode(const MessageDefinition& message, std::span<const double> values, std::uint8_t alive_counter,
                   CanFrame& out) noexcept {
  if (values.size() < message.signals.size()) return {CodecStatus::kBadArguments, 0, ValueStatus::kOk};
  CanFrame frame{};
  frame.id = message.cob_id();
  frame.dlc = message.dlc;
  std::size_t crc_index = message.signals.size();
  for (std::size_t i = 0; i < message.signals.size(); ++i) {
    const SignalDefinition& s = message.signals[i];
    switch (s.role) {
      case SignalRole::kData: {
        std::int64_t raw = 0;
        const ValueStatus vs = raw_from_physical(s, values[i], raw);
        if (vs != ValueStatus::kOk) return {CodecStatus::kValueRejected, i, vs};
        insert_raw(frame.data, s, raw);
        break;
      }
      case SignalRole::kAliveCounter:
        insert_raw(frame.data, s, alive_counter % 16U);
        break;
      case SignalRole::kCrc:
        crc_index = i;
        break;
    }
  }
  if (crc_index < message.signals.size()) {
    insert_raw(frame.data, message.signals[crc_index], frame_crc(frame.id, frame.data, frame.dlc));
  }
  out = frame;
  return {};
}

CodecResult decode(const MessageDefinition& message, const CanFrame& frame, std::span<double> values) noexcept {
  if (values.size() < message.signals.size()) return {CodecStatus::kBadArguments, 0, ValueStatus::kOk};
  if (frame.id != message.cob_id()) return {CodecStatus::kWrongId, 0, ValueStatus::kOk};
  if (frame.dlc != message.dlc) return {CodecStatus::kWrongDlc, 0, ValueStatus::kOk};
  // Bytes past the DLC are not on the wire; never let stale buffer contents leak into a value.
  Payload data{};
  for (std::size_t i = 0; i < frame.dlc; ++i) data[i] = frame.data[i];
  for (const SignalDefinition& s : message.signals) {
    if (s.role == SignalRole::kCrc &&
        extract_raw(data, s) != static_cast<std::int64_t>(frame_crc(frame.id, data, frame.dlc))) {
      return {CodecStatus::kBadCrc, 0, ValueStatus::kOk};
    }
  }
  CodecResult result{};
  for (std::size_t i = 0; i < message.signals.size(); ++i) {
    const SignalDefinition& s = message.signals[i];
    values[i] = physical_from_raw(s, extract_raw(data, s));
    if (s.role == SignalRole::kData && result.ok()) {
      const ValueStatus vs = check_physical(s, values[i]);
      if (vs != ValueStatus::kOk) result = {CodecStatus::kValueRejected, i, vs};
    }
  }
  return result;
}

}  // namespace divepilot::hal::can
