#include "autopilot/autopilot.hpp"

#include <cmath>
#include <limits>

#include "autopilot/law_table.hpp"
#include "autopilot/speed_estimate.hpp"
#include "control/smc/sliding_mode_design.hpp"
#include "core/saturation.hpp"
#include "cycle/fault_id.hpp"

namespace divepilot::autopilot {
namespace {

using safety::bit;
using safety::FaultId;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A frame exactly one limit old still counts: cycle times are sums of the period, so the
// difference carries rounding far below a microsecond.
bool fresh(double stamp_s, double now_s, double limit_s) noexcept {
  return stamp_s >= 0.0 && now_s - stamp_s <= limit_s + 1e-6;
}

bool law_runs(Mode m) noexcept { return m != Mode::boot && m != Mode::idle && m != Mode::armed; }

}  // namespace

core::DesignStatus Autopilot::init(const AutopilotConfig& config) noexcept {
  config_ = config;
  const double period = config.cycle_period_s;
  if (!(period > 0.0)) return core::DesignStatus::failure(core::DesignError::bad_argument, "cycle period must be > 0");
  // One key each for the limits the monitor checks and the envelope enforces. A health config
  // left at the defaults of another period gets the default hysteresis of this one (the
  // loader does the same; explicit latch settings come with the period they were made for).
  if (config_.health.period_s != period) {
    const safety::HealthConfig& h = config_.health;
    config_.health.latch = safety::default_latches(period, h.servo_jam_s, h.servo_slow_s, h.thruster_lost_s);
  }
  config_.health.period_s = period;
  config_.health.max_depth_m = config.envelope.max_depth_m;
  config_.health.min_altitude_m = config.envelope.min_altitude_m;

  four_state_ = runs_four_state_observer(config);
  if (!four_state_ && (law_entry(config.law).needs_heave_pitch_state ||
                       law_entry(config.fallback_law).needs_heave_pitch_state)) {
    return core::DesignStatus::failure(core::DesignError::bad_argument,
                                       "a law flying on the 4-state estimate needs observer.model \"auto\" or \"4state\"");
  }
  if (!four_state_) {
    if (auto st = observer_.init(config.model, config.measured, config.observer_poles, period); !st.ok()) return st;
  } else {
    if (!config.heave_pitch_model.valid_at(config.model.u0)) {
      return core::DesignStatus::failure(core::DesignError::bad_argument,
                                         "the 4-state model is not valid at the cruise speed u0 (its min/max speed)");
    }
    control::FullOrderChannels ch;
    ch.pitch_rate = config.measured.pitch_rate;
    ch.pitch = config.measured.pitch;
    ch.depth = config.measured.depth;
    ch.weights = {config.measured.weights(0), config.measured.weights(1), config.measured.weights(2)};
    const int coast = static_cast<int>(std::lround(config.observer_max_coast_s / period));
    if (auto st = full_observer_.init(config.heave_pitch_model, ch, config.observer_poles_4, config.observer_offset_pole,
                                       period, coast, config.observer_kalman); !st.ok()) {
      return st;
    }
  }

  // The fallback first: its design failing stops the start whatever the law flown.
  if (auto st = law_entry(config.fallback_law).make(config_, fallback_); !st.ok()) return st;
  if (auto st = law_entry(config.law).make(config_, law_); !st.ok()) return st;
  on_fallback_ = false;
  if (config.guidance.enabled) {
    const guidance::CommandGeneratorConfig gc{config.guidance.lambda_rad_s, config.guidance.max_depth_rate_m_s, period};
    if (auto st = generator_.init(gc, config.start.depth_setpoint_m); !st.ok()) return st;
  }
  generator_primed_ = false;
  servo_model_.emplace(config.stern_plane, period);
  thruster_model_.emplace(config.thruster, period);
  speed_loop_on_ = false;
  speed_setpoint_m_s_ = config.guidance.speed_per_rpm_m_s * config.start.cruise_rpm;
  if (config.speed.pi &&
      !speed_loop_.init({config.speed.kp_rpm_s_per_m, config.speed.ki_rpm_per_m, config.speed.setpoint_weight,
                         config.guidance.speed_per_rpm_m_s, config.thruster.rpm_min, config.thruster.rpm_max})) {
    return core::DesignStatus::failure(core::DesignError::bad_argument,
                                       "speed loop: needs guidance.speed_per_rpm_m_s > 0, gains >= 0, rpm_min < rpm_max");
  }
  monitor_.init(config_.health, config.water.density_kg_m3, config.water.surface_pressure_pa, config.water.gravity_m_s2);

  ModeManagerConfig mc;
  mc.start_mode = config.start.mode;
  mc.start_mission = config.start.fly_mission;
  mc.surface_depth_m = config.surface.depth_m;
  mc.surfaced_hold_s = config.surface.hold_s;
  mc.idle_when_surfaced = config.surface.then_idle;
  modes_.init(mc, config_.mission);

  depth_setpoint_m_ = config.start.depth_setpoint_m;
  altitude_setpoint_m_ = 0.0;
  altitude_setpoint_known_ = false;
  pitch_request_rad_ = 0.0;
  ceiling_known_ = false;
  seabed_rise_ = core::LowPass(1.0, period, 0.0);
  ceiling_rate_ = core::LowPass(1.0, period, 0.0);
  ceiling_was_known_ = false;
  last_ceiling_m_ = 0.0;
  mission_silent_ = false;
  abort_thrust_ = safety::AbortThrust::rise;
  previous_plane_rad_ = 0.0;
  observations_ = safety::CoreObservations{};
  last_ = Outputs{};
  last_.mode = Mode::boot;
  last_.previous_mode = Mode::boot;
  last_.max_depth_limit_m = config.envelope.max_depth_m;
  return core::DesignStatus::success();
}

double Autopilot::clip_depth(double target_m, bool& clipped) const noexcept {
  const EnvelopeConfig& env = config_.envelope;
  double t = target_m;
  const double deepest = env.max_depth_m - env.setpoint_margin_m;
  if (t > deepest || t < env.min_depth_m) {
    t = core::clamp(t, env.min_depth_m, deepest);
    clipped = true;
  }
  // The seabed beats the minimum depth: the ceiling may be shallower than min_depth_m.
  if (ceiling_known_ && t > ceiling_m_) {
    t = ceiling_m_;
    clipped = true;
  }
  return t;
}

// The settling measure of the leg in flight (MissionRunner::step): measured minus the target in
// force, NaN when not measured this cycle.
double Autopilot::leg_error(const safety::HealthReport& h, double pitch_rad) const noexcept {
  const guidance::MissionRunner& run = modes_.mission();
  if (!run.active()) return kNaN;
  const guidance::MissionLeg& l = run.leg();
  switch (l.kind) {
    case guidance::LegKind::depth: {
      bool clipped = false;
      return h.depth_valid ? h.depth_m - clip_depth(l.target, clipped) : kNaN;
    }
    case guidance::LegKind::altitude:
      return h.altitude_valid ? h.altitude_m - l.target : kNaN;
    case guidance::LegKind::pitch:
      return pitch_rad - core::clamp(l.target, -config_.envelope.max_pitch_rad, config_.envelope.max_pitch_rad);
  }
  return kNaN;
}

Autopilot::Targets Autopilot::targets(const Inputs& in, const safety::HealthReport& h,
                                      const safety::FailsafeActions& act) noexcept {
  const Mode mode = modes_.mode();
  const guidance::MissionRunner& run = modes_.mission();
  const guidance::MissionLeg* leg = run.active() ? &run.leg() : nullptr;
  const EnvelopeConfig& env = config_.envelope;
  Targets t;

  // The mission computer's set points (the last one holds when it falls silent).
  if (fresh(in.setpoint.stamp_s, in.time_s, config_.timeouts.setpoint_stale_s)) {
    depth_setpoint_m_ = in.setpoint.depth_m;
    altitude_setpoint_m_ = in.setpoint.altitude_m;
    altitude_setpoint_known_ = true;
    // A speed of 0 (or nonsense) is no speed asked: the cruise speed.
    const double cruise_m_s = config_.guidance.speed_per_rpm_m_s * config_.start.cruise_rpm;
    speed_setpoint_m_s_ = std::isfinite(in.setpoint.speed_m_s) && in.setpoint.speed_m_s > 0.0 ? in.setpoint.speed_m_s
                                                                                               : cruise_m_s;
  }
  if (in.mode_request.stamp_s >= 0.0 && in.mode_request.request == ModeRequest::pitch) {
    pitch_request_rad_ = in.mode_request.pitch_rad;
  }
  // The min-altitude ceiling z + altitude - min_altitude - margin (z + altitude is the seabed's
  // depth, so this is a depth target, not a function of where the vehicle is). Held while the
  // echo is lost only if the min_altitude fault is in force.
  // With envelope.min_altitude_preview_s the seabed ahead counts too (Jia2012's preview from the
  // sounders): the point the beam ahead sees, and the slope between it and the point under the
  // vehicle extrapolated over U x preview, so the climb starts before a rising seabed is under it.
  const double keep_off = env.min_altitude_m + env.min_altitude_margin_m;
  const bool under = h.altitude_valid && h.depth_valid;
  const bool ahead = env.min_altitude_preview_s > 0.0 && h.ahead_seabed_valid;
  if (env.min_altitude_m > 0.0 && (under || ahead)) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const double seabed_under = under ? h.depth_m + h.altitude_m : kInf;
    double ceiling = seabed_under - keep_off;
    if (ahead) {
      ceiling = std::fmin(ceiling, h.ahead_seabed_depth_m - keep_off);
      // Rise per metre along track, low-passed: positive where the seabed comes up ahead. Only
      // with both points and the one ahead far enough for a slope (0.5 m).
      if (under && h.ahead_seabed_distance_m > 0.5) {
        seabed_rise_.step((seabed_under - h.ahead_seabed_depth_m) / h.ahead_seabed_distance_m);
        const double speed = std::isfinite(last_.speed_m_s) ? std::fabs(last_.speed_m_s) : 0.0;
        const double rise = std::fmax(seabed_rise_.value(), 0.0);
        ceiling = std::fmin(ceiling, seabed_under - rise * speed * env.min_altitude_preview_s - keep_off);
      }
    }
    ceiling_m_ = ceiling;
    ceiling_known_ = true;
  } else if (!act.min_altitude_climb) {
    ceiling_known_ = false;
  }

