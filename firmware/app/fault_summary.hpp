#pragma once
// AUTOPILOT_STATUS.faults: the 32 faults of cycle/fault_id.hpp folded into the 12 groups of the
// status frame (hal::can::StatusFaultGroup; the grouping is documented in message_set.hpp). In
// safety terms the groups follow what the vehicle loses: its depth, its attitude, its plane, its
// propulsion (and the speed it gives), its seabed reference, its operator, a node, the bus, its timing, its envelope, a
// sane command, or a device that says it is broken. The full set goes out in AUTOPILOT_HEALTH.

#include <array>
#include <cstdint>

#include "divepilot/hal/can/message_set.hpp"
#include "cycle/fault_id.hpp"

namespace divepilot::app {

namespace detail {
using G = hal::can::StatusFaultGroup;
using safety::FaultId;

// Indexed by FaultId; a fault added to the catalogue without a group fails to compile.
inline constexpr std::array<G, safety::kFaultCount> kFaultGroup{{
    G::kDepth,      // depth_stale
    G::kDepth,      // depth_frame_errors
    G::kDepth,      // depth_out_of_range
    G::kDepth,      // depth_jump
    G::kDepth,      // depth_stuck
    G::kAttitude,   // attitude_stale
    G::kAttitude,   // attitude_frame_errors
    G::kAttitude,   // attitude_jump
    G::kAttitude,   // attitude_stuck
    G::kServo,      // servo_stale
    G::kServo,      // servo_jammed
    G::kServo,      // servo_slow
    G::kThruster,   // thruster_stale
    G::kThruster,   // thruster_lost
    G::kAltitude,   // altitude_invalid
    G::kMission,    // mission_silent
    G::kNetwork,    // pressure_node_silent
    G::kNetwork,    // attitude_node_silent
    G::kNetwork,    // servo_node_silent
    G::kNetwork,    // thruster_node_silent
    G::kNetwork,    // echo_node_silent
    G::kNetwork,    // mission_node_silent
    G::kNetwork,    // node_not_operational
    G::kEmergency,  // device_emergency
    G::kBus,        // bus_off
    G::kBus,        // bus_error_passive
    G::kTiming,     // overruns
    G::kEnvelope,   // max_depth
    G::kEnvelope,   // min_altitude
    G::kEnvelope,   // setpoint_clipped
    G::kCommand,    // command_not_finite
    G::kThruster,   // speed_invalid: the speed the propulsion gives is the thruster group's
}};
static_assert(kFaultGroup.size() == safety::kFaultCount);
// Spot checks that the table did not shift against the catalogue.
static_assert(kFaultGroup[static_cast<std::size_t>(FaultId::mission_silent)] == G::kMission);
static_assert(kFaultGroup[static_cast<std::size_t>(FaultId::pressure_node_silent)] == G::kNetwork);
static_assert(kFaultGroup[static_cast<std::size_t>(FaultId::device_emergency)] == G::kEmergency);
static_assert(kFaultGroup[static_cast<std::size_t>(FaultId::bus_off)] == G::kBus);
static_assert(kFaultGroup[static_cast<std::size_t>(FaultId::command_not_finite)] == G::kCommand);
}  // namespace detail

[[nodiscard]] constexpr hal::can::StatusFaultGroup group_of(safety::FaultId f) noexcept {
  return detail::kFaultGroup[static_cast<std::size_t>(f)];
}

/// The 12-bit group summary of a fault set (bit n = StatusFaultGroup n).
[[nodiscard]] constexpr std::uint16_t fault_summary(safety::FaultSet faults) noexcept {
  std::uint16_t groups = 0;
  for (std::size_t i = 0; i < safety::kFaultCount; ++i) {
    if ((faults & (safety::FaultSet{1} << i)) != 0U) {
      groups = static_cast<std::uint16_t>(groups | (1U << static_cast<unsigned>(detail::kFaultGroup[i])));
    }
  }
  return groups;
}

}  // namespace divepilot::app
