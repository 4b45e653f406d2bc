#pragma once

#include "divepilot/hal/can/message_set.hpp"
#include "divepilot/hal/device_data.hpp"
#include "divepilot/hal/drivers/frame_channel.hpp"

namespace divepilot::hal::drivers {

template <>
struct FrameMapping<SternServoFeedback> {
  static constexpr std::size_t kAngle = signal_index<can::kSternServoStatus>("angle");
  static constexpr std::size_t kCurrent = signal_index<can::kSternServoStatus>("current");
  static constexpr std::size_t kStatus = signal_index<can::kSternServoStatus>("status");

  static void to_values(const SternServoFeedback& r, std::span<double> v) noexcept {
    v[kAngle] = r.angle_rad;
    v[kCurrent] = r.current_a;
    v[kStatus] = r.device_status;
  }
  static void from_values(std::span<const double> v, SternServoFeedback& r) noexcept {
    r.angle_rad = v[kAngle];
    r.current_a = v[kCurrent];
    r.device_status = static_cast<std::uint8_t>(v[kStatus]);
  }
};

template <>
struct FrameMapping<SternServoCommand> {
  static constexpr std::size_t kAngle = signal_index<can::kSternServoCommand>("angle_command");

  static void to_values(const SternServoCommand& c, std::span<double> v) noexcept { v[kAngle] = c.angle_rad; }
  static void from_values(std::span<const double> v, SternServoCommand& c) noexcept { c.angle_rad = v[kAngle]; }
};

// Autopilot side: command out (alive counter + CRC), feedback in.
class SternPlaneServoDriver {
 public:
  static constexpr CanFilter filter() noexcept { return Feedback::filter(); }

  FrameStatus handle(const CanFrame& frame) noexcept { return feedback_.handle(frame); }
  [[nodiscard]] can::CodecResult encode(const SternServoCommand& command, CanFrame& out) noexcept {
    return command_.encode(command, out);
  }

  [[nodiscard]] const SternServoFeedback& feedback() const noexcept { return feedback_.latest(); }
  [[nodiscard]] bool has_feedback() const noexcept { return feedback_.has_value(); }
  [[nodiscard]] const FrameStatistics& statistics() const noexcept { return feedback_.statistics(); }

 private:
  using Feedback = FrameReceiver<SternServoFeedback, can::kSternServoStatus>;
  Feedback feedback_{};
  FrameSender<SternServoCommand, can::kSternServoCommand> command_{};
};

// Device side (simulator): commands in (checked like the real servo would), feedback out.
using SternPlaneServoCommandReceiver = FrameReceiver<SternServoCommand, can::kSternServoCommand>;
using SternPlaneServoDevice = FrameSender<SternServoFeedback, can::kSternServoStatus>;

}  // namespace divepilot::hal::drivers
