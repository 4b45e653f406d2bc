#pragma once

// The two halves every driver is made of, generic over (typed struct, message definition):
//   FrameReceiver: frame -> validated, time-stamped struct (id, dlc, CRC, alive counter, ranges,
//                  device status bit), keeping the last valid value and counting every rejection;
//   FrameSender:   struct -> frame, with the alive counter advanced and the CRC filled in.
// The struct <-> signal-values mapping is FrameMapping<T>, specialised once per struct in the
// device's header. Both halves exist for every frame so the simulator (device side) and the
// autopilot (consumer side) share the same code and the same checks.

#include <array>
#include <cstddef>
#include <span>

#include "divepilot/hal/can/alive_counter.hpp"
#include "divepilot/hal/can/message_codec.hpp"
#include "divepilot/hal/can/message_definition.hpp"
#include "divepilot/hal/can_frame.hpp"
#include "divepilot/hal/drivers/frame_status.hpp"

namespace divepilot::hal::drivers {

// Specialise with:
//   static void to_values(const T&, std::span<double> values) noexcept;
//   static void from_values(std::span<const double> values, T&) noexcept;
// using the constexpr signal indices of the message (index_of).
template <typename T>
struct FrameMapping;

template <const can::MessageDefinition& M>
[[nodiscard]] consteval std::size_t signal_index(std::string_view name) {
  const std::size_t i = M.index_of(name);
  if (i >= M.signals.size()) throw "no such signal in the message table";  // compile-time error only
  return i;
}

using SignalValues = std::array<double, can::kMaxSignalsPerMessage>;

template <typename T, const can::MessageDefinition& M>
class FrameReceiver {
 public:
  static constexpr const can::MessageDefinition& kMessage = M;
  static constexpr std::uint32_t kId = M.cob_id();

  [[nodiscard]] static constexpr CanFilter filter() noexcept { return {kId, CanFrame::kStandardIdMask}; }

  FrameStatus handle(const CanFrame& frame) noexcept {
    if (frame.id != kId) return FrameStatus::kNotMine;
    SignalValues values{};
    const can::CodecResult r = can::decode(M, frame, values);
    switch (r.status) {
      case can::CodecStatus::kOk:
      case can::CodecStatus::kValueRejected:
        break;
      case can::CodecStatus::kBadCrc:
        counter_.count_bad_crc();
        return reject(FrameStatus::kBadCrc, stats_.bad_crc);
      case can::CodecStatus::kWrongDlc:
      case can::CodecStatus::kWrongId:
      case can::CodecStatus::kBadArguments:
        return reject(FrameStatus::kMalformed, stats_.malformed);
    }
    // The counter is checked on every frame with a good CRC, in range or not, so a range
    // rejection does not read as a counter skip on the next frame.
    if constexpr (kCounterIndex < M.signals.size()) {
      const auto verdict = counter_.check(static_cast<std::uint8_t>(values[kCounterIndex]));
      if (verdict == can::AliveVerdict::kRepeated) return reject(FrameStatus::kRepeatedCounter, stats_.repeated_counter);
      if (verdict == can::AliveVerdict::kSkipped) return reject(FrameStatus::kSkippedCounter, stats_.skipped_counter);
    }
    if (r.status == can::CodecStatus::kValueRejected) return reject(FrameStatus::kOutOfRange, stats_.out_of_range);
    if constexpr (kStatusIndex < M.signals.size()) {
      if ((static_cast<unsigned>(values[kStatusIndex]) & 0x01U) != 0U) {
        return reject(FrameStatus::kDeviceInvalid, stats_.device_invalid);
      }
    }
    FrameMapping<T>::from_values(values, latest_);
    latest_.stamp = frame.stamp;
    has_value_ = true;
    ++stats_.valid;
    last_ = FrameStatus::kValid;
    return FrameStatus::kValid;
  }

  // After the stream was lost (stale), accept the next counter value as a new start.
  void resynchronise() noexcept { counter_.resynchronise(); }

  [[nodiscard]] const T& latest() const noexcept { return latest_; }
  [[nodiscard]] bool has_value() const noexcept { return has_value_; }
  [[nodiscard]] FrameStatus last_status() const noexcept { return last_; }
  [[nodiscard]] const FrameStatistics& statistics() const noexcept { return stats_; }

 private:
  static constexpr std::size_t find_role(can::SignalRole role) {
    for (std::size_t i = 0; i < M.signals.size(); ++i) {
      if (M.signals[i].role == role) return i;
    }
    return M.signals.size();
  }
  static constexpr std::size_t kCounterIndex = find_role(can::SignalRole::kAliveCounter);
  static constexpr std::size_t kStatusIndex = M.index_of("status");

  FrameStatus reject(FrameStatus why, std::uint32_t& counter) noexcept {
    ++counter;
    last_ = why;
    return why;
  }

  T latest_{};
  bool has_value_{false};
  FrameStatus last_{FrameStatus::kNotMine};
  FrameStatistics stats_{};
  can::AliveCounterChecker counter_{};
};

template <typename T, const can::MessageDefinition& M>
class FrameSender {
 public:
  static constexpr const can::MessageDefinition& kMessage = M;

  // The alive counter advances only for frames actually produced, so a rejected value does not
  // show up as a skip at the receiver.
  [[nodiscard]] can::CodecResult encode(const T& value, CanFrame& out) noexcept {
    SignalValues values{};
    FrameMapping<T>::to_values(value, values);
    const can::CodecResult r = can::encode(M, values, next_counter_, out);
    if (r.ok()) next_counter_ = static_cast<std::uint8_t>((next_counter_ + 1U) % can::AliveCounterChecker::kModulo);
    return r;
  }

 private:
  std::uint8_t next_counter_{0};
};

}  // namespace divepilot::hal::drivers
