#pragma once
// Autopilot modes and the mission computer's mode requests. The numbering is the one on the bus
// (AUTOPILOT_STATUS.mode, MISSION_MODE.mode_request; hal::AutopilotMode, hal::ModeRequest), so the
// app converts by value.
//
//   BOOT -> IDLE (disarmed: plane neutral, thrust zero) -> ARMED (plane neutral, thrust zero,
//   ready) -> DEPTH / ALTITUDE / PITCH (the mission legs) -> SURFACE (orderly rise) or ABORT (a
//   failsafe: rise however the faults allow). DEGRADED is not a mode but a flag beside it
//   (Outputs::degraded): the vehicle keeps its mode on a reduced configuration (observer instead
//   of the gyro, the plain SMC instead of an adaptive law).

#include <cstdint>

namespace divepilot::autopilot {

enum class Mode : std::uint8_t {
  boot = 0,      // designing, waiting for the first valid sensor frames
  idle = 1,      // disarmed
  armed = 2,     // armed, holding neutral, waiting for a mission mode
  depth = 3,     // hold the depth set point
  altitude = 4,  // hold the altitude set point over the seabed
  pitch = 5,     // hold the pitch set point
  surface = 6,   // orderly rise to the surface (mission end, a request, a lost mission link)
  abort = 7,     // failsafe rise (faults); left only by a disarm request once at the surface
};
inline constexpr std::uint8_t kModeCount = 8;

[[nodiscard]] constexpr const char* to_string(Mode m) noexcept {
  switch (m) {
    case Mode::boot: return "BOOT";
    case Mode::idle: return "IDLE";
    case Mode::armed: return "ARMED";
    case Mode::depth: return "DEPTH";
    case Mode::altitude: return "ALTITUDE";
    case Mode::pitch: return "PITCH";
    case Mode::surface: return "SURFACE";
    case Mode::abort: return "ABORT";
  }
  return "?";
}

// What the mission computer may ask for (MISSION_MODE.mode_request). 0 asks for nothing (a
// mission computer that only streams set points).
enum class ModeRequest : std::uint8_t {
  none = 0,
  disarm = 1,         // -> IDLE
  arm = 2,            // IDLE -> ARMED
  depth = 3,          // ARMED or a mission mode -> DEPTH
  altitude = 4,       // -> ALTITUDE (needs a valid echo sounder)
  pitch = 5,          // -> PITCH
  surface = 6,        // -> SURFACE
  abort = 7,          // -> ABORT
  start_mission = 8,  // ARMED -> fly the legs of the configured mission
};
inline constexpr std::uint8_t kModeRequestCount = 9;

[[nodiscard]] constexpr const char* to_string(ModeRequest r) noexcept {
  switch (r) {
    case ModeRequest::none: return "none";
    case ModeRequest::disarm: return "disarm";
    case ModeRequest::arm: return "arm";
    case ModeRequest::depth: return "depth";
    case ModeRequest::altitude: return "altitude";
    case ModeRequest::pitch: return "pitch";
    case ModeRequest::surface: return "surface";
    case ModeRequest::abort: return "abort";
    case ModeRequest::start_mission: return "start_mission";
  }
  return "?";
}

}  // namespace divepilot::autopilot
