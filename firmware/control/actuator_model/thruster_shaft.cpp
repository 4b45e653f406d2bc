#include "control/actuator_model/thruster_shaft.hpp"

#include <cmath>

#include "core/saturation.hpp"

namespace divepilot::control {

ThrusterShaft::ThrusterShaft(const ThrusterShaftParams& params, double period_s, double initial_rpm) noexcept
    : p_(params),
      lag_fraction_(params.time_constant_s > 0.0 ? -std::expm1(-period_s / params.time_constant_s) : 1.0),
      rpm_(initial_rpm) {}

double ThrusterShaft::step(double command_rpm) noexcept {
  if (!std::isfinite(command_rpm)) return rpm_;
  const double target = p_.gain * core::clamp(command_rpm, p_.rpm_min, p_.rpm_max);
  rpm_ = core::clamp(rpm_ + lag_fraction_ * (target - rpm_), p_.rpm_min, p_.rpm_max);
  return rpm_;
}

}  // namespace divepilot::control
