#pragma once

#include <cstdint>

namespace divepilot::hal {

// The mode numbering on the bus (AUTOPILOT_STATUS.mode, MISSION_MODE.mode_request).
enum class AutopilotMode : std::uint8_t { kIdle = 0, kDepth = 1, kAltitude = 2, kPitch = 3, kSurface = 4, kFailsafe = 5 };

}  // namespace divepilot::hal
