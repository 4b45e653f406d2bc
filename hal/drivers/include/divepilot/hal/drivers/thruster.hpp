#pragma once

#include "divepilot/hal/can/message_set.hpp"
#include "divepilot/hal/device_data.hpp"
#include "divepilot/hal/drivers/frame_channel.hpp"

namespace divepilot::hal::drivers {

template <>
struct FrameMapping<ThrusterFeedback> {
  static constexpr std::size_t kSpeed = signal_index<can::kThrusterStatus>("speed");
  static constexpr std::size_t kCurrent = signal_index<can::kThrusterStatus>("current");
  static constexpr std::size_t kStatus = signal_index<can::kThrusterStatus>("status");

  static void to_values(const ThrusterFeedback& r, std::span<double> v) noexcept {
    v[kSpeed] = r.speed_rpm;
    v[kCurrent] = r.current_a;
    v[kStatus] = r.device_status;
  }
  static void from_values(std::span<const double> v, ThrusterFeedback& r) noexcept {
    r.speed_rpm = v[kSpeed];
    r.current_a = v[kCurrent];
    r.device_status = static_cast<std::uint8_t>(v[kStatus]);
  }
};

template <>
struct FrameMapping<ThrusterCommand> {
  static constexpr std::size_t kSpeed = signal_index<can::kThrusterCommand>("speed_command");

  static void to_values(const ThrusterCommand& c, std::span<double> v) noexcept { v[kSpeed] = c.speed_rpm; }
  static void from_values(std::span<const double> v, ThrusterCommand& c) noexcept { c.speed_rpm = v[kSpeed]; }
};

class ThrusterDriver {
 public:
  static constexpr CanFilter filter() noexcept { return Feedback::filter(); }

  FrameStatus handle(const CanFrame& frame) noexcept { return feedback_.handle(frame); }
  [[nodiscard]] can::CodecResult encode(const ThrusterCommand& command, CanFrame& out) noexcept {
    return command_.encode(command, out);
  }

  [[nodiscard]] const ThrusterFeedback& feedback() const noexcept { return feedback_.latest(); }
  [[nodiscard]] bool has_feedback() const noexcept { return feedback_.has_value(); }
  [[nodiscard]] const FrameStatistics& statistics() const noexcept { return feedback_.statistics(); }

 private:
  using Feedback = FrameReceiver<ThrusterFeedback, can::kThrusterStatus>;
  Feedback feedback_{};
  FrameSender<ThrusterCommand, can::kThrusterCommand> command_{};
};

using ThrusterCommandReceiver = FrameReceiver<ThrusterCommand, can::kThrusterCommand>;
using ThrusterDevice = FrameSender<ThrusterFeedback, can::kThrusterStatus>;

}  // namespace divepilot::hal::drivers
