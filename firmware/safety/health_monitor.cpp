// Health monitor. Decisions worth knowing (the header lists the checks):
//  - Time comparisons carry kTimeTolerance_s: stamps and cycle times are sums of periods, and a
//    microsecond absorbs their rounding so that a fault is raised on a deterministic cycle (with
//    sensor_stale_s 0.1 and a 50 Hz cycle: bad from the 6th cycle after the last frame, raised on
//    the 7th with the default raise count of 2).
//  - The depth and pitch rate checks are JumpGates (reference = last accepted sample), not
//    SignalMonitor's (reference = previous sample), so a spike does not make the genuine sample
//    after it a second jump.
//  - NaN/Inf depth is depth_out_of_range (an implausible value, like out of range). NaN/Inf pitch
//    or q is attitude_jump (the attitude's "implausible value" fault; stale means "no frame").
//    NaN/Inf servo or thruster feedback is servo_stale / thruster_stale (no usable feedback).
//  - Frame errors do not make a signal invalid: the frames the driver accepted are good, and a
//    link that loses them all goes stale.
//  - mission_silent only after the mission computer was heard once (set point or mode request):
//    a vehicle running its mission from its own config has no mission computer to miss.
//  - A node's heartbeat timeout only after its first heartbeat: before it the node is booting (or
//    absent); the missing data of an absent node is caught by the staleness checks.
//  - Altitude: the down beam's range (raw: over a flat seabed it is 1/cos(pitch) long, 1.5 % at
//    10 deg, on the safe side); only without it the beam ahead's range r, as r cos(beam angle + pitch)
//    (the vertical through the point it hits, ahead of the vehicle: on a seabed rising ahead that is
//    less than under the vehicle, again on the safe side). Without a valid pitch that cycle there
//    is no altitude from the beam ahead: cos(beam angle) alone would be 22 % high at 30 deg nose up
//    15 deg. Nor beyond 80 deg of tilt, where the beam is nearly level and r says little about
//    the seabed below.
//  - max_depth and min_altitude hold their verdict while depth (altitude) is invalid: no
//    measurement is neither evidence of danger nor of safety, and clearing needs the full clear
//    count of valid, safe cycles after it. The depth faults themselves say the sensor is gone.
//  - Overruns: the ring holds each cycle's increase of the cumulative count (saturated at 255);
//    overruns_in_window 0 disables the check.
#include "safety/health_monitor.hpp"

#include <algorithm>
#include <cmath>

