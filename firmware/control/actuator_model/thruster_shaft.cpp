#include "control/actuator_model/thruster_shaft.hpp"

#include <cmath>

#include "core/saturation.hpp"

namespace divepilot::control {

double shaft_lag_fraction(double time_constant_s, double h_s) noexcept {
  return time_constant_s > 0.0 ? -std::expm1(-h_s / time_constant_s) : 1.0;
}

double shaft_step(const ThrusterShaftParams& p, double lag_fraction, double rpm, double command_rpm) noexcept {
  if (!std::isfinite(command_rpm)) return rpm;
  const double target = p.gain * core::clamp(command_rpm, p.rpm_min, p.rpm_max);
  return core::clamp(rpm + lag_fraction * (target - rpm), p.rpm_min, p.rpm_max);
}

ThrusterShaft::ThrusterShaft(const ThrusterShaftParams& params, double period_s, double initial_rpm) noexcept
    : p_(params), lag_fraction_(shaft_lag_fraction(params.time_constant_s, period_s)), rpm_(initial_rpm) {}

double ThrusterShaft::step(double command_rpm) noexcept {
  rpm_ = shaft_step(p_, lag_fraction_, rpm_, command_rpm);
  return rpm_;
}

}  // namespace divepilot::control
