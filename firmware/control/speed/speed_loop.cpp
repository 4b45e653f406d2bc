#include "control/speed/speed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace divepilot::control {

bool SpeedLoop::init(const SpeedLoopParams& p) noexcept {
  ok_ = std::isfinite(p.kp_rpm_s_per_m) && std::isfinite(p.ki_rpm_per_m) && std::isfinite(p.speed_per_rpm_m_s) &&
        std::isfinite(p.rpm_min) && std::isfinite(p.rpm_max) && std::isfinite(p.setpoint_weight) && p.setpoint_weight >= 0.0 &&
        p.setpoint_weight <= 1.0 && p.kp_rpm_s_per_m >= 0.0 && p.ki_rpm_per_m >= 0.0 &&
        p.speed_per_rpm_m_s > 0.0 && p.rpm_min < p.rpm_max;
  p_ = p;
  integral_ = 0.0;
  limited_ = false;
  return ok_;
}

double SpeedLoop::step(double target_m_s, double speed_m_s, double dt_s) noexcept {
  if (!ok_ || !std::isfinite(target_m_s)) return std::numeric_limits<double>::quiet_NaN();
  const bool measured = std::isfinite(speed_m_s);
  const double error = measured ? target_m_s - speed_m_s : 0.0;
  const double proportional = measured ? p_.setpoint_weight * target_m_s - speed_m_s : 0.0;
  const double raw = feedforward(target_m_s) + p_.kp_rpm_s_per_m * proportional + p_.ki_rpm_per_m * integral_;
  const double rpm = std::clamp(raw, p_.rpm_min, p_.rpm_max);
  limited_ = rpm != raw;
  // Integrate unless the command is at a limit and the error would push it further.
  const bool winding = (raw > p_.rpm_max && error > 0.0) || (raw < p_.rpm_min && error < 0.0);
  if (measured && !winding && std::isfinite(dt_s) && dt_s > 0.0) integral_ += error * dt_s;
  return rpm;
}

void SpeedLoop::reset(double target_m_s, double speed_m_s, double rpm_now) noexcept {
  integral_ = 0.0;
  limited_ = false;
  if (!ok_ || !(p_.ki_rpm_per_m > 0.0) || !std::isfinite(target_m_s) || !std::isfinite(rpm_now)) return;
  const double proportional = std::isfinite(speed_m_s) ? p_.setpoint_weight * target_m_s - speed_m_s : 0.0;
  const double held = std::clamp(rpm_now, p_.rpm_min, p_.rpm_max);
  integral_ = (held - feedforward(target_m_s) - p_.kp_rpm_s_per_m * proportional) / p_.ki_rpm_per_m;
}

}  // namespace divepilot::control
