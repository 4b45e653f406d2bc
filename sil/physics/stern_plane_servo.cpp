#include "physics/stern_plane_servo.hpp"

#include <algorithm>
#include <cmath>

namespace divepilot::sil {

SternPlaneServo::SternPlaneServo(const SternPlaneServoConfig& c, double initial_rad) noexcept
    : c_(c), angle_(std::clamp(initial_rad, -c.limit_rad, c.limit_rad)) {}

void SternPlaneServo::step(double command_rad, double h) noexcept {
  if (jammed_) return;
  const double target = std::isfinite(command_rad) ? c_.gain * command_rad : angle_;
  double next = target;
  if (c_.time_constant_s > 0.0) next = target + (angle_ - target) * std::exp(-h / c_.time_constant_s);
  const double max_change = rate_limit_rad_s() * h;
  next = std::clamp(next, angle_ - max_change, angle_ + max_change);
  angle_ = std::clamp(next, -c_.limit_rad, c_.limit_rad);
}

}  // namespace divepilot::sil
