#pragma once

// The typed, time-stamped values the drivers hand to the core and take from it: plain structs in SI
// units (unit in every name), no dependency on CAN or on the firmware. A driver updates a reading
// only from a frame that passed every check, so `stamp` is the receive time of the last GOOD frame
// and staleness is `now - stamp`; whether anything was ever received is the driver's has_value()
// (a lockstep run starts at t = 0, so a zero stamp can be a real one).

#include <cstdint>

#include "divepilot/hal/autopilot_mode.hpp"
#include "divepilot/hal/time.hpp"

namespace divepilot::hal {

// ---- inputs from the devices ---------------------------------------------------------------------
struct PressureReading {
  Nanoseconds stamp{0};
  double pressure_pa{0};
  double temperature_degc{0};
  std::uint8_t device_status{0};  // bit1: degraded (bit0, invalid, never reaches a reading)
};

struct AttitudeReading {
  Nanoseconds stamp{0};
  double pitch_rate_rad_s{0};
  double pitch_rad{0};
  double roll_rate_rad_s{0};
  std::uint8_t device_status{0};
};

struct SternServoFeedback {
  Nanoseconds stamp{0};
  double angle_rad{0};
  double current_a{0};
  std::uint8_t device_status{0};
};

struct ThrusterFeedback {
  Nanoseconds stamp{0};
  double speed_rpm{0};
  double current_a{0};
  std::uint8_t device_status{0};
};

struct EchoSounderReading {
  Nanoseconds stamp{0};
  double range_m{0};
  double quality_percent{0};  // 0: no bottom lock
  std::uint8_t device_status{0};
};

// ---- requests from the mission computer --------------------------------------------------------
struct MissionSetpoints {
  Nanoseconds stamp{0};
  double depth_m{0};
  double altitude_m{0};
  double speed_m_s{0};
};

struct MissionModeRequest {
  Nanoseconds stamp{0};
  ModeRequestCode mode{ModeRequestCode::kNone};
  double pitch_rad{0};
};

// ---- outputs of the core -------------------------------------------------------------------------
struct SternServoCommand {
  Nanoseconds stamp{0};  // receive time when decoded by the device side; ignored when encoding
  double angle_rad{0};
};

struct ThrusterCommand {
  Nanoseconds stamp{0};
  double speed_rpm{0};
};

struct AutopilotStatus {
  Nanoseconds stamp{0};
  AutopilotMode mode{AutopilotMode::kBoot};
  std::uint16_t faults{0};        // 12 bits on the bus
  std::uint8_t cycle_counter{0};  // low byte of the cycle count
  double depth_m{0};
  double pitch_rad{0};
  double altitude_m{0};
};

}  // namespace divepilot::hal
