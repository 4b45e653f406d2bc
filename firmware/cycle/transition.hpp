#pragma once
// Why the mode changed, and why a mode request was refused. Both go into the log, the
// AUTOPILOT_HEALTH frame and the SIL metrics by these numbers and names.

#include <cstdint>

namespace divepilot::autopilot {

enum class TransitionCause : std::uint8_t {
  none = 0,
  boot_complete = 1,   // BOOT -> the configured start mode: designs done, sensors valid
  request = 2,         // a valid MISSION_MODE request
  mission_leg = 3,     // the configured mission moved to its next leg
  mission_end = 4,     // the configured mission's last leg ended -> SURFACE
  fault = 5,           // a failsafe (Outputs::cause_fault names the fault)
  mission_silent = 6,  // the mission computer went silent -> continue, then SURFACE (config)
  surfaced = 7,        // SURFACE/ABORT reached the surface -> IDLE when configured so
};

[[nodiscard]] constexpr const char* to_string(TransitionCause c) noexcept {
  switch (c) {
    case TransitionCause::none: return "none";
    case TransitionCause::boot_complete: return "boot_complete";
    case TransitionCause::request: return "request";
    case TransitionCause::mission_leg: return "mission_leg";
    case TransitionCause::mission_end: return "mission_end";
    case TransitionCause::fault: return "fault";
    case TransitionCause::mission_silent: return "mission_silent";
    case TransitionCause::surfaced: return "surfaced";
  }
  return "?";
}

enum class RejectReason : std::uint8_t {
  none = 0,
  unknown_request = 1,    // a request code outside ModeRequest
  not_armed = 2,          // a mission mode asked for from IDLE/BOOT
  illegal_transition = 3, // not allowed from the present mode (e.g. arm while in DEPTH)
  fault_active = 4,       // a fault that forbids it is active (arming without a depth sensor)
  abort_latched = 5,      // in ABORT only disarm at the surface is accepted
  no_mission = 6,         // start_mission without a configured mission
  no_altitude = 7,        // altitude mode without a valid echo sounder
};

[[nodiscard]] constexpr const char* to_string(RejectReason r) noexcept {
  switch (r) {
    case RejectReason::none: return "none";
    case RejectReason::unknown_request: return "unknown_request";
    case RejectReason::not_armed: return "not_armed";
    case RejectReason::illegal_transition: return "illegal_transition";
    case RejectReason::fault_active: return "fault_active";
    case RejectReason::abort_latched: return "abort_latched";
    case RejectReason::no_mission: return "no_mission";
    case RejectReason::no_altitude: return "no_altitude";
  }
  return "?";
}

}  // namespace divepilot::autopilot
