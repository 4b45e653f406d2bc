#include "physics/thruster.hpp"

#include <algorithm>
#include <numbers>

namespace divepilot::sil {

Thruster::Thruster(const control::ThrusterShaftParams& p, double initial_rpm) noexcept
    : p_(p), rpm_(std::clamp(initial_rpm, p.rpm_min, p.rpm_max)) {}

void Thruster::step(double command_rpm, double h) noexcept {
  if (h != h_) {
    h_ = h;
    lag_ = control::shaft_lag_fraction(p_.time_constant_s, h);
  }
  if (lost_) {
    rpm_ -= lag_ * rpm_;
    return;
  }
  rpm_ = control::shaft_step(p_, lag_, rpm_, command_rpm);
}

double Thruster::shaft_speed_rad_s() const noexcept { return rpm_ * 2.0 * std::numbers::pi / 60.0; }

}  // namespace divepilot::sil
