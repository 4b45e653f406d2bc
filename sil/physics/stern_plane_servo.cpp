#include "physics/stern_plane_servo.hpp"

#include <algorithm>

namespace divepilot::sil {

SternPlaneServo::SternPlaneServo(const control::SternPlaneServoParams& p, double initial_rad) noexcept
    : p_(p), angle_(std::clamp(initial_rad, -p.limit_rad, p.limit_rad)) {}

void SternPlaneServo::step(double command_rad, double h) noexcept {
  if (jammed_) return;
  if (h != h_) {
    h_ = h;
    lag_ = control::servo_lag_fraction(p_.time_constant_s, h);
  }
  angle_ = control::servo_step(p_, lag_, rate_limit_rad_s(), angle_, command_rad, h).angle_rad;
}

}  // namespace divepilot::sil
