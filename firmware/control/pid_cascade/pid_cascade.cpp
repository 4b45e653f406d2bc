#include "control/pid_cascade/pid_cascade.hpp"

#include <cmath>

namespace divepilot::control {

PidCascade::PidCascade(const PidCascadeGains& gains, double plane_sign, double period_s) noexcept
    : outer_(gains.depth, gains.max_pitch_rad),
      inner_(gains.pitch, gains.plane_limit_rad),
      sign_(plane_sign < 0.0 ? -1.0 : 1.0),
      dt_(period_s) {}

// Outer: too deep (e_z = z - zd > 0) asks nose up (offset > 0). Its error rate is +dz/dt, and the
// PID element damps with -kd * rate, so it is given -dz/dt: a vehicle still sinking while too deep
// is asked for more nose up, one already rising for less.
// Inner: e_theta = theta_set - theta = offset - (theta - theta_d), whose rate is -q for a steady
// set point: the element's -kd * q.
double PidCascade::step(const PidCascadeInput& in) noexcept {
  // In PITCH style the depth inputs are not used, so a lost depth does not stop the pitch loop.
  const bool depth_bad = in.depth_style && (!std::isfinite(in.depth_error_m) || !std::isfinite(in.depth_rate_m_s));
  if (depth_bad || !std::isfinite(in.pitch_error_rad) || !std::isfinite(in.pitch_rate_rad_s)) return 0.0;
  if (in.depth_style) pitch_offset_ = outer_.step(in.depth_error_m, -in.depth_rate_m_s, dt_);
  else pitch_offset_ = 0.0;
  return sign_ * inner_.step(pitch_offset_ - in.pitch_error_rad, in.pitch_rate_rad_s, dt_);
}

void PidCascade::reset(const PidCascadeInput& in, double plane_now_rad) noexcept {
  // The pitch set point that continues from here: the pitch held now (offset = theta - theta_d).
  if (in.depth_style) {
    outer_.preset(in.pitch_error_rad, in.depth_error_m, -in.depth_rate_m_s);
  } else {
    outer_.reset();
  }
  pitch_offset_ = in.depth_style ? in.pitch_error_rad : 0.0;
  inner_.preset(sign_ * plane_now_rad, pitch_offset_ - in.pitch_error_rad, in.pitch_rate_rad_s);
}

}  // namespace divepilot::control
