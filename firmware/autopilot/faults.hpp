#pragma once
// The faults the autopilot reports (AUTOPILOT_STATUS.faults, 12 bits on the bus, and the log).
// One bit each; names are what the log and the metrics show.

#include <array>
#include <cstdint>

namespace divepilot::autopilot {

enum Fault : std::uint16_t {
  kPressureStale = 1U << 0U,     // no accepted depth frame within the staleness limit
  kAttitudeStale = 1U << 1U,     // no accepted gyro/attitude frame: observer carries on (seed 1 sec. V)
  kServoStale = 1U << 2U,        // no stern-plane feedback
  kThrusterStale = 1U << 3U,     // no thruster feedback
  kSetpointStale = 1U << 4U,     // mission computer silent (last set point holds)
  kBusOff = 1U << 5U,
  kBusErrorPassive = 1U << 6U,
  kDepthClipped = 1U << 7U,      // the depth set point was beyond the envelope and was clipped
  kCommandNotFinite = 1U << 8U,  // the law returned NaN/Inf: plane neutral this cycle
};

inline constexpr std::array<const char*, 9> kFaultNames{
    "pressure_stale", "attitude_stale", "servo_stale",  "thruster_stale",     "setpoint_stale",
    "bus_off",        "bus_error_passive", "depth_clipped", "command_not_finite"};

}  // namespace divepilot::autopilot
