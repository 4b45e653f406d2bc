#pragma once
// The fixed-step core: one call per cycle turns the devices' latest accepted values into plane
// and thruster commands (DESIGN.md, "The cycle", step 4): measurements -> observer -> mode and
// set point -> selected law -> actuator models -> outputs. All laws are designed once in init();
// step() is noexcept, allocation-free and bounded in time.

#include <optional>

#include "autopilot/autopilot_config.hpp"
#include "autopilot/autopilot_io.hpp"
#include "control/actuator_model/stern_plane_servo.hpp"
#include "control/actuator_model/thruster_shaft.hpp"
#include "control/adaptive_smc/adaptive_sliding_mode.hpp"
#include "control/observer/luenberger_observer.hpp"
#include "control/self_tuning/self_tuning_smc.hpp"
#include "control/smc/sliding_mode_controller.hpp"
#include "core/design_status.hpp"
#include "guidance/command_generator.hpp"

namespace divepilot::autopilot {

class Autopilot {
 public:
  /// Designs the selected law, the observer and the actuator models. On failure the autopilot
  /// must not be stepped; the status says which design failed.
  [[nodiscard]] core::DesignStatus init(const AutopilotConfig& config) noexcept;

  [[nodiscard]] Outputs step(const Inputs& in) noexcept;

  /// The commands of an orderly stop (plane neutral, thruster stopped) with the last status.
  [[nodiscard]] Outputs stopped() const noexcept;

  [[nodiscard]] const AutopilotConfig& config() const noexcept { return config_; }
  [[nodiscard]] Mode mode() const noexcept { return mode_; }

 private:
  [[nodiscard]] double depth_from_pressure(double pressure_pa) const noexcept;
  [[nodiscard]] double law_step(const model::StateVector& error, double q_measured) noexcept;

  AutopilotConfig config_{};
  std::optional<control::LuenbergerObserver> observer_;
  std::optional<control::SlidingModeController> smc_;
  std::optional<control::AdaptiveSlidingModeController> adaptive_;
  std::optional<control::SelfTuningSmc> self_tuning_;
  std::optional<control::SternPlaneServo> servo_model_;
  std::optional<control::ThrusterShaft> thruster_model_;
  guidance::CommandGenerator generator_;
  bool generator_primed_{false};  // restarted from the present depth on entering an active mode

  Mode mode_{Mode::idle};
  double depth_setpoint_m_{0.0};
  double last_mode_request_stamp_s_{-1.0};
  double previous_plane_rad_{0.0};  // the angle flown over the last cycle (actuator model)
  Outputs last_{};
};

}  // namespace divepilot::autopilot
