#include "app/output_frames.hpp"

#include <cmath>
#include <string_view>

#include "app/fault_summary.hpp"
#include "divepilot/hal/can/message_set.hpp"
#include "divepilot/hal/drivers/frame_channel.hpp"

namespace divepilot::app {
namespace {

namespace can = hal::can;

// `v` inside [min, max] of signal `Index` of `M` (the index found at compile time, so the cycle
// does no name lookup); NaN becomes `if_nan`.
template <const can::MessageDefinition& M, std::size_t Index>
double fit(double v, double if_nan) noexcept {
  const can::SignalDefinition& s = M.signals[Index];
  if (std::isnan(v)) return if_nan;
  if (v < s.min) return s.min;
  if (v > s.max) return s.max;
  return v;
}

}  // namespace

hal::SternServoCommand plane_command(const autopilot::Outputs& out) noexcept {
  return {hal::Nanoseconds{0}, fit<can::kSternServoCommand, hal::drivers::signal_index<can::kSternServoCommand>("angle_command")>(out.plane_cmd_rad, 0.0)};
}

hal::ThrusterCommand thruster_command(const autopilot::Outputs& out) noexcept {
  return {hal::Nanoseconds{0}, fit<can::kThrusterCommand, hal::drivers::signal_index<can::kThrusterCommand>("speed_command")>(out.thruster_cmd_rpm, 0.0)};
}

hal::AutopilotStatus status_report(const autopilot::Outputs& out, std::uint32_t cycle) noexcept {
  hal::AutopilotStatus s;
  s.mode = static_cast<hal::AutopilotMode>(static_cast<std::uint8_t>(out.mode));
  s.faults = fault_summary(out.faults);  // 12 group bits; every fault is in AUTOPILOT_HEALTH
  s.cycle_counter = static_cast<std::uint8_t>(cycle & 0xFFU);
  s.depth_m = fit<can::kAutopilotStatus, hal::drivers::signal_index<can::kAutopilotStatus>("depth")>(out.depth_m, 0.0);
  s.pitch_rad = fit<can::kAutopilotStatus, hal::drivers::signal_index<can::kAutopilotStatus>("pitch")>(out.pitch_rad, 0.0);
  s.altitude_m = fit<can::kAutopilotStatus, hal::drivers::signal_index<can::kAutopilotStatus>("altitude")>(out.altitude_m, 0.0);
  return s;
}

}  // namespace divepilot::app
