#pragma once

#include "divepilot/hal/can/message_set.hpp"
#include "divepilot/hal/device_data.hpp"
#include "divepilot/hal/drivers/frame_channel.hpp"

namespace divepilot::hal::drivers {

template <>
struct FrameMapping<EchoSounderReading> {
  // Both sounders share one signal list, so one mapping serves both frames.
  static_assert(can::kEchoSounderDown.signals.data() == can::kEchoSounderAhead.signals.data());
  static constexpr std::size_t kRange = signal_index<can::kEchoSounderDown>("range");
  static constexpr std::size_t kQuality = signal_index<can::kEchoSounderDown>("quality");
  static constexpr std::size_t kStatus = signal_index<can::kEchoSounderDown>("status");

  static void to_values(const EchoSounderReading& r, std::span<double> v) noexcept {
    v[kRange] = r.range_m;
    v[kQuality] = r.quality_percent;
    v[kStatus] = r.device_status;
  }
  static void from_values(std::span<const double> v, EchoSounderReading& r) noexcept {
    r.range_m = v[kRange];
    r.quality_percent = v[kQuality];
    r.device_status = static_cast<std::uint8_t>(v[kStatus]);
  }
};

using DownEchoSounderDriver = FrameReceiver<EchoSounderReading, can::kEchoSounderDown>;
using AheadEchoSounderDriver = FrameReceiver<EchoSounderReading, can::kEchoSounderAhead>;
using DownEchoSounderDevice = FrameSender<EchoSounderReading, can::kEchoSounderDown>;
using AheadEchoSounderDevice = FrameSender<EchoSounderReading, can::kEchoSounderAhead>;

}  // namespace divepilot::hal::drivers
