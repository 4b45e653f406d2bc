#include "physics/thruster.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace divepilot::sil {

Thruster::Thruster(const ThrusterConfig& c, double initial_rpm) noexcept
    : c_(c), rpm_(std::clamp(initial_rpm, -c.rpm_max, c.rpm_max)) {}

void Thruster::step(double command_rpm, double h) noexcept {
  const double cmd = std::isfinite(command_rpm) ? command_rpm : rpm_;
  const double target = lost_ ? 0.0 : c_.gain * std::clamp(cmd, -c_.rpm_max, c_.rpm_max);
  rpm_ = c_.time_constant_s > 0.0 ? target + (rpm_ - target) * std::exp(-h / c_.time_constant_s) : target;
  rpm_ = std::clamp(rpm_, -c_.rpm_max, c_.rpm_max);
}

double Thruster::shaft_speed_rad_s() const noexcept { return rpm_ * 2.0 * std::numbers::pi / 60.0; }

}  // namespace divepilot::sil
