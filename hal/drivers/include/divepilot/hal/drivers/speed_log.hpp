#pragma once

#include "divepilot/hal/can/message_set.hpp"
#include "divepilot/hal/device_data.hpp"
#include "divepilot/hal/drivers/frame_channel.hpp"

namespace divepilot::hal::drivers {

template <>
struct FrameMapping<SpeedLogReading> {
  static constexpr std::size_t kSpeed = signal_index<can::kSpeedLog>("speed");
  static constexpr std::size_t kStatus = signal_index<can::kSpeedLog>("status");

  static void to_values(const SpeedLogReading& r, std::span<double> v) noexcept {
    v[kSpeed] = r.speed_m_s;
    v[kStatus] = r.device_status;
  }
  static void from_values(std::span<const double> v, SpeedLogReading& r) noexcept {
    r.speed_m_s = v[kSpeed];
    r.device_status = static_cast<std::uint8_t>(v[kStatus]);
  }
};

using SpeedLogDriver = FrameReceiver<SpeedLogReading, can::kSpeedLog>;
using SpeedLogDevice = FrameSender<SpeedLogReading, can::kSpeedLog>;

}  // namespace divepilot::hal::drivers
