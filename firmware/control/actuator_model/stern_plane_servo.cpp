#include "control/actuator_model/stern_plane_servo.hpp"

#include <cmath>

#include "core/saturation.hpp"

namespace divepilot::control {

SternPlaneServo::SternPlaneServo(const SternPlaneServoParams& params, double period_s,
                                 double initial_rad) noexcept
    : p_(params),
      period_(period_s),
      lag_fraction_(params.time_constant_s > 0.0 ? -std::expm1(-period_s / params.time_constant_s) : 1.0),
      angle_(initial_rad) {}

double SternPlaneServo::step(double command_rad) noexcept {
  rate_limited_ = false;
  if (!std::isfinite(command_rad)) return angle_;
  const double target = p_.gain * core::saturate(command_rad, p_.limit_rad);
  const double error = target - angle_;
  if (std::abs(error) <= p_.deadband_rad) return angle_;
  double move = lag_fraction_ * error;
  if (p_.rate_limit_rad_per_s > 0.0) {
    const double max_move = p_.rate_limit_rad_per_s * period_;
    if (std::abs(move) > max_move) {
      move = std::copysign(max_move, move);
      rate_limited_ = true;
    }
  }
  angle_ = core::saturate(angle_ + move, p_.limit_rad);
  return angle_;
}

}  // namespace divepilot::control
