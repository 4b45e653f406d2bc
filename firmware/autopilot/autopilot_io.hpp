#pragma once
// What the fixed-step core receives and returns each cycle (DESIGN.md, "The cycle", step 4).
// Plain values in SI units; each device group carries the receive time of its last accepted
// frame (stamp_s < 0: never received), so staleness is the core's to judge. The app fills these
// from the HAL drivers and turns the outputs into frames; nothing here knows about CAN.

#include <cstdint>

#include "autopilot/mode.hpp"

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

struct MissionSetpointInput {
  double depth_m{0.0};
  double altitude_m{0.0};
  double speed_m_s{0.0};
  double stamp_s{-1.0};
};

struct ModeRequestInput {
  Mode mode{Mode::idle};
  double pitch_rad{0.0};  // pitch set point for Mode::pitch
  double stamp_s{-1.0};
};

struct BusHealth {
  bool bus_off{false};
  bool error_passive{false};
  std::uint32_t missing_frames{0};  // bit per device whose frame did not arrive this cycle
};

struct Inputs {
  double time_s{0.0};  // start of this cycle on the flight clock
  std::uint32_t cycle{0};
  PressureInput pressure;
  AttitudeInput attitude;
  ServoFeedbackInput servo;
  ThrusterFeedbackInput thruster;
  EchoSounderInput echo_forward;
  EchoSounderInput echo_aft;
  MissionSetpointInput setpoint;
  ModeRequestInput mode_request;
  BusHealth bus;
};

struct Outputs {
  // Commands.
  double plane_cmd_rad{0.0};
  double thruster_cmd_rpm{0.0};
  // Status (AUTOPILOT_STATUS frame) and log.
  Mode mode{Mode::idle};
  std::uint16_t faults{0};        // bit set of active faults (see autopilot/faults.hpp when present)
  double depth_m{0.0};            // measured depth from pressure
  double pitch_rad{0.0};
  double altitude_m{0.0};         // forward echo sounder's range while it has lock, else 0
  // Estimates and internals, for the log.
  double depth_setpoint_m{0.0};   // the set point in force (after envelope clipping)
  double depth_reference_m{0.0};  // what the law tracks: the shaped set point (= set point without guidance)
  double est_pitch_rate_rad_s{0.0};
  double est_pitch_rad{0.0};
  double est_depth_m{0.0};
  double sigma{0.0};              // sliding variable (0 for laws without one)
  double plane_expected_rad{0.0}; // the actuator model's prediction of the actual angle
  double thruster_expected_rpm{0.0};
  bool plane_saturated{false};
};

}  // namespace divepilot::autopilot