namespace divepilot::safety {
namespace {

constexpr double kTimeTolerance_s = 1e-6;
constexpr std::uint8_t kNmtOperational = 5;

constexpr std::size_t index(FaultId f) noexcept { return static_cast<std::size_t>(f); }

// A duration limit as SignalMonitor wants it: <= 0 stays "not checked".
double limit_with_tolerance(double seconds) noexcept {
  return seconds > 0.0 ? seconds + kTimeTolerance_s : 0.0;
}

bool older_than(double stamp_s, double now_s, double limit_s) noexcept {
  return now_s - stamp_s > limit_s + kTimeTolerance_s;
}

bool echo_usable(const autopilot::EchoSounderInput& e, double now_s, double stale_s) noexcept {
  return e.stamp_s >= 0.0 && !older_than(e.stamp_s, now_s, stale_s) && e.quality_percent > 0.0 &&
         std::isfinite(e.range_m) && e.range_m >= 0.0;
}

// Increase of a cumulative driver count since the last cycle; a count that went down (driver
// restarted) re-baselines without a verdict.
bool increased(std::uint32_t now, std::uint32_t& last) noexcept {
  const bool up = now > last;
  last = now;
  return up;
}

// The speed log's silence is part of speed_invalid (judged in update_speed, not in update_links).
constexpr std::array<FaultId, autopilot::kNodeSlots> kNodeSilentFault{
    FaultId::pressure_node_silent, FaultId::attitude_node_silent, FaultId::servo_node_silent,
    FaultId::thruster_node_silent, FaultId::echo_node_silent,     FaultId::echo_node_silent,
    FaultId::speed_invalid,        FaultId::mission_node_silent};

bool node_timed_out(const autopilot::NodeInput& node, double now_s, double timeout_s) noexcept {
  return node.heartbeat_stamp_s >= 0.0 && older_than(node.heartbeat_stamp_s, now_s, timeout_s);
}

}  // namespace

HealthConfig HealthMonitor::default_config() noexcept { return HealthConfig{}; }

void HealthMonitor::init(const HealthConfig& config, double water_density_kg_m3,
                         double surface_pressure_pa, double gravity_m_s2) noexcept {
  *this = HealthMonitor{};
  config_ = config;
  // The duration faults' raise counts are their seconds (see HealthConfig::latch).
  config_.latch[index(FaultId::servo_jammed)].raise_cycles = cycles_for(config.servo_jam_s, config.period_s);
  config_.latch[index(FaultId::servo_slow)].raise_cycles = cycles_for(config.servo_slow_s, config.period_s);
  config_.latch[index(FaultId::thruster_lost)].raise_cycles = cycles_for(config.thruster_lost_s, config.period_s);
  for (std::size_t i = 0; i < kFaultCount; ++i) {
    latches_[i] = FaultLatch(config_.latch[i].raise_cycles, config_.latch[i].clear_cycles);
  }

  const double rho_g = water_density_kg_m3 * gravity_m_s2;
  if (rho_g > 0.0 && std::isfinite(rho_g)) rho_g_ = rho_g;  // else the sea-water default stays
  if (std::isfinite(surface_pressure_pa)) surface_pressure_pa_ = surface_pressure_pa;

  const double stale_s = limit_with_tolerance(config.sensor_stale_s);
  SignalLimits depth;
  depth.min = config.depth_min_m;
  depth.max = config.depth_max_m;
  depth.stale_after_s = stale_s;
  depth.stuck_after_s = limit_with_tolerance(config.depth_stuck_s);
  depth_signal_ = SignalMonitor(depth);
  depth_gate_ = JumpGate(config.depth_max_rate_m_s, config.depth_jump_allowance_m);

  SignalLimits plain;  // stale and NaN only
  plain.stale_after_s = stale_s;
  pitch_signal_ = SignalMonitor(plain);
  servo_signal_ = SignalMonitor(plain);
  thruster_signal_ = SignalMonitor(plain);
  SignalLimits rate = plain;
  rate.stuck_after_s = limit_with_tolerance(config.attitude_stuck_s);
  rate_signal_ = SignalMonitor(rate);
  SignalLimits speed = plain;
  speed.min = config.speed_min_m_s;
  speed.max = config.speed_max_m_s;
  speed.stuck_after_s = limit_with_tolerance(config.speed_stuck_s);
  speed_signal_ = SignalMonitor(speed);
  pitch_gate_ = JumpGate(config.pitch_max_rate_rad_s, config.pitch_jump_allowance_rad);

  overrun_window_ = std::clamp<std::size_t>(config.overrun_window_cycles, 1, kMaxOverrunWindow);
}

void HealthMonitor::judge(FaultId f, bool bad, double time_s) noexcept {
  switch (latches_[index(f)].update(bad, time_s)) {
    case FaultLatch::Change::raised: report_.raised |= bit(f); break;
    case FaultLatch::Change::cleared: report_.cleared |= bit(f); break;
    case FaultLatch::Change::none: break;
  }
}

const HealthReport& HealthMonitor::update(const autopilot::Inputs& in,
                                          const CoreObservations& obs) noexcept {
  report_.raised = 0;
  report_.cleared = 0;
  update_depth(in);
  update_attitude(in);
  update_actuators(in, obs);
  update_altitude(in, obs);
  update_speed(in);
  update_links(in);
  update_envelope(in);
  judge(FaultId::setpoint_clipped, obs.setpoint_clipped, in.time_s);
  judge(FaultId::command_not_finite, obs.command_not_finite, in.time_s);

  FaultSet active = 0;
  for (std::size_t i = 0; i < kFaultCount; ++i) {
    if (latches_[i].active()) active |= FaultSet{1} << i;
  }
  report_.active = active;
  return report_;
}

void HealthMonitor::update_depth(const autopilot::Inputs& in) noexcept {
  const double now = in.time_s;
  const double stamp = in.pressure.stamp_s;
  const double depth = (in.pressure.pressure_pa - surface_pressure_pa_) / rho_g_;
  const std::uint8_t failed = depth_signal_.evaluate(depth, stamp, now);
  const bool finite = (failed & kNonFinite) == 0U;
  const bool in_range = (failed & kOutOfRange) == 0U;
  const bool fresh = stamp >= 0.0 && stamp != depth_last_stamp_s_;
  if (stamp >= 0.0) depth_last_stamp_s_ = stamp;

  bool jump = false;
  if (fresh && std::isfinite(depth)) {
    jump = depth_gate_.is_jump(depth, stamp);
    depth_rejected_ = jump;
    if (!jump && in_range) depth_gate_.accept(depth, stamp);
  }

  judge(FaultId::depth_stale, (failed & kStale) != 0U, now);
  judge(FaultId::depth_frame_errors, increased(in.frame_errors.pressure, pressure_errors_), now);
  judge(FaultId::depth_out_of_range, !finite || !in_range, now);
  judge(FaultId::depth_jump, jump, now);
  judge(FaultId::depth_stuck, (failed & kStuck) != 0U, now);

  const bool valid = (failed & (kStale | kNonFinite | kOutOfRange)) == 0U && !depth_rejected_ &&
                     !active(FaultId::depth_stale) && !active(FaultId::depth_out_of_range) &&
                     !active(FaultId::depth_jump) && !active(FaultId::depth_stuck);
  report_.depth_valid = valid;
  if (!valid) return;  // depth_m and the rate hold
  report_.depth_m = depth;

  // Depth rate: difference of consecutive valid samples (new ones only: a held sample is no
  // information), low-passed with the exact first-order step for the sample interval.
  if (!fresh) return;
  if (rate_have_sample_ && stamp > rate_prev_stamp_s_) {
    const double dt = stamp - rate_prev_stamp_s_;
    const double slope = (depth - rate_prev_depth_m_) / dt;
    const double tau = config_.depth_rate_time_constant_s;
    const double alpha = tau > 0.0 ? -std::expm1(-dt / tau) : 1.0;
    report_.depth_rate_m_s += alpha * (slope - report_.depth_rate_m_s);
  }
  rate_have_sample_ = true;
  rate_prev_depth_m_ = depth;
  rate_prev_stamp_s_ = stamp;
}

void HealthMonitor::update_attitude(const autopilot::Inputs& in) noexcept {
  const double now = in.time_s;
  const double stamp = in.attitude.stamp_s;
  const double pitch = in.attitude.pitch_rad;
  const std::uint8_t pitch_failed = pitch_signal_.evaluate(pitch, stamp, now);
  const std::uint8_t rate_failed = rate_signal_.evaluate(in.attitude.pitch_rate_rad_s, stamp, now);
  const bool finite = ((pitch_failed | rate_failed) & kNonFinite) == 0U;
  const bool fresh = stamp >= 0.0 && stamp != attitude_last_stamp_s_;
  if (stamp >= 0.0) attitude_last_stamp_s_ = stamp;

  bool jump = false;
  if (fresh && std::isfinite(pitch)) {
    jump = pitch_gate_.is_jump(pitch, stamp);
    pitch_rejected_ = jump;
    if (!jump) pitch_gate_.accept(pitch, stamp);
  }

  judge(FaultId::attitude_stale, (pitch_failed & kStale) != 0U, now);
  judge(FaultId::attitude_frame_errors, increased(in.frame_errors.attitude, attitude_errors_), now);
  judge(FaultId::attitude_jump, jump || (stamp >= 0.0 && !finite), now);
  judge(FaultId::attitude_stuck, (rate_failed & kStuck) != 0U, now);

  report_.attitude_valid = (pitch_failed & kStale) == 0U && finite && !pitch_rejected_ &&
                           !active(FaultId::attitude_stale) && !active(FaultId::attitude_jump) &&
                           !active(FaultId::attitude_stuck);
}

void HealthMonitor::update_actuators(const autopilot::Inputs& in, const CoreObservations& obs) noexcept {
  const double now = in.time_s;
  const HealthConfig& c = config_;

  const double angle = in.servo.angle_rad;
  const bool servo_ok = servo_signal_.evaluate(angle, in.servo.stamp_s, now) == 0U;
  bool jammed = false;
  bool slow = false;
  if (servo_ok && servo_have_previous_ && std::isfinite(obs.plane_expected_rad)) {
    const bool tracking_error = std::fabs(obs.plane_expected_rad - angle) > c.servo_error_rad;
    const bool moving = std::fabs(angle - servo_previous_rad_) >= c.servo_jam_motion_rad;
    jammed = tracking_error && !moving;
    slow = tracking_error && moving;
  }
  if (servo_ok) {
    servo_have_previous_ = true;
    servo_previous_rad_ = angle;
  } else {
    servo_have_previous_ = false;  // motion needs two good samples in a row
  }
  judge(FaultId::servo_stale, !servo_ok, now);
  judge(FaultId::servo_jammed, jammed, now);
  judge(FaultId::servo_slow, slow, now);

  const double rpm = in.thruster.speed_rpm;
  const bool thruster_ok = thruster_signal_.evaluate(rpm, in.thruster.stamp_s, now) == 0U;
  // Either direction: a reversing thruster is judged on magnitude.
  const double expected = std::fabs(obs.thruster_expected_rpm);
  const bool lost = thruster_ok && std::isfinite(expected) && expected >= c.thruster_min_expected_rpm &&
                    std::fabs(rpm) < c.thruster_lost_fraction * expected;
  judge(FaultId::thruster_stale, !thruster_ok, now);
  judge(FaultId::thruster_lost, lost, now);
}

void HealthMonitor::update_altitude(const autopilot::Inputs& in, const CoreObservations& obs) noexcept {
  const double now = in.time_s;
  const double stale_s = config_.echo_stale_s;
  bool valid = false;  // else altitude_m holds
  if (echo_usable(in.echo_down, now, stale_s)) {
    report_.altitude_m = in.echo_down.range_m;
    valid = true;
  } else if (echo_usable(in.echo_ahead, now, stale_s) && report_.attitude_valid) {
    // The body beam (sin a, cos a) (x forward, z down) pitched by theta (nose up +) points down by
    // cos a cos theta - sin a sin theta = cos(a + theta), as sil/physics/echo_sounder.hpp tilts it.
    const double tilt = config_.echo_ahead_beam_angle_rad + in.attitude.pitch_rad;
    if (std::fabs(tilt) < kMaxEchoBeamTilt_rad) {
      report_.altitude_m = in.echo_ahead.range_m * std::cos(tilt);
      valid = true;
    }
  }
  report_.altitude_valid = valid;
  report_.ahead_seabed_valid = false;
  if (echo_usable(in.echo_ahead, now, stale_s) && report_.attitude_valid && report_.depth_valid) {
    const double tilt = config_.echo_ahead_beam_angle_rad + in.attitude.pitch_rad;
    if (std::fabs(tilt) < kMaxEchoBeamTilt_rad) {
      report_.ahead_seabed_depth_m = report_.depth_m + in.echo_ahead.range_m * std::cos(tilt);
      report_.ahead_seabed_distance_m = in.echo_ahead.range_m * std::sin(tilt);
      report_.ahead_seabed_valid = true;
    }
  }
  judge(FaultId::altitude_invalid, obs.altitude_needed && !valid, now);

  bool too_low = false;
  if (config_.min_altitude_m > 0.0) {
    too_low = valid ? report_.altitude_m < config_.min_altitude_m : active(FaultId::min_altitude);
  }
  judge(FaultId::min_altitude, too_low, now);
}

void HealthMonitor::update_speed(const autopilot::Inputs& in) noexcept {
  const double now = in.time_s;
  const bool errors = increased(in.frame_errors.speed_log, speed_log_errors_);
  if (!config_.speed_log_fitted) {
    report_.speed_valid = false;
    return;  // never judged: the latch stays clear
  }
  const std::uint8_t failed = speed_signal_.evaluate(in.speed_log.speed_m_s, in.speed_log.stamp_s, now);
  const autopilot::NodeInput& node = in.nodes[static_cast<std::size_t>(autopilot::NodeSlot::speed_log)];
  const bool silent = node_timed_out(node, now, config_.heartbeat_timeout_s);
  judge(FaultId::speed_invalid, failed != 0U || errors || silent, now);
  report_.speed_valid = failed == 0U && !silent && !active(FaultId::speed_invalid);
  if (report_.speed_valid) report_.speed_m_s = in.speed_log.speed_m_s;
}

void HealthMonitor::update_links(const autopilot::Inputs& in) noexcept {
  const double now = in.time_s;
  const HealthConfig& c = config_;

  const double last_mission_s = std::max(in.setpoint.stamp_s, in.mode_request.stamp_s);
  judge(FaultId::mission_silent,
        last_mission_s >= 0.0 && older_than(last_mission_s, now, c.mission_silent_s), now);

  std::array<bool, kFaultCount> silent{};
  bool not_operational = false;
  bool emergency = false;
  for (std::size_t i = 0; i < autopilot::kNodeSlots; ++i) {
    const autopilot::NodeInput& node = in.nodes[i];
    const bool seen = node.heartbeat_stamp_s >= 0.0;
    const bool timed_out = node_timed_out(node, now, c.heartbeat_timeout_s);
    if (timed_out) silent[index(kNodeSilentFault[i])] = true;
    if (seen && !timed_out && node.nmt_state != kNmtOperational) not_operational = true;
    if (node.emcy_code != 0U) emergency = true;
  }
  for (const FaultId f : {FaultId::pressure_node_silent, FaultId::attitude_node_silent,
                          FaultId::servo_node_silent, FaultId::thruster_node_silent,
                          FaultId::echo_node_silent, FaultId::mission_node_silent}) {
    judge(f, silent[index(f)], now);
  }
  judge(FaultId::node_not_operational, not_operational, now);
  judge(FaultId::device_emergency, emergency, now);

  judge(FaultId::bus_off, in.bus.bus_off, now);
  judge(FaultId::bus_error_passive, in.bus.error_passive, now);

  const std::uint32_t total = in.bus.overruns;
  const std::uint32_t increase = total >= overruns_seen_ ? total - overruns_seen_ : 0U;
  overruns_seen_ = total;
  overrun_sum_ -= overrun_ring_[overrun_pos_];
  overrun_ring_[overrun_pos_] = static_cast<std::uint8_t>(std::min<std::uint32_t>(increase, 255U));
  overrun_sum_ += overrun_ring_[overrun_pos_];
  overrun_pos_ = (overrun_pos_ + 1) % overrun_window_;
  judge(FaultId::overruns, c.overruns_in_window > 0 && overrun_sum_ >= c.overruns_in_window, now);
}

void HealthMonitor::update_envelope(const autopilot::Inputs& in) noexcept {
  bool too_deep = active(FaultId::max_depth);  // held while the depth is unknown
  if (report_.depth_valid) {
    const double z = report_.depth_m;
    const double predicted = z + std::max(report_.depth_rate_m_s, 0.0) * config_.max_depth_horizon_s;
    too_deep = z > config_.max_depth_m || predicted > config_.max_depth_m;
  }
  judge(FaultId::max_depth, too_deep, in.time_s);
}

}  // namespace divepilot::safety
