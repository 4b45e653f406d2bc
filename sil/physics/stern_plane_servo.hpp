#pragma once
// The simulated vehicle's stern-plane servo: the firmware's servo model (control::servo_step,
// Jia2012 eq. 9 with position and rate limits, one set of parameters and defaults for both
// sides) stepped per RK4 sub-step, with the scenario's physical faults on top.

#include "control/actuator_model/stern_plane_servo.hpp"

namespace divepilot::sil {

class SternPlaneServo {
 public:
  explicit SternPlaneServo(const control::SternPlaneServoParams& p, double initial_rad = 0.0) noexcept;

  // Advances by h with the command held (the lag solved exactly over h, so the result does not
  // depend on the sub-step beyond the rate limit's granularity).
  void step(double command_rad, double h) noexcept;
  [[nodiscard]] double angle_rad() const noexcept { return angle_; }

  // Faults (physics/actuator_faults.hpp): a jammed servo does not move whatever the command; a
  // slow one has its rate limit divided by `divisor` (>= 1; 1 is the healthy servo; a servo
  // without a rate limit has nothing to slow down).
  void set_jammed(bool jammed) noexcept { jammed_ = jammed; }
  void set_rate_divisor(double divisor) noexcept { rate_divisor_ = divisor >= 1.0 ? divisor : 1.0; }
  [[nodiscard]] bool jammed() const noexcept { return jammed_; }
  [[nodiscard]] double rate_limit_rad_s() const noexcept { return p_.rate_limit_rad_per_s / rate_divisor_; }

 private:
  control::SternPlaneServoParams p_;
  double angle_;
  double h_ = 0.0;    // the sub-step lag_ was computed for
  double lag_ = 1.0;  // control::servo_lag_fraction(T_E, h_)
  bool jammed_ = false;
  double rate_divisor_ = 1.0;
};

}  // namespace divepilot::sil
