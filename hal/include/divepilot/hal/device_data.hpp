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

struct SpeedLogReading {
  Nanoseconds stamp{0};
  double speed_m_s{0};  // forward speed through the water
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
  std::uint16_t faults{0};        // 12 bits on the bus: fault GROUPS (can::StatusFaultGroup)
  std::uint8_t cycle_counter{0};  // low byte of the cycle count
  double depth_m{0};
  double pitch_rad{0};
  double altitude_m{0};
};

// AUTOPILOT_HEALTH: every fault and the latest transition/rejection (message_set.hpp has the layout).
struct AutopilotHealth {
  Nanoseconds stamp{0};
  std::uint32_t faults{0};                 // bit n = firmware FaultId n
  bool degraded{false};
  std::uint8_t cause{0};                   // autopilot::TransitionCause by value, of the last change
  std::uint8_t rejected{0};                // autopilot::RejectReason by value, of the last refusal
  std::uint8_t mission_leg{0};
  std::uint8_t cause_fault{127};           // FaultId when cause = fault; can::kNoCauseFault (127) none
  ModeRequestCode rejected_request{ModeRequestCode::kNone};
  AutopilotMode previous_mode{AutopilotMode::kBoot};
};

// EMCY_AUTOPILOT: one raised fault (or the error reset, error_code 0).
struct AutopilotEmergency {
  Nanoseconds stamp{0};
  std::uint16_t error_code{0};     // CiA 301 code of the fault (cycle/fault_id.hpp); 0 error reset
  std::uint8_t error_register{0};  // CiA 301 0x1001 of the faults active when sent
  std::uint8_t fault_id{0xFF};     // 0xFF with the error reset
  std::uint8_t times_raised{0};    // saturating at 255
};

// ---- network management of the other nodes -------------------------------------------------------
// What the autopilot last heard from one node: its heartbeat (0x700 + id) and its emergency
// (0x080 + id). Stamps are receive times of the last well-formed frame; has_* false: never heard.
struct NodeStatus {
  Nanoseconds heartbeat_stamp{0};
  bool has_heartbeat{false};
  std::uint8_t nmt_state{0};      // CiA 301: 0 boot-up, 4 stopped, 5 operational, 127 pre-operational
  Nanoseconds emcy_stamp{0};
  bool has_emcy{false};
  std::uint16_t emcy_code{0};     // 0: error reset
  std::uint8_t emcy_register{0};
  std::uint64_t emcy_vendor{0};   // 40 bits, device specific
};

}  // namespace divepilot::hal
