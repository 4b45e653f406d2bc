#pragma once
// What the fixed-step core receives and returns each cycle (docs/architecture.md, "The cycle",
// step 4). Plain values in SI units; each device group carries the receive time of its last
// accepted frame (stamp_s < 0: never received), so staleness is the core's to judge. The app
// fills these from the HAL drivers and turns the outputs into frames; nothing here knows about
// CAN.

#include <array>
#include <cstdint>

#include "cycle/mode.hpp"
#include "cycle/transition.hpp"
#include "cycle/fault_id.hpp"

namespace divepilot::autopilot {

struct PressureInput {
  double pressure_pa{0.0};  // absolute
  double temperature_degc{0.0};
  double stamp_s{-1.0};
};

struct AttitudeInput {
  double pitch_rad{0.0};         // nose up positive
  double pitch_rate_rad_s{0.0};  // q
  double stamp_s{-1.0};
};

struct ServoFeedbackInput {
  double angle_rad{0.0};  // actual stern-plane angle
  double stamp_s{-1.0};
};

struct ThrusterFeedbackInput {
  double speed_rpm{0.0};
  double stamp_s{-1.0};
};

struct EchoSounderInput {
  double range_m{0.0};
  double quality_percent{0.0};  // 0: no bottom lock
  double stamp_s{-1.0};
};

struct SpeedLogInput {
  double speed_m_s{0.0};  // forward speed through the water
  double stamp_s{-1.0};
};

struct MissionSetpointInput {
  double depth_m{0.0};
  double altitude_m{0.0};
  double speed_m_s{0.0};
  double stamp_s{-1.0};
};

struct ModeRequestInput {
  ModeRequest request{ModeRequest::none};  // the driver only passes frames with a good CRC and counter
  double pitch_rad{0.0};  // pitch set point for ModeRequest::pitch
  double stamp_s{-1.0};   // a new stamp is a new request frame; the same stamp is the same frame
};

struct BusHealth {
  bool bus_off{false};
  bool error_passive{false};
  std::uint32_t missing_frames{0};  // bit per device whose frame did not arrive this cycle
  std::uint32_t overruns{0};        // overrun cycles so far (cumulative, up to the previous cycle)
};

// The CANopen nodes the autopilot watches, in this order (Inputs::nodes).
enum class NodeSlot : std::uint8_t {
  pressure, attitude, servo, thruster, echo_down, echo_ahead, speed_log, mission, count
};
inline constexpr std::size_t kNodeSlots = static_cast<std::size_t>(NodeSlot::count);

// Per node: its last heartbeat (0x700 + node) and its last emergency frame (0x080 + node).
struct NodeInput {
  double heartbeat_stamp_s{-1.0};  // < 0: no heartbeat yet
  std::uint8_t nmt_state{0};       // CiA 301: 0 boot-up, 4 stopped, 5 operational, 127 pre-operational
  std::uint16_t emcy_code{0};      // last EMCY error code (0: error reset / none)
  double emcy_stamp_s{-1.0};
};

// Frames each driver rejected so far (bad CRC, repeated/skipped counter, out of range, which is
// how a NaN payload arrives, malformed, device-invalid): cumulative counts, the monitors use the
// increase per cycle.
struct FrameErrorCounts {
  std::uint32_t pressure{0};
  std::uint32_t attitude{0};
  std::uint32_t servo{0};
  std::uint32_t thruster{0};
  std::uint32_t speed_log{0};
  std::uint32_t mission{0};
};

struct Inputs {
  double time_s{0.0};  // start of this cycle on the flight clock
  std::uint32_t cycle{0};
  PressureInput pressure;
  AttitudeInput attitude;
  ServoFeedbackInput servo;
  ThrusterFeedbackInput thruster;
  EchoSounderInput echo_down;   // ECHO_SOUNDER_DOWN (0x1B0): the straight-down beam
  EchoSounderInput echo_ahead;  // ECHO_SOUNDER_AHEAD (0x1B1): the beam tilted ahead of body-down
  SpeedLogInput speed_log;
  MissionSetpointInput setpoint;
  ModeRequestInput mode_request;
  BusHealth bus;
  std::array<NodeInput, kNodeSlots> nodes{};
  FrameErrorCounts frame_errors{};
};

// Where the cycle's speed through the water came from: the speed log (valid), the shaft-rpm
// estimate (guidance.speed_per_rpm_m_s > 0: no log fitted, or the fitted one invalid), or none.
enum class SpeedSource : std::uint8_t { none = 0, log = 1, rpm = 2 };
[[nodiscard]] constexpr const char* to_string(SpeedSource s) noexcept {
  return s == SpeedSource::log ? "log" : s == SpeedSource::rpm ? "rpm" : "none";
}

struct Outputs {
  // Commands.
  double plane_cmd_rad{0.0};
  double thruster_cmd_rpm{0.0};
  // Status (AUTOPILOT_STATUS frame) and log.
  Mode mode{Mode::boot};
  bool degraded{false};           // running on a reduced configuration (see mode.hpp)
  safety::FaultSet faults{0};     // active faults (cycle/fault_id.hpp)
  safety::FaultSet faults_raised{0};   // raised this cycle: one EMCY each and a log line
  safety::FaultSet faults_cleared{0};  // cleared this cycle: a log line
  // Mode change this cycle (previous_mode != mode) and why; cause_fault names the fault when
  // cause == fault.
  Mode previous_mode{Mode::boot};
  TransitionCause cause{TransitionCause::none};
  safety::FaultId cause_fault{safety::FaultId::count};
  RejectReason rejected{RejectReason::none};  // this cycle's request, if refused
  ModeRequest rejected_request{ModeRequest::none};
  std::uint8_t mission_leg{0};    // 1-based leg of the configured mission; 0: none
  double depth_m{0.0};            // measured depth from pressure
  double pitch_rad{0.0};
  double altitude_m{0.0};         // the health monitor's altitude (down beam first) while valid, else 0
  double speed_m_s{0.0};          // speed through the water guidance used (0 with source none)
  SpeedSource speed_source{SpeedSource::none};
  double speed_setpoint_m_s{0.0};  // what the speed loop flies ([speed] control = "pi"), else 0
  // Estimates and internals, for the log.
  double depth_setpoint_m{0.0};   // the set point in force (after envelope clipping)
  double max_depth_limit_m{0.0};  // the configured envelope limit (for the log and the metrics)
  double depth_rate_m_s{0.0};     // the health monitor's depth rate (max-depth prediction)
  double depth_reference_m{0.0};  // what the law tracks: the shaped set point (= set point without guidance)
  double est_pitch_rate_rad_s{0.0};
  double est_pitch_rad{0.0};
  double est_depth_m{0.0};
  double law_diagnostic{0.0};     // the law's own (ControlLaw::diagnostic: SMC surface sigma, PID pitch offset)
  double plane_expected_rad{0.0}; // the actuator model's prediction of the actual angle
  double thruster_expected_rpm{0.0};
  bool plane_saturated{false};
};

}  // namespace divepilot::autopilot
