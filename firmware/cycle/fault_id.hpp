#pragma once
// The catalogue of every fault the autopilot detects: one bit each in a 32-bit FaultSet (the
// AUTOPILOT_HEALTH frame, the log's `faults` column, the SIL metrics), a name (log and metrics),
// and the CiA 301 emergency error code the autopilot sends in its EMCY frame when the fault is
// raised (vendor bytes: fault id, times raised). Codes follow CiA 301 Table 21: 0x8100
// communication, 0x8120 error passive, 0x8130 heartbeat (life guard), 0x8140 bus off, 0x8200
// protocol (CRC/counter), 0x6100 internal software, 0x5000 device hardware, 0xFF00 device
// specific (vehicle envelope).

#include <array>
#include <cstdint>

namespace divepilot::safety {

using FaultSet = std::uint32_t;

enum class FaultId : std::uint8_t {
  depth_stale = 0,           // no valid pressure frame within the staleness limit
  depth_frame_errors,        // pressure frames rejected (CRC, counter, range incl. NaN payloads, invalid)
  depth_out_of_range,        // physical range of depth (above the surface, below the rating)
  depth_jump,                // a change no vehicle can make in one cycle (5 m in 20 ms)
  depth_stuck,               // no change for the configured time while noise is expected
  attitude_stale,
  attitude_frame_errors,
  attitude_jump,
  attitude_stuck,
  servo_stale,               // no stern-plane feedback
  servo_jammed,              // the plane does not move although the actuator model says it should
  servo_slow,                // it moves, but lags the model beyond the tolerance
  thruster_stale,
  thruster_lost,             // shaft speed far below the model's prediction
  altitude_invalid,          // no echo sounder with bottom lock (matters in ALTITUDE and for min altitude)
  mission_silent,            // no valid mission computer frame for the configured time
  pressure_node_silent,      // heartbeat timeout (0x700 + node) of the pressure sensor node
  attitude_node_silent,
  servo_node_silent,
  thruster_node_silent,
  echo_node_silent,          // either echo sounder
  mission_node_silent,
  node_not_operational,      // a heartbeat reports an NMT state other than operational
  device_emergency,          // an EMCY frame with a non-zero error code from a device
  bus_off,
  bus_error_passive,
  overruns,                  // repeated cycle overruns within the monitoring window
  max_depth,                 // deeper than the limit, or predicted to be within the horizon
  min_altitude,              // closer to the seabed than allowed (echo sounders valid)
  setpoint_clipped,          // a depth set point beyond the envelope was clipped
  command_not_finite,        // a law returned NaN/Inf: plane neutral for that cycle
  // A fitted speed log gives no usable speed: stale, rejected frames, non-finite or outside its
  // plausible range, or its node silent. One fault for all: the reaction is the same (the speed
  // falls back to the rpm estimate), and the FaultSet's last bit is all there is.
  speed_invalid,
  count
};
inline constexpr std::size_t kFaultCount = static_cast<std::size_t>(FaultId::count);
static_assert(kFaultCount <= 32, "FaultSet has 32 bits");

[[nodiscard]] constexpr FaultSet bit(FaultId f) noexcept { return FaultSet{1} << static_cast<unsigned>(f); }
[[nodiscard]] constexpr bool has(FaultSet s, FaultId f) noexcept { return (s & bit(f)) != 0U; }

struct FaultInfo {
  const char* name;
  std::uint16_t emcy_code;
};

inline constexpr std::array<FaultInfo, kFaultCount> kFaultInfo{{
    {"depth_stale", 0x8100},
    {"depth_frame_errors", 0x8200},
    {"depth_out_of_range", 0x5000},
    {"depth_jump", 0x5000},
    {"depth_stuck", 0x5000},
    {"attitude_stale", 0x8100},
    {"attitude_frame_errors", 0x8200},
    {"attitude_jump", 0x5000},
    {"attitude_stuck", 0x5000},
    {"servo_stale", 0x8100},
    {"servo_jammed", 0x5000},
    {"servo_slow", 0x5000},
    {"thruster_stale", 0x8100},
    {"thruster_lost", 0x5000},
    {"altitude_invalid", 0x5000},
    {"mission_silent", 0x8100},
    {"pressure_node_silent", 0x8130},
    {"attitude_node_silent", 0x8130},
    {"servo_node_silent", 0x8130},
    {"thruster_node_silent", 0x8130},
    {"echo_node_silent", 0x8130},
    {"mission_node_silent", 0x8130},
    {"node_not_operational", 0x8100},
    {"device_emergency", 0x9000},
    {"bus_off", 0x8140},
    {"bus_error_passive", 0x8120},
    {"overruns", 0x6100},
    {"max_depth", 0xFF01},
    {"min_altitude", 0xFF02},
    {"setpoint_clipped", 0xFF03},
    {"command_not_finite", 0x6100},
    {"speed_invalid", 0x8100},
}};

[[nodiscard]] constexpr const char* to_string(FaultId f) noexcept {
  return f < FaultId::count ? kFaultInfo[static_cast<std::size_t>(f)].name : "?";
}

}  // namespace divepilot::safety
