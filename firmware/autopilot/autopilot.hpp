#pragma once
// The fixed-step core: one call per cycle turns the devices' latest accepted values into plane
// and thruster commands (docs/architecture.md, "The cycle", step 4):
//   health monitor -> failsafe policy -> mode manager (requests, failsafes, mission legs)
//   -> observer -> set point and envelope -> guidance -> selected law -> actuator models.
// All laws are designed once in init(); step() is noexcept, allocation-free and bounded in time.

#include <optional>

#include "autopilot/autopilot_config.hpp"
#include "cycle/autopilot_io.hpp"
#include "autopilot/control_law.hpp"
#include "autopilot/mode_manager.hpp"
#include "autopilot/observer_bank.hpp"
#include "autopilot/speed_estimate.hpp"
#include "control/observer/full_order_observer.hpp"
#include "control/actuator_model/stern_plane_servo.hpp"
#include "control/actuator_model/thruster_shaft.hpp"
#include "control/speed/speed_loop.hpp"
#include "core/design_status.hpp"
#include "core/low_pass.hpp"
#include "guidance/command_generator.hpp"
#include "safety/failsafe_policy.hpp"
#include "safety/health_monitor.hpp"

namespace divepilot::autopilot {

class Autopilot {
 public:
  /// Designs the selected law, the observer and the actuator models; the mode is BOOT until the
  /// first valid depth. On failure the autopilot must not be stepped; the status says which
  /// design failed.
  [[nodiscard]] core::DesignStatus init(const AutopilotConfig& config) noexcept;

  [[nodiscard]] Outputs step(const Inputs& in) noexcept;

  /// The commands of an orderly stop (plane neutral, thruster stopped) with the last status.
  [[nodiscard]] Outputs stopped() const noexcept;

  /// The configuration in force (health.period_s, max_depth_m, min_altitude_m as derived).
  [[nodiscard]] const AutopilotConfig& config() const noexcept { return config_; }
  [[nodiscard]] Mode mode() const noexcept { return modes_.mode(); }
  [[nodiscard]] const safety::HealthMonitor& health() const noexcept { return monitor_; }

 private:
  struct Targets {
    bool depth_style{true};     // false: the depth error is held at zero (PITCH, ABORT)
    double depth_m{0.0};        // after the envelope
    double pitch_rad{0.0};
    double rpm{0.0};
    bool cruise{false};         // rpm is start.cruise_rpm in a flying mode: the speed loop may fly instead
    bool clipped{false};
  };

  [[nodiscard]] double clip_depth(double target_m, bool& clipped) const noexcept;
  [[nodiscard]] double leg_error(const safety::HealthReport& h, double pitch_rad) const noexcept;
  /// The command generator's depth-rate limit: U sin(max pitch) above the configured floor, both
  /// at guidance.degraded_max_pitch_deg on the depth-only observer.
  [[nodiscard]] double depth_rate_limit(const SpeedEstimate& speed, bool on_observer) const noexcept;
  [[nodiscard]] Targets targets(const Inputs& in, const safety::HealthReport& h,
                                const safety::FailsafeActions& act) noexcept;

  AutopilotConfig config_{};
  safety::HealthMonitor monitor_{};
  ModeManager modes_{};
  ObserverBank observer_{};
  control::FullOrderObserver full_observer_{};  // observer.model = "4state"
  bool four_state_{false};
  ControlLaw law_;       // autopilot.law
  ControlLaw fallback_;  // failsafe.fallback_law, flown while the policy asks for it
  bool on_fallback_{false};
  std::optional<control::SternPlaneServo> servo_model_;
  std::optional<control::ThrusterShaft> thruster_model_;
  control::SpeedLoop speed_loop_;
  bool speed_loop_on_{false};
  double speed_setpoint_m_s_{0.0};
  guidance::CommandGenerator generator_;
  bool generator_primed_{false};  // restarted from the present depth on entering depth control

  double depth_setpoint_m_{0.0};       // the mission computer's (or start.depth_setpoint_m)
  double altitude_setpoint_m_{0.0};
  bool altitude_setpoint_known_{false};
  double pitch_request_rad_{0.0};      // MISSION_MODE's pitch set point
  double ceiling_m_{0.0};              // min-altitude depth ceiling (held while the echo is lost)
  core::LowPass seabed_rise_{1.0, 0.02};  // the seabed's rise per metre ahead (re-made at init)
  core::LowPass ceiling_rate_{1.0, 0.02};  // d(ceiling)/dt, m/s (re-made at init)
  double last_ceiling_m_{0.0};
  bool ceiling_was_known_{false};
  bool ceiling_known_{false};
  double mission_silent_since_s_{0.0};
  bool mission_silent_{false};
  // The harshest thrust style seen since ABORT began: a thruster commanded to 0 no longer looks
  // lost to the monitor, which must not bring the thrust back (none > jammed > rise).
  safety::AbortThrust abort_thrust_{safety::AbortThrust::rise};
  double previous_plane_rad_{0.0};     // the angle flown over the last cycle (actuator model)
  safety::CoreObservations observations_{};  // for the next cycle's monitor
  Outputs last_{};
};

}  // namespace divepilot::autopilot
