#pragma once

#include <cstdint>

namespace divepilot::hal {

// The mode numbering on the bus (AUTOPILOT_STATUS.mode), the core's autopilot::Mode by value.
enum class AutopilotMode : std::uint8_t {
  kBoot = 0, kIdle = 1, kArmed = 2, kDepth = 3, kAltitude = 4, kPitch = 5, kSurface = 6, kAbort = 7
};

// MISSION_MODE.mode_request, the core's autopilot::ModeRequest by value.
enum class ModeRequestCode : std::uint8_t {
  kNone = 0, kDisarm = 1, kArm = 2, kDepth = 3, kAltitude = 4, kPitch = 5, kSurface = 6, kAbort = 7, kStartMission = 8
};

}  // namespace divepilot::hal