  const double cruise = config_.start.cruise_rpm;
  t.rpm = leg != nullptr && !leg->cruise ? leg->rpm : cruise;
  t.cruise = leg == nullptr || leg->cruise;
  switch (mode) {
    case Mode::depth:
      t.depth_m = clip_depth(leg != nullptr ? leg->target : depth_setpoint_m_, t.clipped);
      break;
    case Mode::altitude: {
      const double a_sp = leg != nullptr ? leg->target : altitude_setpoint_m_;
      if (!altitude_setpoint_known_ && leg == nullptr) {
        altitude_setpoint_m_ = h.altitude_m;  // nothing asked yet: hold the altitude it has
        altitude_setpoint_known_ = h.altitude_valid;
      }
      // Without an echo the last target holds (the policy surfaces if it stays lost).
      if (h.altitude_valid && h.depth_valid) depth_setpoint_m_ = h.depth_m + h.altitude_m - a_sp;
      t.depth_m = clip_depth(depth_setpoint_m_, t.clipped);
      break;
    }
    case Mode::pitch:
      t.depth_style = false;
      t.pitch_rad = leg != nullptr ? leg->target : pitch_request_rad_;
      break;
    case Mode::surface:
      t.depth_m = 0.0;  // the surface is the goal: neither min depth nor a flag
      break;
    case Mode::abort:
      t.depth_style = false;
      t.cruise = false;
      t.pitch_rad = config_.abort.rise_pitch_rad;
      if (act.thrust == safety::AbortThrust::none ||
          (act.thrust == safety::AbortThrust::jammed && abort_thrust_ == safety::AbortThrust::rise)) {
        abort_thrust_ = act.thrust;
      }
      t.rpm = abort_thrust_ == safety::AbortThrust::none     ? 0.0
              : abort_thrust_ == safety::AbortThrust::jammed ? config_.abort.jammed_rpm
                                                             : config_.abort.rpm.value_or(cruise);
      break;
    case Mode::boot:
    case Mode::idle:
    case Mode::armed:
      t.rpm = 0.0;
      t.cruise = false;
      break;
  }
  // Min altitude: PITCH gives way to a climb to the ceiling.
  if (act.min_altitude_climb && ceiling_known_ && mode == Mode::pitch) {
    t.depth_style = true;
    t.depth_m = ceiling_m_;
    t.pitch_rad = 0.0;
    t.clipped = true;
  }
  t.pitch_rad = core::clamp(t.pitch_rad, -env.max_pitch_rad, env.max_pitch_rad);
  t.rpm = core::clamp(t.rpm, 0.0, std::fmax(0.0, config_.thruster.rpm_max));
  return t;
}

