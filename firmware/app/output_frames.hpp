#pragma once
// autopilot::Outputs -> the typed commands and the status of the HAL. The codec rejects a value
// outside its signal's range, and a rejected frame is a frame not sent: so every value is first
// fitted into the range the message table gives (the single source of truth), and a non-finite
// command becomes the safe value (plane neutral, thruster stopped) instead of silence.

#include <cstdint>

#include "cycle/autopilot_io.hpp"
#include "divepilot/hal/device_data.hpp"

namespace divepilot::app {

[[nodiscard]] hal::SternServoCommand plane_command(const autopilot::Outputs& out) noexcept;
[[nodiscard]] hal::ThrusterCommand thruster_command(const autopilot::Outputs& out) noexcept;
/// Status as reported on the bus: faults as the 12-group summary (app/fault_summary.hpp), depth
/// below 0 (above the surface) reads 0, and so on.
[[nodiscard]] hal::AutopilotStatus status_report(const autopilot::Outputs& out, std::uint32_t cycle) noexcept;

}  // namespace divepilot::app
