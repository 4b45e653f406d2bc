#pragma once
// Autopilot modes. The numbering is the one on the bus (AUTOPILOT_STATUS.mode and
// MISSION_MODE.mode_request, hal::AutopilotMode), so the app converts by value.

#include <cstdint>

namespace divepilot::autopilot {

enum class Mode : std::uint8_t {
  idle = 0,      // disarmed: plane neutral, thruster stopped
  depth = 1,     // hold the depth set point
  altitude = 2,  // hold the altitude over the seabed
  pitch = 3,     // hold the pitch set point
  surface = 4,   // rise to the surface
  failsafe = 5,  // a fault forced the safe reaction
};

[[nodiscard]] constexpr const char* to_string(Mode m) noexcept {
  switch (m) {
    case Mode::idle: return "IDLE";
    case Mode::depth: return "DEPTH";
    case Mode::altitude: return "ALTITUDE";
    case Mode::pitch: return "PITCH";
    case Mode::surface: return "SURFACE";
    case Mode::failsafe: return "FAILSAFE";
  }
  return "?";
}

}  // namespace divepilot::autopilot