Outputs Autopilot::step(const Inputs& in) noexcept {
  const double now = in.time_s;

  // 1. Health, from this cycle's inputs and what the core predicted last cycle.
  observations_.altitude_needed = modes_.mode() == Mode::altitude;
  const safety::HealthReport& h = monitor_.update(in, observations_);

  // 2. Policy.
  if (safety::has(h.active, FaultId::mission_silent)) {
    if (!mission_silent_) mission_silent_since_s_ = now;
    mission_silent_ = true;
  } else {
    mission_silent_ = false;
  }
  safety::PolicyInput pin;
  pin.mode = modes_.mode();
  pin.active = h.active;
  pin.raised = h.raised;
  pin.mission_silent_for_s = mission_silent_ ? now - mission_silent_since_s_ : 0.0;
  pin.mission_from_config = modes_.mission().active();
  const safety::FailsafeActions act = safety::decide(pin, config_.failsafe);

  // 3. Measurements (NaN marks a channel the observer must not use this cycle).
  const bool depth_ok = h.depth_valid;
  const bool attitude_ok = h.attitude_valid && !act.use_observer;
  const double depth = depth_ok ? h.depth_m : kNaN;
  const double q = attitude_ok ? in.attitude.pitch_rate_rad_s : kNaN;
  const double theta = attitude_ok ? in.attitude.pitch_rad : kNaN;
  // One observer runs: the full-order one replaces the 3-state one when configured.
  model::StateVector x_hat;
  double heave_velocity = kNaN;
  double plane_offset = 0.0;
  if (four_state_) {
    const model::HeavePitchVector x4 = full_observer_.update(q, theta, depth, previous_plane_rad_, attitude_ok);
    x_hat = model::StateVector(x4(model::kHpPitchRate), x4(model::kHpPitch), x4(model::kHpDepth));
    heave_velocity = x4(model::kHpHeave);
    plane_offset = full_observer_.plane_offset();
  } else {
    x_hat = observer_.update(model::StateVector{q, theta, depth}, previous_plane_rad_, attitude_ok);
  }

  // 4. Mode.
  ModeCycleInput mi;
  mi.time_s = now;
  mi.ready = depth_ok;
  mi.request = in.mode_request.request;
  mi.request_stamp_s = in.mode_request.stamp_s;
  mi.context.depth_valid = depth_ok;
  mi.context.depth_m = h.depth_m;
  mi.context.altitude_valid = h.altitude_valid;
  mi.context.faults = h.active;
  mi.context.blocking = act.blocking;
  mi.failsafe = act;
  mi.leg_error = leg_error(h, attitude_ok ? theta : x_hat(model::kPitch));
  const ModeChange change = modes_.step(mi);
  const Mode mode = modes_.mode();
  if (mode != Mode::abort) abort_thrust_ = safety::AbortThrust::rise;

  // 5. Set points and envelope.
  const Targets tg = targets(in, h, act);

  // 6. State: gyro lost (or degraded onto the observer) -> the observer, whatever the configured
  // source. With the depth lost the measured attitude still flies the pitch-style laws.
  const model::StateVector measured{q, theta, depth_ok ? depth : x_hat(model::kDepth)};
  const model::StateVector& x = control::select_state(config_.state_source, attitude_ok, measured, x_hat);

  const SpeedEstimate speed = estimate_speed(h.speed_valid, h.speed_m_s, config_.guidance.speed_per_rpm_m_s,
                                             thruster_model_->rpm());
  double depth_reference = tg.depth_m;
  if (config_.guidance.enabled) {
    if (!law_runs(mode) || !tg.depth_style) {
      generator_primed_ = false;
    } else if (!generator_primed_) {
      generator_.reset(x(model::kDepth));
      generator_primed_ = true;
    }
    if (generator_primed_) {
      // Without a speed (the log lost, no rpm estimate) the configured limit, not the last one.
      generator_.set_max_rate(depth_rate_limit(speed, act.use_observer));
      depth_reference = generator_.step(tg.depth_m).z_m;
    }
  }
  // The shaped reference must not lag below the min-altitude ceiling: a seabed rising under the
  // vehicle moves the ceiling as fast as the slope allows, and the generator's dive-rate limit
  // and 9/lambda settling would let the altitude fall well under the minimum first (measured:
  // 1.96 m for a 3 m minimum in faults/min-altitude.toml before this).
  const bool capped = tg.depth_style && ceiling_known_ && depth_reference > ceiling_m_;
  if (capped) depth_reference = ceiling_m_;
  // The ceiling's own rate (low-passed): while it caps the reference, the reference's derivatives
  // are the ceiling's, not the generator's, for the laws that track them (inverse_servo, ismc and
  // the SMC's feedforward invert the reference; a capped z with the generator's derivatives
  // pitched inverse_servo to 31 deg and then 39 deg nose down in faults/min-altitude.toml).
  ceiling_rate_.step(ceiling_known_ && ceiling_was_known_ ? (ceiling_m_ - last_ceiling_m_) / config_.cycle_period_s : 0.0);
  last_ceiling_m_ = ceiling_m_;
  ceiling_was_known_ = ceiling_known_;

  control::LawInput li;
  li.error = x;
  li.error(model::kPitch) -= tg.pitch_rad;
  li.error(model::kDepth) = tg.depth_style ? x(model::kDepth) - depth_reference : 0.0;
  li.measured = model::StateVector{q, theta, depth};
  li.estimated = x_hat;
  li.heave_velocity_m_s = heave_velocity;
  li.heave_pitch_state << heave_velocity, x(model::kPitchRate), x(model::kPitch), x(model::kDepth);
  li.plane_offset_rad = plane_offset;
  li.depth_rate_m_s = h.depth_rate_m_s;
  li.reference.z_m = depth_reference;
  if (config_.guidance.enabled && generator_primed_) {
    const guidance::DepthReference& r = generator_.reference();
    li.reference = {depth_reference, r.rate_m_s, r.accel_m_s2, r.jerk_m_s3};  // z after the ceiling
    if (capped) li.reference = {depth_reference, ceiling_rate_.value(), 0.0, 0.0};
  }
  li.pitch_target_rad = tg.pitch_rad;
  li.depth_style = tg.depth_style;
  li.previous_plane_rad = previous_plane_rad_;
  li.dt_s = config_.cycle_period_s;
  li.speed_m_s = speed.source != SpeedSource::none ? speed.m_s : std::numeric_limits<double>::quiet_NaN();

  // 7. Law.
  Outputs out;
  double plane = 0.0;
  double rpm = 0.0;
  bool not_finite = false;
  if (law_runs(mode)) {
    rpm = tg.rpm;
    if (mode == Mode::abort && act.plane == safety::AbortPlane::fixed) {
      // No gyro and no depth, or no gyro on a vehicle whose observer is not trusted
      // (abort.plane_without_gyro): nose up by the plane's own sign convention (see AbortConfig).
      plane = std::copysign(config_.abort.fallback_plane_rad, config_.model.b);
    } else {
      // A law taking over (the fallback and back, or either on a mode change) starts from the
      // plane now flown.
      ControlLaw& flying = act.use_fallback_law ? fallback_ : law_;
      if (act.use_fallback_law != on_fallback_ || change.changed()) flying.reset(li, previous_plane_rad_);
      on_fallback_ = act.use_fallback_law;
      plane = flying.step(li);
    }
  }
  // The speed loop instead of the cruise rpm, started from the rpm the shaft turns at.
  if (config_.speed.pi) {
    const bool on = law_runs(mode) && tg.cruise;
    const double u = speed.source != SpeedSource::none ? speed.m_s : std::numeric_limits<double>::quiet_NaN();
    if (on && !speed_loop_on_) speed_loop_.reset(speed_setpoint_m_s_, u, thruster_model_->rpm());
    speed_loop_on_ = on;
    if (on) {
      const double r = speed_loop_.step(speed_setpoint_m_s_, u, config_.cycle_period_s);
      if (std::isfinite(r)) rpm = r;
    }
  }
  // A non-finite command (a law fed a NaN it did not catch) must not become a hard-over: the
  // saturation maps NaN to a limit, so it is caught before.
  if (!std::isfinite(plane)) {
    plane = 0.0;
    not_finite = true;
  }
  plane = core::saturate(plane, config_.plane_limit_rad());
  out.plane_cmd_rad = plane;
  out.thruster_cmd_rpm = rpm;
  out.plane_expected_rad = servo_model_->step(plane);
  out.thruster_expected_rpm = thruster_model_->step(rpm);
  previous_plane_rad_ = out.plane_expected_rad;
  // The next cycle's monitor compares the actuators against these predictions and learns of this
  // cycle's clipping and guard (so those two faults appear one cycle after the event).
  observations_.plane_expected_rad = out.plane_expected_rad;
  observations_.thruster_expected_rpm = out.thruster_expected_rpm;
  observations_.setpoint_clipped = law_runs(mode) && tg.depth_style && tg.clipped;
  observations_.command_not_finite = not_finite;

  // 8. Status.
  out.mode = mode;
  out.previous_mode = change.previous;
  out.cause = change.cause;
  out.cause_fault = change.cause_fault;
  out.rejected = change.rejected;
  out.rejected_request = change.rejected_request;
  out.degraded = act.degraded();
  out.faults = h.active;
  out.faults_raised = h.raised;
  out.faults_cleared = h.cleared;
  out.mission_leg = modes_.mission().leg_number();
  out.max_depth_limit_m = config_.envelope.max_depth_m;
  out.depth_rate_m_s = h.depth_rate_m_s;
  out.depth_m = depth_ok ? depth : x_hat(model::kDepth);
  out.pitch_rad = attitude_ok ? theta : x_hat(model::kPitch);
  out.altitude_m = h.altitude_valid ? h.altitude_m : 0.0;
  out.speed_m_s = speed.m_s;
  out.speed_source = speed.source;
  out.speed_setpoint_m_s = config_.speed.pi ? speed_setpoint_m_s_ : 0.0;
  out.depth_setpoint_m = tg.depth_style ? tg.depth_m : (depth_ok ? depth : x_hat(model::kDepth));
  out.depth_reference_m = tg.depth_style ? depth_reference : out.depth_setpoint_m;
  out.est_pitch_rate_rad_s = x_hat(model::kPitchRate);
  out.est_pitch_rad = x_hat(model::kPitch);
  out.est_depth_m = x_hat(model::kDepth);
  out.law_diagnostic = (act.use_fallback_law ? fallback_ : law_).diagnostic();
  out.plane_saturated = std::fabs(plane) >= config_.plane_limit_rad();
  last_ = out;
  return out;
}

Outputs Autopilot::stopped() const noexcept {
  Outputs out = last_;
  out.plane_cmd_rad = 0.0;
  out.thruster_cmd_rpm = 0.0;
  out.mode = Mode::idle;
  return out;
}

// The depth rate the vehicle can fly at its present speed within guidance.max_pitch_deg,
// U sin(theta_max) (U: speed_estimate.hpp); never below the configured max_depth_rate_m_s.
// Pitching to theta_max at speed U sinks the vehicle at U sin(theta_max) less its heave, so the
// reference asks for what the pitch limit allows.
double Autopilot::depth_rate_limit(const SpeedEstimate& speed, bool on_observer) const noexcept {
  const double full = config_.depth_loop_max_pitch_rad();
  const double pitch = on_observer ? config_.degraded_depth_loop_max_pitch_rad() : full;
  const double floor = config_.guidance.max_depth_rate_m_s * (std::sin(pitch) / std::sin(full));
  // Without a speed (the log lost, no rpm estimate) the floor, not the last limit.
  if (speed.source == SpeedSource::none) return floor;
  return std::fmax(floor, std::fabs(speed.m_s) * std::sin(pitch));
}

}  // namespace divepilot::autopilot
