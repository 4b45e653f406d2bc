#include "control/actuator_model/stern_plane_servo.hpp"

#include <cmath>

#include "core/saturation.hpp"

namespace divepilot::control {

double servo_lag_fraction(double time_constant_s, double h_s) noexcept {
  return time_constant_s > 0.0 ? -std::expm1(-h_s / time_constant_s) : 1.0;
}

ServoStep servo_step(const SternPlaneServoParams& p, double lag_fraction, double rate_limit_rad_per_s,
                     double angle_rad, double command_rad, double h_s) noexcept {
  if (!std::isfinite(command_rad)) return {angle_rad, false};
  const double target = p.gain * core::saturate(command_rad, p.limit_rad);
  const double error = target - angle_rad;
  if (std::abs(error) <= p.deadband_rad) return {angle_rad, false};
  double move = lag_fraction * error;
  bool limited = false;
  if (rate_limit_rad_per_s > 0.0) {
    const double max_move = rate_limit_rad_per_s * h_s;
    if (std::abs(move) > max_move) {
      move = std::copysign(max_move, move);
      limited = true;
    }
  }
  return {core::saturate(angle_rad + move, p.limit_rad), limited};
}

SternPlaneServo::SternPlaneServo(const SternPlaneServoParams& params, double period_s,
                                 double initial_rad) noexcept
    : p_(params),
      period_(period_s),
      lag_fraction_(servo_lag_fraction(params.time_constant_s, period_s)),
      angle_(initial_rad) {}

double SternPlaneServo::step(double command_rad) noexcept {
  const ServoStep s = servo_step(p_, lag_fraction_, p_.rate_limit_rad_per_s, angle_, command_rad, period_);
  angle_ = s.angle_rad;
  rate_limited_ = s.rate_limited;
  return angle_;
}

}  // namespace divepilot::control
