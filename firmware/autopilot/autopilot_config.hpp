#pragma once
#include <cstdint>
// Everything the core needs to design its laws at start-up, in SI units (metres, seconds,
// radians): the design model, the selected law and its parameters, the observer, the actuator
// models, the water and the envelope. Plain values; loaded from TOML by app/config
// (load_autopilot_config), which documents every key.

#include <optional>
#include <tuple>

#include "autopilot/laws.hpp"
#include "cycle/mode.hpp"
#include "control/actuator_model/stern_plane_servo.hpp"
#include "control/actuator_model/thruster_shaft.hpp"
#include "control/observer/full_order_observer.hpp"
#include "control/observer/luenberger_observer.hpp"
#include "control/observer/state_source.hpp"
#include "core/poles.hpp"
#include "guidance/mission.hpp"
#include "model/dive_plane_model.hpp"
#include "model/heave_pitch_model.hpp"
#include "safety/failsafe_policy.hpp"
#include "safety/health_monitor.hpp"

namespace divepilot::autopilot {

using control::StateSource;

struct WaterConfig {
  double density_kg_m3{1025.0};      // sea water
  double surface_pressure_pa{101325.0};
  double gravity_m_s2{9.80665};
};

// Envelope protection: applied whatever the commands. The one max-depth and
// min-altitude limits: the health monitor's copies (health.max_depth_m, health.min_altitude_m)
// are overwritten from these in Autopilot::init.
struct EnvelopeConfig {
  double max_depth_m{100.0};         // depth set points beyond are clipped (and flagged); the
                                     // max_depth fault (now or predicted) aborts
  double min_depth_m{0.0};           // mission set points shallower are clipped (SURFACE/ABORT are not)
  // Set points are clipped this far above max_depth_m, so a vehicle holding the deepest allowed
  // set point (with its overshoot, waves and sensor noise) does not trip its own max-depth abort.
  double setpoint_margin_m{2.0};
  double max_pitch_rad{0.5235987755982988};  // 30 deg: pitch set points are limited to +-this
  double min_altitude_m{3.0};        // over the seabed while an echo sounder has lock; <= 0: off
  double min_altitude_margin_m{0.5}; // the depth target stays above z + altitude - min_altitude - margin
  // envelope.min_altitude_preview_s: > 0, the depth target also stays above the seabed the beam
  // ahead sees (HealthReport::ahead_seabed_*) and above the seabed extrapolated this long ahead at
  // the speed through the water along the slope between the two beams' points (rising only), each
  // minus the same: the climb starts before a rising seabed is under the vehicle. 0: the seabed
  // under the vehicle alone.
  double min_altitude_preview_s{5.0};
};

// Only the mission computer's set-point age is left here (the flight binary resynchronises its
// alive counter after this silence); sensor staleness is the health monitor's (health).
struct TimeoutConfig {
  double setpoint_stale_s{2.0};      // the mission computer sends at 10 Hz
};

// How ABORT flies (safety/failsafe_policy.hpp chooses the style from the faults): the law in
// PITCH style at the rise pitch with the depth error held at zero, or without the gyro a fixed
// nose-up plane. Signs: pitch is nose-up positive; the plane's nose-up sign is taken from the
// design model (q' = ... + b delta: nose up needs sign(delta) = sign(b); b < 0 for REMUS and
// Cristi1990, so the fallback plane is negative, trailing edge up).
struct AbortConfig {
  double rise_pitch_rad{0.2617993877991494};      // 15 deg nose up
  std::optional<double> rpm{};                    // absent: start.cruise_rpm
  double jammed_rpm{0.0};   // plane jammed: a plane stuck nose-down drives the vehicle down with any
                            // thrust; buoyancy alone rises whatever the angle it stuck at
  double fallback_plane_rad{0.17453292519943295};  // 10 deg, magnitude; applied nose-up
};

// SURFACE: the normal law to depth 0 (shaped by guidance when enabled); at the surface for
// hold_s it ends in IDLE when then_idle.
struct SurfaceConfig {
  double depth_m{0.5};               // shallower than this is at the surface (also ABORT's disarm)
  double hold_s{5.0};
  bool then_idle{true};
};

// Depth reference shaping (Chockalingam's command generator, guidance/command_generator.hpp): when
// enabled, the law tracks lambda^4/(s+lambda)^4 of the rate-limited set point instead of the raw
// step, which bounds the dive rate and with it the pitch angle the law asks for.
struct GuidanceConfig {
  bool enabled{false};               // off: the law sees set-point steps (Cristi1990's experiments)
  double lambda_rad_s{0.3};
  double max_depth_rate_m_s{0.5};
  // The steepest pitch the depth loop may ask for (guidance.max_pitch_deg): the PID cascade's
  // pitch set point limit; never more than envelope.max_pitch_deg.
  double max_pitch_rad{0.3490658503988659};  // 20 deg
  // guidance.degraded_max_pitch_deg: the steepest dive while the law flies on the depth-only
  // observer (gyro lost, failsafe.attitude_lost = "degrade"), whose pitch estimate is poorer the
  // steeper the dive; 0: max_pitch_rad. It lowers the depth-rate limit, U sin(this), and the
  // fixed floor max_depth_rate_m_s with it in the same ratio.
  double degraded_max_pitch_rad{0.0};
  // guidance.speed_per_rpm_m_s: the vehicle's speed through the water per shaft rpm at steady
  // speed (U = k n: the propeller's thrust Xprop n|n| balances the hull's drag Xu|u| u|u| at
  // steady speed, as in Prestero's REMUS 100 model the simulator flies: 1500 rpm gives 1.5463 m/s,
  // 1940 rpm 2.0 m/s, the same k). The depth-rate limit is raised to what the vehicle can do at
  // its present speed, U sin(max_pitch), whenever that is above max_depth_rate_m_s, which stays
  // the floor. U is the speed log's while it is valid (safety.speed_log.fitted), else k times the
  // thruster model's rpm when k > 0 (speed_estimate.hpp); with neither, the fixed limit alone.
  double speed_per_rpm_m_s{0.0};
};

// [speed]: how the thruster is commanded in the flying modes (ABORT keeps its own thrust, a
// mission leg its own rpm). "rpm": start.cruise_rpm, fixed (the default). "pi": the speed loop
// (control/speed/speed_loop.hpp) on the mission computer's speed set point (its SETPOINT frame's
// speed, while fresh and > 0; before the first, and at 0, k x start.cruise_rpm), fed back by
// the speed through the water (the speed log's, else the rpm estimate: then the feedforward).
struct SpeedConfig {
  bool pi{false};
  double kp_rpm_s_per_m{0.0};
  double ki_rpm_per_m{0.0};
  double setpoint_weight{1.0};  // b of kp (b u_d - u)
};

struct MissionStartConfig {
  Mode mode{Mode::idle};             // mode after BOOT: idle, armed, depth or pitch (SIL: armed)
  bool fly_mission{false};           // after BOOT: fly the configured mission (start.mode = "mission")
  double depth_setpoint_m{0.0};      // set point before the first set-point frame
  double cruise_rpm{0.0};            // thruster command in the active modes
};

enum class ObserverModel : std::uint8_t { three_state, four_state, automatic };

struct AutopilotConfig {
  double cycle_period_s{0.02};
  Law law{law_id<control::SmcLaw>};
  StateSource state_source{StateSource::measured};
  model::DivePlaneModel model{};     // x = [q, theta, z], SI: z in m, u0 in m/s
  // Every law's own table (laws.hpp), read and designed by the law's descriptor: params<L>().
  Laws::Params laws{};
  core::Poles<3> observer_poles{-4.5, -4.75, -4.95};
  // observer.model: the 3-state observer on `model` (Cristi1990) or the full-order one on the
  // 4-state heave-pitch model (control/observer/full_order_observer.hpp), which also estimates the
  // heave velocity w and then runs instead of the 3-state one; "auto" (the default): the 4-state
  // one when the law or the fallback flies on its estimate (runs_four_state_observer, law_table.hpp).
  ObserverModel observer_model{ObserverModel::automatic};
  model::HeavePitchModel heave_pitch_model{};          // [vehicle.heave_pitch_model]
  core::Poles<4> observer_poles_4{-1.0, -1.2, -1.4, -1.6};  // observer.poles_4state_per_s
  double observer_offset_pole{-0.3};  // observer.plane_offset_pole_per_s (full_order_observer.hpp)
  // observer.depth_only_gain = "kalman" and [observer.kalman]: the 4-state observer that runs on
  // depth alone takes a steady-state Kalman gain from these noises instead of the poles.
  control::DepthOnlyKalman observer_kalman{};
  // observer.max_coast_s: how long the 4-state observer predicts without its measurements before
  // it holds (control/observer/full_order_observer.hpp); about half a doubling time of REMUS 100's
  // unstable pitch pair at cruise.
  double observer_max_coast_s{1.0};
  control::MeasuredChannels measured{};
  // The law a failsafe falls back to (failsafe.fallback_law: slow plane, lost servo feedback,
  // repeated overruns): a role, not a law.
  Law fallback_law{law_id<control::SmcLaw>};
  control::SternPlaneServoParams stern_plane{};
  control::ThrusterShaftParams thruster{};
  WaterConfig water{};
  EnvelopeConfig envelope{};
  GuidanceConfig guidance{};
  SpeedConfig speed{};
  TimeoutConfig timeouts{};
  MissionStartConfig start{};
  safety::HealthConfig health{};     // period_s, max_depth_m, min_altitude_m follow cycle/envelope
  safety::FailsafeConfig failsafe{};
  AbortConfig abort{};
  SurfaceConfig surface{};
  guidance::Mission mission{};       // empty: set points from the mission computer

  template <class L>
  [[nodiscard]] typename L::Params& params() noexcept {
    return std::get<kLawIndex<L>>(laws);
  }
  template <class L>
  [[nodiscard]] const typename L::Params& params() const noexcept {
    return std::get<kLawIndex<L>>(laws);
  }
  // smc.plane_limit_rad: the limit every law's plane command is held within.
  [[nodiscard]] double plane_limit_rad() const noexcept { return params<control::SmcLaw>().gains.plane_limit_rad; }
  // The steepest pitch the depth loop may ask for: guidance.max_pitch_deg within the envelope's.
  [[nodiscard]] double depth_loop_max_pitch_rad() const noexcept {
    return guidance.max_pitch_rad < envelope.max_pitch_rad ? guidance.max_pitch_rad : envelope.max_pitch_rad;
  }
  // ... and on the depth-only observer.
  [[nodiscard]] double degraded_depth_loop_max_pitch_rad() const noexcept {
    const double full = depth_loop_max_pitch_rad();
    return guidance.degraded_max_pitch_rad > 0.0 && guidance.degraded_max_pitch_rad < full
               ? guidance.degraded_max_pitch_rad
               : full;
  }
};

}  // namespace divepilot::autopilot
