#include "control/pid_cascade/pid.hpp"

#include <cmath>

#include "core/saturation.hpp"

namespace divepilot::control {

double Pid::step(double error, double measured_rate, double dt) noexcept {
  if (!std::isfinite(error) || !std::isfinite(measured_rate) || !std::isfinite(dt) || !(dt > 0.0)) return 0.0;
  const double unsaturated = gains_.kp * error + integral_ - gains_.kd * measured_rate;
  const double u = core::saturate(unsaturated, limit_);
  saturated_ = u != unsaturated;
  // While saturated, integrate only what brings the output back inside the limit.
  const double di = gains_.ki * error * dt;
  const bool deepens = saturated_ && ((unsaturated > 0.0 && di > 0.0) || (unsaturated < 0.0 && di < 0.0));
  const double next = integral_ + (deepens ? 0.0 : di);
  if (std::isfinite(next)) integral_ = core::saturate(next, limit_);
  return u;
}

void Pid::preset(double u, double error, double measured_rate) noexcept {
  const double i = u - gains_.kp * error + gains_.kd * measured_rate;
  integral_ = std::isfinite(i) ? core::saturate(i, limit_) : 0.0;
}

}  // namespace divepilot::control
