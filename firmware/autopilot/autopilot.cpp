#include "autopilot/autopilot.hpp"

#include <cmath>

#include "safety/fault_id.hpp"
#include "control/smc/sliding_mode_design.hpp"
#include "core/saturation.hpp"

namespace divepilot::autopilot {
namespace {

// A frame exactly one limit old still counts: cycle times are sums of the period, so the
// difference carries rounding far below a microsecond.
bool fresh(double stamp_s, double now_s, double limit_s) noexcept {
  return stamp_s >= 0.0 && now_s - stamp_s <= limit_s + 1e-6;
}

bool is_active(Mode m) noexcept {
  return m == Mode::depth || m == Mode::pitch || m == Mode::surface || m == Mode::abort;
}

using safety::FaultId;
using safety::bit;

}  // namespace

core::DesignStatus Autopilot::init(const AutopilotConfig& config) noexcept {
  config_ = config;
  const double period = config.cycle_period_s;
  if (!(period > 0.0)) return core::DesignStatus::failure(core::DesignError::bad_argument, "cycle period must be > 0");

  control::ObserverDesign od;
  if (auto st = control::design_observer(config.model, config.measured, config.observer_poles, period, od); !st.ok()) {
    return st;
  }
  observer_.emplace(od);

  control::SlidingModeDesign sd;
  if (auto st = control::design_sliding_mode(config.model, config.smc_poles, sd); !st.ok()) return st;
  smc_.emplace(sd, config.smc);
  adaptive_.reset();
  self_tuning_.reset();
  if (config.law == Law::adaptive_smc) {
    control::AdaptiveSmcDesign ad;
    if (auto st = control::design_adaptive_smc(config.model, config.adaptive_poles, ad); !st.ok()) return st;
    adaptive_.emplace(ad, config.adaptive, period);
  } else if (config.law == Law::self_tuning_smc) {
    self_tuning_.emplace(sd, config.smc, config.identification);
  }
  if (config.guidance.enabled) {
    const guidance::CommandGeneratorConfig gc{config.guidance.lambda_rad_s, config.guidance.max_depth_rate_m_s, period};
    if (auto st = generator_.init(gc, config.start.depth_setpoint_m); !st.ok()) return st;
  }
  generator_primed_ = false;
  servo_model_.emplace(config.stern_plane, period);
  thruster_model_.emplace(config.thruster, period);

  mode_ = config.start.mode;
  depth_setpoint_m_ = config.start.depth_setpoint_m;
  last_mode_request_stamp_s_ = -1.0;
  previous_plane_rad_ = 0.0;
  last_ = Outputs{};
  last_.mode = mode_;
  return core::DesignStatus::success();
}

double Autopilot::depth_from_pressure(double pressure_pa) const noexcept {
  // Hydrostatic: p = p_surface + rho g z (constant density; 1025 kg/m^3 sea water is within
  // 0.3 % of the UNESCO profile over the first 300 m).
  const WaterConfig& w = config_.water;
  return (pressure_pa - w.surface_pressure_pa) / (w.density_kg_m3 * w.gravity_m_s2);
}

double Autopilot::law_step(const model::StateVector& error, double q_measured) noexcept {
  switch (config_.law) {
    case Law::adaptive_smc:
      return adaptive_->step(error);
    case Law::self_tuning_smc:
      return self_tuning_->step(error, q_measured, previous_plane_rad_);
    case Law::smc:
      break;
  }
  return smc_->step(error);
}

Outputs Autopilot::step(const Inputs& in) noexcept {
  const double now = in.time_s;
  const TimeoutConfig& to = config_.timeouts;
  safety::FaultSet faults = 0;

  const bool depth_ok = fresh(in.pressure.stamp_s, now, to.sensor_stale_s);
  const bool attitude_ok = fresh(in.attitude.stamp_s, now, to.sensor_stale_s);
  if (!depth_ok) faults |= bit(FaultId::depth_stale);
  if (!attitude_ok) faults |= bit(FaultId::attitude_stale);
  if (!fresh(in.servo.stamp_s, now, to.sensor_stale_s)) faults |= bit(FaultId::servo_stale);
  if (!fresh(in.thruster.stamp_s, now, to.sensor_stale_s)) faults |= bit(FaultId::thruster_stale);
  if (in.bus.bus_off) faults |= bit(FaultId::bus_off);
  if (in.bus.error_passive) faults |= bit(FaultId::bus_error_passive);

  // A mode request acts once per request frame (a repeated stamp is the same frame).
  // (Interim mapping until the mode manager lands: every request is taken.)
  const Mode mode_before = mode_;
  if (in.mode_request.stamp_s >= 0.0 && in.mode_request.stamp_s != last_mode_request_stamp_s_) {
    last_mode_request_stamp_s_ = in.mode_request.stamp_s;
    switch (in.mode_request.request) {
      case ModeRequest::disarm: mode_ = Mode::idle; break;
      case ModeRequest::arm: mode_ = Mode::armed; break;
      case ModeRequest::depth: mode_ = Mode::depth; break;
      case ModeRequest::pitch: mode_ = Mode::pitch; break;
      case ModeRequest::surface: mode_ = Mode::surface; break;
      case ModeRequest::abort: mode_ = Mode::abort; break;
      default: break;
    }
  }
  if (fresh(in.setpoint.stamp_s, now, to.setpoint_stale_s)) {
    depth_setpoint_m_ = in.setpoint.depth_m;
  } else if (in.setpoint.stamp_s >= 0.0) {
    faults |= bit(FaultId::mission_silent);  // the last set point holds
  }
  double target_depth = mode_ == Mode::surface || mode_ == Mode::abort ? 0.0 : depth_setpoint_m_;
  const EnvelopeConfig& env = config_.envelope;
  if (target_depth > env.max_depth_m || target_depth < env.min_depth_m) {
    target_depth = core::clamp(target_depth, env.min_depth_m, env.max_depth_m);
    faults |= bit(FaultId::setpoint_clipped);
  }

  // Measurements (NaN marks a channel the observer must not use this cycle).
  const double nan = std::nan("");
  const double depth = depth_ok ? depth_from_pressure(in.pressure.pressure_pa) : nan;
  const double q = attitude_ok ? in.attitude.pitch_rate_rad_s : nan;
  const double theta = attitude_ok ? in.attitude.pitch_rad : nan;
  model::StateVector y{q, theta, depth};
  const model::StateVector& x_hat = observer_->update(y, previous_plane_rad_);

  // Gyro lost: the law runs on the observer (seed 1, sec. V) whatever the configured source.
  const model::StateVector measured{q, theta, depth_ok ? depth : x_hat(model::kDepth)};
  const model::StateVector x = control::select_state(config_.state_source, attitude_ok, measured, x_hat);

  double depth_reference = target_depth;
  if (config_.guidance.enabled) {
    if (!is_active(mode_)) {
      generator_primed_ = false;
    } else if (!generator_primed_) {
      generator_.reset(x(model::kDepth));
      generator_primed_ = true;
    }
    if (generator_primed_) depth_reference = generator_.step(target_depth).z_m;
  }

  const double pitch_setpoint = mode_ == Mode::pitch ? in.mode_request.pitch_rad : 0.0;
  model::StateVector error = x;
  error(model::kPitch) -= pitch_setpoint;
  // In pitch mode depth is not controlled: its error is held at zero.
  error(model::kDepth) = mode_ == Mode::pitch ? 0.0 : x(model::kDepth) - depth_reference;

  Outputs out;
  double plane = 0.0;
  double rpm = 0.0;
  if (is_active(mode_)) {
    plane = law_step(error, q);
    rpm = config_.start.cruise_rpm;
  }
  // A non-finite command (a law fed a NaN it did not catch) must not become a hard-over: the
  // saturation maps NaN to a limit, so it is caught before.
  if (!std::isfinite(plane)) {
    plane = 0.0;
    faults |= bit(FaultId::command_not_finite);
  }
  plane = core::saturate(plane, config_.smc.plane_limit_rad);
  out.plane_cmd_rad = plane;
  out.thruster_cmd_rpm = rpm;
  out.plane_expected_rad = servo_model_->step(plane);
  out.thruster_expected_rpm = thruster_model_->step(rpm);
  previous_plane_rad_ = out.plane_expected_rad;

  out.mode = mode_;
  out.previous_mode = mode_before;
  if (mode_ != mode_before) out.cause = TransitionCause::request;
  out.faults = faults;
  out.faults_raised = faults & ~last_.faults;
  out.faults_cleared = last_.faults & ~faults;
  out.max_depth_limit_m = env.max_depth_m;
  out.depth_m = depth_ok ? depth : x_hat(model::kDepth);
  out.pitch_rad = attitude_ok ? theta : x_hat(model::kPitch);
  // Altitude from the forward (downward-looking) echo sounder while it has bottom lock.
  const bool echo_ok = fresh(in.echo_forward.stamp_s, now, to.sensor_stale_s) && in.echo_forward.quality_percent > 0.0;
  out.altitude_m = echo_ok ? in.echo_forward.range_m : 0.0;
  out.depth_setpoint_m = target_depth;
  out.depth_reference_m = depth_reference;
  out.est_pitch_rate_rad_s = x_hat(model::kPitchRate);
  out.est_pitch_rad = x_hat(model::kPitch);
  out.est_depth_m = x_hat(model::kDepth);
  out.sigma = config_.law == Law::adaptive_smc ? adaptive_->sigma()
              : config_.law == Law::self_tuning_smc ? self_tuning_->controller().sigma()
                                                     : smc_->sigma();
  out.plane_saturated = std::fabs(plane) >= config_.smc.plane_limit_rad;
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

}  // namespace divepilot::autopilot
