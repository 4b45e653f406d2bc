#pragma once
// Everything the core needs to design its laws at start-up, in SI units (metres, seconds,
// radians): the design model, the selected law and its parameters, the observer, the actuator
// models, the water and the envelope. Plain values; loaded from TOML by app/config
// (load_autopilot_config), which documents every key.

#include "autopilot/mode.hpp"
#include "control/actuator_model/stern_plane_servo.hpp"
#include "control/actuator_model/thruster_shaft.hpp"
#include "control/adaptive_smc/adaptive_sliding_mode.hpp"
#include "control/observer/luenberger_observer.hpp"
#include "control/observer/state_source.hpp"
#include "control/self_tuning/self_tuning_smc.hpp"
#include "control/smc/sliding_mode_controller.hpp"
#include "core/poles.hpp"
#include "model/dive_plane_model.hpp"

namespace divepilot::autopilot {

enum class Law : std::uint8_t { smc, adaptive_smc, self_tuning_smc };
using control::StateSource;

[[nodiscard]] constexpr const char* to_string(Law l) noexcept {
  switch (l) {
    case Law::smc: return "smc";
    case Law::adaptive_smc: return "adaptive_smc";
    case Law::self_tuning_smc: return "self_tuning_smc";
  }
  return "?";
}

struct WaterConfig {
  double density_kg_m3{1025.0};      // sea water
  double surface_pressure_pa{101325.0};
  double gravity_m_s2{9.80665};
};

struct EnvelopeConfig {
  double max_depth_m{100.0};         // depth set points beyond are clipped (and flagged)
  double min_depth_m{0.0};
};

struct TimeoutConfig {
  double sensor_stale_s{0.1};        // 5 cycles at 50 Hz
  double setpoint_stale_s{2.0};      // the mission computer sends at 10 Hz
};

// Depth reference shaping (seed 3's command generator, guidance/command_generator.hpp): when
// enabled, the law tracks lambda^4/(s+lambda)^4 of the rate-limited set point instead of the raw
// step, which bounds the dive rate and with it the pitch angle the law asks for.
struct GuidanceConfig {
  bool enabled{false};               // off: the law sees set-point steps (seed 1's experiments)
  double lambda_rad_s{0.3};
  double max_depth_rate_m_s{0.5};
};

struct MissionStartConfig {
  Mode mode{Mode::idle};             // mode before the first mode request (SIL: depth)
  double depth_setpoint_m{0.0};      // set point before the first set-point frame
  double cruise_rpm{0.0};            // thruster command in the active modes
};

struct AutopilotConfig {
  double cycle_period_s{0.02};
  Law law{Law::smc};
  StateSource state_source{StateSource::measured};
  model::DivePlaneModel model{};     // x = [q, theta, z], SI: z in m, u0 in m/s
  core::Poles<3> smc_poles{0.0, -0.25, -0.27};
  control::SlidingModeGains smc{};
  core::Poles<3> observer_poles{-4.5, -4.75, -4.95};
  control::MeasuredChannels measured{};
  core::Poles<3> adaptive_poles{-0.5, -0.25, -0.27};  // first: lambda of the surface
  control::AdaptiveSmcGains adaptive{};
  control::SelfTuningConfig identification{};  // period_s, u0 and poles follow cycle/model/smc
  control::SternPlaneServoParams stern_plane{};
  control::ThrusterShaftParams thruster{};
  WaterConfig water{};
  EnvelopeConfig envelope{};
  GuidanceConfig guidance{};
  TimeoutConfig timeouts{};
  MissionStartConfig start{};
};

}  // namespace divepilot::autopilot
