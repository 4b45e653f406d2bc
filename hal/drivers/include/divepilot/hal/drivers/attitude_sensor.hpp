#pragma once

#include "divepilot/hal/can/message_set.hpp"
#include "divepilot/hal/device_data.hpp"
#include "divepilot/hal/drivers/frame_channel.hpp"

namespace divepilot::hal::drivers {

template <>
struct FrameMapping<AttitudeReading> {
  static constexpr std::size_t kPitchRate = signal_index<can::kAttitude>("pitch_rate");
  static constexpr std::size_t kPitch = signal_index<can::kAttitude>("pitch");
  static constexpr std::size_t kRollRate = signal_index<can::kAttitude>("roll_rate");
  static constexpr std::size_t kStatus = signal_index<can::kAttitude>("status");

  static void to_values(const AttitudeReading& r, std::span<double> v) noexcept {
    v[kPitchRate] = r.pitch_rate_rad_s;
    v[kPitch] = r.pitch_rad;
    v[kRollRate] = r.roll_rate_rad_s;
    v[kStatus] = r.device_status;
  }
  static void from_values(std::span<const double> v, AttitudeReading& r) noexcept {
    r.pitch_rate_rad_s = v[kPitchRate];
    r.pitch_rad = v[kPitch];
    r.roll_rate_rad_s = v[kRollRate];
    r.device_status = static_cast<std::uint8_t>(v[kStatus]);
  }
};

using AttitudeSensorDriver = FrameReceiver<AttitudeReading, can::kAttitude>;
using AttitudeSensorDevice = FrameSender<AttitudeReading, can::kAttitude>;

}  // namespace divepilot::hal::drivers
