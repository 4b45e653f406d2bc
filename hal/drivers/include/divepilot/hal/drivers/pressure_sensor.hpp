#pragma once

#include "divepilot/hal/can/message_set.hpp"
#include "divepilot/hal/device_data.hpp"
#include "divepilot/hal/drivers/frame_channel.hpp"

namespace divepilot::hal::drivers {

template <>
struct FrameMapping<PressureReading> {
  static constexpr std::size_t kPressure = signal_index<can::kPressure>("pressure");
  static constexpr std::size_t kTemperature = signal_index<can::kPressure>("temperature");
  static constexpr std::size_t kStatus = signal_index<can::kPressure>("status");

  static void to_values(const PressureReading& r, std::span<double> v) noexcept {
    v[kPressure] = r.pressure_pa;
    v[kTemperature] = r.temperature_degc;
    v[kStatus] = r.device_status;
  }
  static void from_values(std::span<const double> v, PressureReading& r) noexcept {
    r.pressure_pa = v[kPressure];
    r.temperature_degc = v[kTemperature];
    r.device_status = static_cast<std::uint8_t>(v[kStatus]);
  }
};

// Autopilot side: PRESSURE frames -> PressureReading. Depth is the core's business (it needs
// water density and the surface pressure, which are configuration, not bus data).
using PressureSensorDriver = FrameReceiver<PressureReading, can::kPressure>;
// Device side (simulator, bench tools).
using PressureSensorDevice = FrameSender<PressureReading, can::kPressure>;

}  // namespace divepilot::hal::drivers
